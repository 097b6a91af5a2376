#pragma once
// The layer-graph node editor: one node per layer (its shape, depth, area and a stability badge),
// the ground and the backdrop, edges from shallower to deeper neighbours drawn as arrows; columns
// are depth ranks, laid out as a layered (Sugiyama) drawing with few crossings. Dragging a layer
// to another column asks for a move to that rank, Delete asks to delete it, M (two neighbours
// selected) to merge them. Every request is checked by LayerGraphModel first; refused ones snap
// back with the reason on statusMessage. The view owns no undo stack: the main window wraps each
// editRequested in a GraphEditCommand and reruns the pipeline.

#include "graph/LayerGraphModel.h"
#include "graph/LayeredLayout.h"
#include "locale/Lengths.h"
#include "views/CardPictures.h"

#include <QGraphicsView>
#include <QString>

#include <memory>

#include <vector>

class QAction;
class QMenu;
class QGraphicsScene;

namespace origamic::ui {

class LayerGraphNodeItem;
class LayerGraphEdgeItem;

class LayerGraphView : public QGraphicsView {
    Q_OBJECT

public:
    explicit LayerGraphView(QWidget* parent = nullptr);
    ~LayerGraphView() override;

    LayerGraphModel* model() const { return model_; }
    /// Shows the layer graph of `card` (see LayerGraphModel::setCard), framed readably (frameReadably).
    void setCard(const CardResult& card);
    /// The same, keeping the card for the drag hints (rigidityHints).
    void setCard(std::shared_ptr<const CardResult> card);
    /// The same from its picture made beforehand (graphPictureOf(*card), on any thread): swaps it in
    /// (null makes it here). Its forecasts serve holdForecast while setLayoutParams has their parameters.
    void setCard(std::shared_ptr<const CardResult> card, std::shared_ptr<const GraphPicture> picture);
    /// Per column, whether the node's layer would stay rigid at that rank, judged on the last card's
    /// layout with its connections and strips kept (no rerun): 1 rigid, 0 it would move, −1 unknown
    /// (the ground and backdrop columns, its own column, a layer merged into another, no card).
    std::vector<int> rigidityHints(int node);
    /// What would hold the node's layer, forecast on the last card without a rerun (forecastHolds):
    /// per entry of its restsOn, standing on that layer's shelf, and a support strip at its own x.
    /// Empty onShelf and no strip for a layer merged into another, the ground, the backdrop, no card.
    HoldForecast holdForecast(int node) const;
    bool hasForecast(int node) const;
    /// The connection parameters the forecast's strip and layouts use (the document's).
    void setLayoutParams(const LayoutParams& params);
    void setLayers(const LayerSet& set, const StabilityReport* stability = nullptr);

    /// The drawing: per node its column and centre along it, per edge its route.
    const LayeredLayout& layeredLayout() const { return layout_; }
    /// Scene x of a column's centre line, and the column nearest a scene x.
    static double columnX(int column);
    int columnAt(double sceneX) const;
    /// Scene centre of a node as drawn now (a dragged node where it is dragged).
    QPointF nodeCentre(int node) const;
    QRectF nodeRect(int node) const;
    /// Lengths and areas in the nodes, tooltips and column heads: mm or inches (ui/locale/Lengths.h).
    void setLengthUnit(LengthUnit unit);
    LengthUnit lengthUnit() const { return unit_; }
    /// Selected graph nodes in the order the user selected them.
    const std::vector<int>& selectedNodes() const { return selection_; }
    /// The tooltip of a node (its depth, area and stability), for tests and the teaching panel.
    QString nodeToolTip(int node) const;

    static constexpr double kNodeWidth = 220;
    static constexpr double kColumnPitch = 272;
    /// The smallest text the graph draws, in scene pixels (at zoom 1 one scene pixel is one screen pixel):
    /// 9 pt at 96 dpi, so 1:1 reads on a common screen.
    static constexpr int kSmallestTextPx = 12;
    /// The zoom at which that text is 9 pt on this screen: the graph is never framed smaller than this.
    double readableZoom() const;
    /// Screen pixels per scene pixel.
    double zoom() const;

    QAction* zoomInAction() const { return zoomIn_; }
    QAction* zoomOutAction() const { return zoomOut_; }
    QAction* fitAllAction() const { return fitAll_; }
    QAction* fitSelectionAction() const { return fitSelection_; }

public slots:
    /// Selects a layer (graph node id) without emitting layerSelected; 0 clears the selection.
    void selectLayer(int layer);
    /// Shows the graph at a readable zoom: all of it when it fits, else from the ground's column on.
    /// New graphs and resizes frame it so until the user zooms.
    void frameReadably();
    /// Fits the whole graph into the view, however small its text gets (an overview on request).
    void fitToGraph();
    /// Fits the selected nodes into the view, never zoomed in past a readable 1:1.
    void fitToSelection();
    void zoomBy(double factor);
    /// Checks and, if accepted, emits the edit; else emits statusMessage with the reason.
    bool requestMove(int node, int rank);
    bool requestDelete(int node, bool removeFromCard = false);
    /// Layer `a` joins its neighbour `b`.
    bool requestMerge(int a, int b);
    /// Emits an accepted check's edit (a hold choice, say), else its reason on statusMessage.
    bool requestEdit(const LayerGraphModel::EditCheck& check);

signals:
    void editRequested(const origamic::GraphEdit& edit);
    void statusMessage(const QString& message);
    /// The user selected one layer (graph node id), or cleared the selection (0).
    void layerSelected(int layer);

protected:
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    friend class LayerGraphNodeItem;
    enum class Framing { Readable, All, User };
    void setZoom(double zoom);
    QRectF framedRect() const;
    void rebuild();
    void onSelectionChanged();
    void nodeDragged(int node, double sceneX);
    void nodeDropped(int node, double sceneX);
    void updateEdges(int node, bool direct = false);
    void refreshHighlights();
    void addHoldMenu(QMenu& menu, int node);

    LayerGraphModel* model_;
    QGraphicsScene* scene_;
    LayeredLayout layout_;
    std::vector<LayerGraphNodeItem*> nodeItems_;
    std::vector<LayerGraphEdgeItem*> edgeItems_;
    std::vector<int> selection_;
    QRectF graphRect_;
    bool syncing_ = false;
    Framing framing_ = Framing::Readable;  ///< What a resize keeps: readable framing, all of it, or the user's zoom.
    QAction* zoomIn_ = nullptr;
    QAction* zoomOut_ = nullptr;
    QAction* fitAll_ = nullptr;
    QAction* fitSelection_ = nullptr;
    int dragColumn_ = -1; ///< Column under a dragged node, −1 when nothing is dragged.
    std::shared_ptr<const CardResult> card_; ///< The card shown, for the drag hints.
    std::shared_ptr<const GraphPicture> picture_; ///< Its picture, null when the graph was made here from a plain card.
    const LayeredLayout* givenDrawing_ = nullptr; ///< The picture's drawing while its graph is swapped in.
    LengthUnit unit_ = LengthUnit::Millimetres;
    int hintNode_ = -1;                      ///< Node whose hints are cached in hints_.
    std::vector<int> hints_;
    LayoutParams layoutParams_;
    mutable int forecastNode_ = -1;          ///< Node whose forecast is cached in forecast_.
    mutable HoldForecast forecast_;
    bool dragAllowed_ = false;
};

} // namespace origamic::ui
