#pragma once
// The whole method in one call: scene → projection → shape → layers → layout → stability →
// refinement until the card is rigid (thesis §5.4, GEOMETRY.md), with each stage timed.

#include "common/Stopwatch.h"
#include "layers/Layers.h"
#include "layout/Layout.h"
#include "mesh/Placement.h"
#include "projection/Projection.h"
#include "refinement/Refinement.h"
#include "shape/Shape.h"
#include "stability/Stability.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace origamic {

struct CardOutline;

struct PipelineParams {
    CardSpec card;
    ShapeParams shape;
    LayerParams layers;
    LayoutParams layout;
    std::vector<MergeGroup> merges;
    std::vector<GraphEdit> edits;
    RefinementParams refinement;  ///< Slivers, re-ranking, --max-layers.
    int maxRefinements = 60;  ///< Repair-or-merge rounds before giving up.
    /// Optional: asked between stages and at each refinement round; true abandons the run (a
    /// worker thread whose parameters went stale). Must be cheap and thread-safe.
    std::function<bool()> cancelled;
    void validate() const;    ///< Throws ParameterError naming the first bad parameter.
};

/// What a search (runShapeAndLayoutStages, runLayoutStage) chose for the card without the layer
/// edits: an edit's rerun under the same parameters lays out the edited card alone (pipeline/Stages.h).
struct SearchChoice {
    PipelineParams chosenUnder;         ///< Without edits; sameCutChoice says whether it still holds.
    DepthMode mode = DepthMode::Rank;   ///< The quantization kept.
    std::vector<std::string> editedLog;    ///< The lines the search puts before an edited card's own log.
    std::vector<std::string> uneditedLog;  ///< … and before the unedited card's.
};

struct CardResult {
    ProjectionMaps projection;
    ShapeResult shape;
    LayerSet initialLayers;            ///< Before the refinement merged any layer.
    SheetLayout layout;                ///< The final layout.
    StabilityReport stability;         ///< Of the final layout.
    StabilityReport initialStability;  ///< Of the first layout, before refinement (for teaching).
    std::vector<std::string> refinementLog;  ///< One line per repair, re-rank or merge.
    std::vector<LayerHold> holds;      ///< What holds each layer of `layout` (refinement/Refinement.h).
    std::string failure;               ///< Empty when rigid; else why the card could not be made rigid.
    double silhouetteIoU = 0;          ///< Pop-up front view against the model's silhouette.
    double depthAgreement = 0;         ///< Spearman correlation of model depth and card distance over the front view.
    StageTimes times;
    bool cancelled = false;            ///< PipelineParams::cancelled said stop; `failure` is "cancelled".
    /// The cut curves and folds of `layout` (output/CardOutline.h) when a caller fitted them: the
    /// studio's worker thread does, so the window only draws them; generateCard leaves it empty.
    std::shared_ptr<const CardOutline> outline;
    /// Set by a search, cleared with the layout it chose for; shared, since the studio copies results.
    std::shared_ptr<const SearchChoice> choice;
    bool rigid() const { return failure.empty() && stability.rigid; }
};

/// Bytes of memory the stages' rasters take for `card`: pipelineBytesPerPixel for each front-view pixel
/// (measured on the bundled bunny, docs/reliability.md), the part that grows with the card and resolution.
inline constexpr double pipelineBytesPerPixel = 180;
std::uint64_t pipelineMemoryBytes(const CardSpec& card);

/// The physical memory of this machine in bytes (0 when it cannot be told).
std::uint64_t physicalMemoryBytes();

/// Refuses up front a card and resolution this machine cannot hold: throws ParameterError("--px-per-mm")
/// naming the card, the memory it would need and the memory there is, when pipelineMemoryBytes(card)
/// exceeds `availableBytes` (physicalMemoryBytes() when 0). generateCard calls it after validate().
void checkCardFitsInMemory(const CardSpec& card, std::uint64_t availableBytes = 0);

/// Runs every stage. Never throws for a card that cannot be made rigid: `failure` says why.
/// Throws ParameterError for bad parameters. A cancelled run returns early with `cancelled` set,
/// `failure == "cancelled"` and only the stages finished so far filled in.
CardResult generateCard(const Scene& scene, const PipelineParams& params);

/// The refinement alone (refinement/Refinement.h): repairs, then merges, until the linkage is
/// rigid. Fills layout, stability, log, holds and failure of `result`.
void refineUntilRigid(LayerSet layers, const PipelineParams& params, CardResult& result,
                      std::atomic<int>* layersToBeat = nullptr);

/// Spearman rank correlation, over the front-view pixels both the model and a layer cover, of the
/// model's distance in front of the backdrop and the card's (ties ranked by their mean); 0 when
/// either side is constant.
double depthAgreement(const SheetLayout& layout, const ProjectionMaps& projection);

} // namespace origamic
