#pragma once
// The layer graph as the node editor sees it (thesis §4.2.2, paper §3.2): an adapter over the
// core's LayerGraph of a card's layers — node 0 the ground, 1..N the layers, N+1 the backdrop,
// edges from the shallower neighbour to the deeper — with each layer's depth, area, thumbnail and
// stability verdict. It checks an edit before anyone asks the core for it, with the core's rules
// (rank range, no two neighbours at one rank, merges of neighbours only) and the graph's order (a
// layer stays deeper than every parent and shallower than every child), and says why it refuses.
//
// The nodes are the layers the user's edits act on: CardResult::initialLayers, i.e. after the
// edits but before the rigidity refinement merged any; each node names the card layer (in
// CardResult::layout / stability) that holds its pixels in the final card.
//
//     LayerGraphModel model;
//     model.setCard(card);
//     if (auto check = model.moveToRank(3, 1)) edits.push_back(check.edit);
//     else statusBar()->showMessage(check.reason);

#include "pipeline/Pipeline.h"

#include <QColor>
#include <QImage>
#include <QObject>
#include <QPointF>
#include <QString>

#include <algorithm>
#include <utility>
#include <vector>

namespace origamic::ui {

class LayerGraphModel : public QObject {
    Q_OBJECT

public:
    enum class NodeKind { Ground, Layer, Backdrop };
    enum class Rigidity { Unknown, Rigid, NotRigid };

    struct Node {
        int id = 0; ///< Vertex of the layer graph: 0 ground, 1..N layer id, N+1 backdrop.
        NodeKind kind = NodeKind::Layer;
        int rank = 0;          ///< Depth rank (0 = frontmost); ground −1, backdrop rankCount.
        double distanceMm = 0; ///< In front of the backdrop (GEOMETRY.md's d); ground: the frontmost's.
        double meanDepth = 0;  ///< Eq. 4.3 mean remapped depth.
        double areaMm2 = 0;    ///< Front-view area.
        bool touchesGround = false;
        QPointF anchorMm;  ///< A card point inside the layer: what edits address.
        int cardLayer = 0; ///< The final card's layer holding it (0 = none / not a layer).
        Rigidity rigidity = Rigidity::Unknown;
        PaperRule paperRule = PaperRule::None; ///< The thesis rule that made its card layer stable.
        bool paperStable = false;
        QString reason;                 ///< The stability report's sentence for its card layer.
        std::vector<int> movingPatches; ///< Sheet patches that move with it (empty when rigid).
        HoldKind hold = HoldKind::Unheld; ///< What holds its card layer (core/refinement); Unheld when unknown.
        QString holdText;               ///< That, in a few translated words ("on layer 2's shelf"); empty when unknown.
        bool holdChosen = false;        ///< The user chose what holds it (a hold edit), and the card is built so.
        HoldRequest::Kind request = HoldRequest::Kind::None; ///< The user's hold choice, if any.
        bool rankChosen = false;        ///< The user moved it to its rank (a move-to-rank edit).
        std::vector<int> restsOn;       ///< Layers directly under its bottom edge, most contact first: shelves it could stand on.
        Rigidity initialRigidity = Rigidity::Unknown; ///< In the first layout, before any repair (Unknown: ids moved).
        QString initialReason;          ///< The first layout's stability sentence for it.
        QImage thumbnail;               ///< The silhouette in grey with this layer's pixels in colour.
    };

    struct Edge {
        int from = 0, to = 0; ///< Shallower → deeper.
        int sharedBorderPx = 0;
    };

    /// The answer to "may I ask the core for this edit?": the edit when accepted, else why not.
    struct EditCheck {
        bool accepted = false;
        QString reason; ///< Translated; empty when accepted.
        GraphEdit edit;
        explicit operator bool() const { return accepted; }
    };

    /// The graph as data: what setCard builds, made apart from the model (on any thread) and swapped in by setGraph.
    struct Graph {
        std::vector<Node> nodes;  ///< Their holdText still empty: setGraph translates it.
        std::vector<Edge> edges;
        std::vector<std::vector<int>> parents, children;
        int rankCount = 0;
        double kappaMm = 0;
    };
    /// The graph of the card's layers (see above) and its stability report; thread-safe, no translated text.
    static Graph graphOf(const CardResult& card);
    /// The layer among `nodes` holding most of card layer `cardLayer`'s pixels (nodeOfCardLayer), or 0.
    static int nodeOfCardLayer(const std::vector<Node>& nodes, int cardLayer);

    explicit LayerGraphModel(QObject* parent = nullptr);

    /// Rebuilds the graph from the card's layers (see above) and its stability report.
    void setCard(const CardResult& card);
    /// Shows a graph made beforehand (graphOf), its nodes' hold texts translated from `holds` (the card's).
    void setGraph(Graph graph, const std::vector<LayerHold>* holds);
    /// Rebuilds from a layer set alone (e.g. hand-made); `stability` (ids of `set`) may be null.
    void setLayers(const LayerSet& set, const StabilityReport* stability = nullptr);
    void clear();

    static constexpr int ground() { return LayerGraph::Ground; }
    int backdrop() const { return static_cast<int>(nodes_.size()) - 1; }
    int layerCount() const { return std::max(0, static_cast<int>(nodes_.size()) - 2); }
    int rankCount() const { return rankCount_; }
    double kappaMm() const { return kappaMm_; } ///< The depth step between neighbouring ranks.
    /// Distance in front of the backdrop of a rank (rankCount = the backdrop, 0 mm).
    double distanceOfRank(int rank) const { return kappaMm_ * (rankCount_ - rank); }
    bool isLayer(int node) const { return node >= 1 && node <= layerCount(); }

    const std::vector<Node>& nodes() const { return nodes_; }
    const Node* node(int id) const;
    const std::vector<Edge>& edges() const { return edges_; }
    std::vector<int> parents(int node) const;
    std::vector<int> children(int node) const;
    bool neighbours(int a, int b) const;
    /// Column of a node in a drawing by depth: ground 0, a layer rank + 1, the backdrop rankCount + 1.
    int column(int node) const;
    int columnCount() const { return rankCount_ + 2; }
    /// Graph node whose pixels the final card's layer `cardLayer` holds (the largest), or 0.
    int nodeOfCardLayer(int cardLayer) const;

    EditCheck moveToRank(int node, int rank) const;
    /// Delete: the layer joins its neighbour with the longest shared border, or with
    /// `removeFromCard` its pixels leave the card.
    EditCheck deleteLayer(int node, bool removeFromCard = false) const;
    /// Merge: layer `a` joins its neighbour `b`.
    EditCheck mergeLayers(int a, int b) const;
    /// Hold choices (core/refinement tries them first): `node` stands on the shelf of `lower`, one
    /// of its restsOn; a support strip down to the ground at its own x; or back to the program.
    EditCheck holdOnShelf(int node, int lower) const;
    EditCheck holdByStrip(int node) const;
    EditCheck holdAuto(int node) const;

    /// How the user reads a node: "ground", "layer 3", "backdrop".
    QString nodeName(int node) const;
    /// Fill of a depth rank: warm at the front (rank 0), cool towards the backdrop.
    static QColor depthColour(int rank, int rankCount);

    /// What holds a card layer, in a few translated words.
    static QString holdSummary(const LayerHold& hold);

signals:
    /// The whole graph was rebuilt (new card or cleared).
    void graphReset();

private:
    /// The layer node `node`, or null with check.reason set.
    const Node* layerNode(int node, EditCheck& check) const;
    static Graph build(const LayerSet& set, const StabilityReport* stability, const LayerSet* cardLayers,
                       const std::vector<LayerHold>* holds = nullptr, const StabilityReport* initial = nullptr);

    std::vector<Node> nodes_;
    std::vector<Edge> edges_;
    std::vector<std::vector<int>> parents_, children_;
    int rankCount_ = 0;
    double kappaMm_ = 0;
};

} // namespace origamic::ui
