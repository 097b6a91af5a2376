#pragma once
// Repair before merge: the loop between layers and layout (thesis §4.2.2 and §5.4, GEOMETRY.md
// "What holds a layer that does not reach the ground"). Slivers join a neighbour; layers are
// re-ranked to stand behind the layer they rest on; unstable layers get shelves with shoulders,
// connections and support strips; a layer is merged only when no repair holds it.

#include "layers/Layers.h"
#include "layout/Layout.h"
#include "stability/Stability.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace origamic {

struct RefinementParams {
    double minLayerAreaMm2 = 5;   ///< Smaller layers are unprintable slivers: a neighbour absorbs them before layout.
    double reRankSteps = 1;       ///< Re-ranking may reorder two layers whose measured distances differ by at most this many κ.
    int maxLayers = 0;            ///< At most this many layers in the card (a teacher's first card); 0 = no limit.
    int maxRounds = 60;           ///< Repair-or-merge rounds before giving up.
    bool shareRounds = true;      ///< The starts share the rounds they lay out alike (off only to show it changes no card).
    /// The model's depth, when the pipeline has it, judges the starts and runs the faithful start
    /// (ModelDepth); off for the suggestion search's coarse pass, which only ranks its candidates.
    bool byModelDepth = true;
    void validate() const;        ///< Throws ParameterError naming the option.
    bool operator==(const RefinementParams&) const = default;
};

/// What holds a layer in the finished card, read from its folds.
enum class HoldKind {
    Ground,        ///< It stands on the ground where the model does.
    GroundStrip,   ///< A strip of its own down to the ground through empty front view.
    SupportStrip,  ///< A strip down to the ground in front of a deeper layer, hiding part of it.
    Shelf,         ///< It stands on the top connection of a lower, shallower layer (a step on a step).
    Connections,   ///< Only connections to rigid patches hold it (it is rigid by the linkage).
    Unheld,        ///< Nothing holds it: the card is not rigid.
    Hidden,        ///< It has no patch on the sheet: layers in front took all of its area.
};

struct LayerHold {
    int layer = 0;                ///< Layer id in the final layout.
    HoldKind kind = HoldKind::Unheld;
    int onLayer = 0;              ///< Shelf: the layer whose connection it stands on.
    bool shoulder = false;        ///< Shelf: that connection also folds into the backdrop or another layer beside it.
    double hiddenMm2 = 0;         ///< SupportStrip: front-view area of deeper layers the strip hides.
    int measuredRank = 0;         ///< Its rank by measured depth (eq. 4.4 order) before any re-ranking.
    int rank = 0;                 ///< Its rank in the card.
    double depthErrorMm = 0;      ///< |rank − measuredRank| · κ: what a re-rank cost the relief.
    bool rigid = false;
    bool chosen = false;          ///< It is held the way the user chose (a HoldShelf or HoldStrip edit).
    std::vector<std::string> repairs;  ///< What was done for it and why other repairs failed, in order.
    std::string describe() const;      ///< "stands on layer 2's shelf, re-ranked 1 → 3 (12.0 mm)…"
};

struct RefinementResult {
    SheetLayout layout;                ///< The final layout.
    StabilityReport stability;         ///< Of the final layout.
    StabilityReport initialStability;  ///< Of the first layout, before any repair: its verdicts (for teaching), no motions.
    std::vector<std::string> log;      ///< One line per repair, re-rank or merge.
    std::vector<LayerHold> holds;      ///< One per layer of the final layout, ascending ids.
    std::string failure;               ///< Empty when rigid; else why the card could not be made rigid.
    bool cancelled = false;
    int sharedRounds = 0;              ///< Rounds a start took from another start instead of making them again.
};

/// Absorbs layers smaller than minLayerAreaMm2 into the neighbour with the longest shared border
/// (an island sliver leaves the card). Each absorption is noted in `log`.
void absorbSlivers(LayerSet& set, const LayerParams& layerParams, const RefinementParams& params,
                   std::vector<std::string>& log);

/// The rank order nearest the measured one (eq. 4.4 / paper eq. 4) in which every layer with
/// `lift[id]` stands behind the layer it rests on, so that layer's shelf can hold it; a lift is
/// dropped where the measured distances differ by more than reRankSteps·κ. Applies the ranks and
/// returns them per layer id ([0] unused); `measuredRank` gets the ranks before any lift.
std::vector<int> rankForSupport(LayerSet& set, const LayerParams& layerParams, const RefinementParams& params,
                                const std::vector<char>& lift, std::vector<int>* measuredRank = nullptr);

/// The layer under most of `id`'s bottom edge and whether rankForSupport may lift `id` behind it.
int restingLayer(const LayerSet& set, int id);
bool mayLift(const LayerSet& set, int id, const LayerParams& layerParams, const RefinementParams& params);

/// The whole loop. `cancelled` (may be empty) is asked every round; true abandons the run.
/// `layersToBeat` (may be null) is the count of layers of at least 1 % in the best rigid, faithful
/// card seen so far, shared by several calls (the depth-band search): a start that merges below it
/// is abandoned, and a better card raises it.
/// RefinementResult::failure of a run stopped by `layersToBeat`: it could not win.
inline constexpr char kAbandonedFailure[] = "abandoned: fewer layers left than another start kept";

/// The model's distance in front of the backdrop per front-view pixel, when the caller measured it
/// (the pipeline's projection): the starts are then compared by depth agreement too, and one start
/// merges a layer nothing holds into the neighbour that keeps the card's depths nearest the model's.
struct ModelDepth {
    const FloatMap* distanceMm = nullptr;
    const Mask* coverage = nullptr;
    explicit operator bool() const { return distanceMm && coverage; }
};

RefinementResult refine(LayerSet layers, const LayerParams& layerParams, const LayoutParams& layoutParams,
                        const RefinementParams& params, const std::function<bool()>& cancelled = {},
                        std::atomic<int>* layersToBeat = nullptr, ModelDepth model = {});

/// Spearman rank correlation, over the front view's pixels where the model is seen, of the model's
/// distance in front of the backdrop and the distance of the card's layer there (0 when undefined).
double depthAgreementOf(const SheetLayout& layout, const FloatMap& distanceMm, const Mask& coverage);

/// Below this silhouette IoU the card no longer reads as the model.
inline constexpr double kFaithfulIoU = 0.85;

/// How good a finished card is for its users, in the order they judge it: rigid and faithful first,
/// then layers held as the user chose, layers of at least 1 % of the front view, distinct distances
/// among them, depth agreement (filled by refine when given the model's depth, or by a caller that
/// measured it), the least hidden area and the least depth error.
struct CardMerit {
    bool rigid = false;  ///< Rigid, and its front view still the model's (IoU ≥ kFaithfulIoU).
    bool stands = false; ///< Rigid with no failure, whatever its IoU: a card that stands beats one that does not.
    int chosen = 0;      ///< Layers held as the user chose: a choice outranks every other merit.
    int layers = 0, distances = 0;
    double agreement = 0;
    double hiddenMm2 = 0, depthError = 0;
    std::string undrawable;  ///< Why the drawing cannot keep the card (thinFaces), which then neither stands nor is rigid.
    bool operator<(const CardMerit& o) const;
};
CardMerit meritOf(const SheetLayout& layout, const StabilityReport& stability, const std::string& failure,
                  const std::vector<LayerHold>& holds, const Mask& silhouette);

/// What holds each layer of `layout`, read from its folds and the linkage.
std::vector<LayerHold> holdsOf(const SheetLayout& layout, const StabilityReport& stability);

const char* holdKindName(HoldKind kind);

/// What would hold `layer` of a `layout`, forecast without a rerun (the layer graph's menu): standing
/// on each layer of `shelves` (moved one κ behind it unless already behind, as a re-rank would, and
/// given its shelf with shoulders by reinforceLayer, in the card with its other repairs or laid out
/// afresh in the new order, as the rerun's starts do), or
/// a strip down to the ground nearest its own x (addStripAt) with the connections reinforceLayer
/// gives it, added to the layout as it is. The rerun's refinement decides in the end.
struct HoldForecast {
    std::vector<char> onShelf;  ///< Per entry of `shelves`: rigid there.
    bool stripFits = false;     ///< Some column takes a strip from it down to the ground.
    bool byStrip = false;       ///< Rigid with that strip.
};
HoldForecast forecastHolds(const SheetLayout& layout, int layer, const std::vector<int>& shelves,
                           const LayoutParams& params);

/// Whether `layer` of a finished `layout` would still be rigid at each of `distancesMm`, with its
/// connections and strips kept: the sheet is rebuilt and the linkage asked, without a rerun (the
/// layer graph's hints while a node is dragged to another rank).
std::vector<char> rigidAtDistances(const SheetLayout& layout, int layer, const std::vector<double>& distancesMm);

/// Intersection over union of the pop-up's front view (layer patches at 90°) and the silhouette.
double silhouetteIoU(const SheetLayout& layout, const Mask& silhouette);  ///< "ground", "ground strip", "support strip", "shelf", …

} // namespace origamic
