#pragma once
// Layers and their graph (thesis §4.2, paper §3.2 and §5): one layer per segment, a directed
// acyclic graph from the ground through shallower-to-deeper neighbours to the backdrop, and the
// quantized depths that put every layer at a distance in front of the backdrop.

#include "common/Card.h"
#include "common/Geometry.h"
#include "common/Raster.h"
#include "shape/Shape.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace origamic {

enum class DepthMode {
    Rank,         ///< Thesis eq. 4.4: D' = D_L0 + κ·i by sorted mean depth; backdrop eq. 4.5.
    LongestPath,  ///< Paper eq. 4: D = D_G + k·Δd, k = the layer's place on the longest path from the ground.
    Measured,     ///< The model's own depth in steps of κ from the nearest layer, pushed one step behind
                  ///< any shallower neighbour so neighbours never share a plane.
};

const char* depthModeName(DepthMode mode);  ///< "rank", "longest-path", "measured" (the CLI's words).

/// What buildLayers does with a layer that touches no ground and has no shallower neighbour.
enum class OrphanRule {
    Keep,   ///< Keep it: the refinement (core/refinement) repairs it before it merges anything.
    Merge,  ///< Thesis §4.2.2: merge it into its neighbour nearest in depth (shown to learners).
};

struct LayerParams {
    DepthMode mode = DepthMode::Rank;
    /// The pipeline makes the card in each of autoDepthModes() and keeps the best (pipeline/Stages.h);
    /// buildLayers itself uses `mode`.
    bool searchDepthModes = true;
    double kappaMm = 6;  ///< κ (rank form) or Δd (longest-path form): the step between depth ranks, mm.
    OrphanRule orphans = OrphanRule::Keep;
    void validate() const;  ///< Throws ParameterError ("--kappa").
    bool operator==(const LayerParams&) const = default;
};

/// A user's choice of what holds a layer (GraphEdit::Kind::HoldShelf, HoldStrip): the refinement
/// builds it first and keeps it; it still merges the layer if the linkage then finds it loose.
struct HoldRequest {
    enum class Kind { None, Shelf, Strip };
    Kind kind = Kind::None;
    Vec2 onMm;            ///< Shelf: a point inside the lower layer whose top connection it stands on.
    double stripXmm = 0;  ///< Strip: card x (mm) the strip runs down at, or the nearest column that can take it.

    bool operator==(const HoldRequest&) const = default;
};

struct Layer {
    int id = 0;                 ///< 1..N: value in LayerSet::labels and vertex in LayerGraph.
    int pixelCount = 0;
    double meanDepth = 0;       ///< Eq. 4.3 mean C'_d (shallower = smaller).
    double measuredMm = 0;      ///< Mean distance of the model's surface in front of the backdrop over its pixels, mm.
    int rank = 0;               ///< Quantized depth step: 0 = frontmost; distance = κ·(rankCount − rank).
    double distanceMm = 0;      ///< d = D_backdrop − D': mm in front of the backdrop (GEOMETRY.md).
    bool touchesGround = false; ///< Its silhouette reaches y = 0 (first pixel row above the ground).
    Vec2 anchorMm;              ///< Its most interior point, card mm: how edits find it again.
    std::vector<int> segments;  ///< Shape-stage segment labels that make it up.
    int rankOverride = -1;      ///< MoveToRank: a rank that wins over quantization; -1 = none.
    HoldRequest hold;           ///< HoldShelf / HoldStrip: what the user chose to hold it.

    bool operator==(const Layer&) const = default;
};

/// A user edit on the graph. Layers are found by a card point, so an edit survives upstream reruns.
struct GraphEdit {
    /// HoldShelf, HoldStrip and HoldAuto choose what holds the layer (HoldRequest); HoldAuto
    /// leaves it to the program again, dropping an earlier hold choice and move to another rank.
    enum class Kind { MoveToRank, Delete, Merge, HoldShelf, HoldStrip, HoldAuto };
    Kind kind = Kind::MoveToRank;
    Vec2 anchorMm;               ///< A point inside the layer edited.
    Vec2 otherMm;                ///< Merge: a point inside the layer it joins; HoldShelf: inside the layer below it;
                                 ///< HoldStrip: x is the strip's card x.
    int rank = 0;                ///< MoveToRank: the new depth rank (0 = frontmost).
    bool removeFromCard = false; ///< Delete: the pixels leave the card instead of joining a neighbour.
};

struct LayerNote {
    std::string message;  ///< What an automatic merge or a refused edit did, for the user.
};

struct LayerSet {
    CardSpec card;
    LabelMap labels;              ///< Front view: layer id per pixel, 0 = not on the card.
    std::vector<Layer> layers;    ///< layers[i].id == i + 1.
    int rankCount = 0;            ///< Distinct depth ranks; the backdrop is rank rankCount (distance 0).
    double kappaMm = 0;           ///< The step used: κ in whole pixels, shrunk if κ·rankCount overran the ground.
    DepthMode mode = DepthMode::Rank;
    std::vector<LayerNote> notes;
};

/// Neighbouring layers (4-adjacent pixels), ground and backdrop as a Boost.Graph DAG.
class LayerGraph {
public:
    static constexpr int Ground = 0;
    /// Which key decides "shallower" between neighbours; ties always fall to the smaller id.
    enum class Order {
        Auto,       ///< Distance once the set is quantized (rankCount > 0), else MeanDepth.
        MeanDepth,  ///< Smaller eq. 4.3 mean depth = shallower.
        Distance,   ///< Larger distanceMm = shallower (then smaller meanDepth).
    };
    explicit LayerGraph(const LayerSet& layers, Order order = Order::Auto);
    ~LayerGraph();
    LayerGraph(const LayerGraph&) = delete;
    LayerGraph& operator=(const LayerGraph&) = delete;

    int backdrop() const;          ///< Vertex id of the backdrop: layerCount + 1.
    int layerCount() const;
    /// Edges (from shallower, to deeper) over vertex ids: 0 ground, 1..N layers, N+1 backdrop.
    std::vector<std::pair<int, int>> edges() const;
    std::vector<int> parents(int vertex) const;
    std::vector<int> children(int vertex) const;
    /// Shared border length in pixels between two neighbouring layers (0 if not neighbours).
    int sharedBorder(int a, int b) const;
    /// Topological order from the ground; throws std::logic_error naming a cycle's vertices.
    std::vector<int> topologicalOrder() const;
    /// Number of layers on the longest path from the ground to each vertex (ground 0).
    std::vector<int> longestPathIndex() const;
    /// True when layer `a` is shallower than layer `b` under this graph's order (ids 1..N).
    bool shallower(int a, int b) const;

    /// Topological order of any directed graph on vertices 0..vertexCount-1 (Boost); throws
    /// std::logic_error listing the vertices on cycles. What topologicalOrder() runs.
    static std::vector<int> sortTopologically(int vertexCount, const std::vector<std::pair<int, int>>& edges);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Segments → layers: merges parentless layers into their nearest-depth neighbour (§4.2.2),
/// applies the user's edits, quantizes depths by `params.mode`. Notes say what was merged or refused.
LayerSet buildLayers(const ShapeResult& shape, const CardSpec& card, const LayerParams& params,
                     const std::vector<GraphEdit>& edits = {});

/// Merges layer `from` into layer `into` (ids) and requantizes; used by the stability refinement.
void mergeLayers(LayerSet& set, int from, int into, const LayerParams& params);

/// Recomputes ranks and distances of `set` after its labels changed.
void quantizeDepths(LayerSet& set, const LayerParams& params);

/// Gives every layer the rank `rank[id]` (0 = frontmost) out of `rankCount` and its distance
/// κ·(rankCount − rank), shrinking κ as quantizeDepths does when the ranks overrun the ground.
void setDepthRanks(LayerSet& set, const std::vector<int>& rank, int rankCount, const LayerParams& params);

/// Layers whose pixels touch layer `id` (4-adjacent), with the shared border length in pixels.
std::vector<std::pair<int, int>> layerNeighbours(const LayerSet& set, int id);

/// Thesis §4.2.2 on its own: merges every layer with no ground contact and no shallower neighbour
/// into its neighbour nearest in depth, until none is left (notes say which), then requantizes;
/// a layer the user chose a hold for (HoldRequest) is kept.
void mergeOrphans(LayerSet& set, const LayerParams& params);

/// Takes the front-view pixels at `indices` (into labels.pixels) off the card, renumbers, requantizes.
void clearPixels(LayerSet& set, const std::vector<std::size_t>& indices, const LayerParams& params);

/// Gives the pixels of layer `id` at `indices` (into labels.pixels) back to a layer of their own with
/// `like`'s depths and segments (a layer a merge took in, split out again), taking them out of `id`'s
/// mean depths and segments; requantizes. Returns the pixels moved (0: nothing changed).
int splitLayer(LayerSet& set, int id, const std::vector<std::size_t>& indices, const Layer& like, const LayerParams& params);

/// Removes layer `id`'s pixels from the card (they become background) and renumbers the rest.
void removeLayer(LayerSet& set, int id, const LayerParams& params);

/// The layer id under card point `pointMm`, snapping to the nearest labelled pixel within
/// `snapMm`; 0 when the point hits nothing.
int layerAt(const LayerSet& set, const Vec2& pointMm, double snapMm = 2.0);

} // namespace origamic
