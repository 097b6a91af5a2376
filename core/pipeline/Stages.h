#pragma once
// generateCard in three steps, for callers that keep earlier stages and rerun only from the first
// stage a change affects (the studio): projection, shape, then layers + layout + refinement.

#include "pipeline/Pipeline.h"

namespace origamic {

enum class PipelineStage { Projection = 0, Shape = 1, Layout = 2 };

/// The stage whose run timed `name` in CardResult::times: "project", "shape.…", else the layout's
/// ("layers", "layout+refinement", and the studio's "outline").
PipelineStage stageOfTime(const std::string& name);

/// Fills result.projection; clears everything downstream. Validates params.
void runProjectionStage(const Scene& scene, const PipelineParams& params, CardResult& result);
/// Needs result.projection; fills result.shape and clears the layout stage.
void runShapeStageOf(const PipelineParams& params, CardResult& result);
/// Needs result.shape; fills layers, layout, stability, refinement log, failure and IoU. Stops early,
/// with `result.cancelled`, when params.cancelled says so (checked before and during the refinement).
/// `layersToBeat` (may be null) is shared by the runs of a search (refinement/Refinement.h refine).
/// With a search on and `result.choice` made under parameters sameCutChoice accepts (a rerun for other
/// layer edits), the card is laid out once in the chosen mode and the search's log lines kept.
void runLayoutStage(const PipelineParams& params, CardResult& result, std::atomic<int>* layersToBeat = nullptr);

/// The depth bands the automatic search tries, in the order tried: the thesis' segments first.
const std::vector<double>& autoDepthBandsMm();

/// The depth quantizations the automatic search tries, in the order tried.
const std::vector<DepthMode>& autoDepthModes();

/// runShapeStageOf then runLayoutStage. With params.shape.searchDepthBands, the segments are cut at
/// each of autoDepthBandsMm(); with params.layers.searchDepthModes, each cut's layers are quantized
/// in each of autoDepthModes(). Each such card is made, and the best (CardMerit, agreement measured)
/// is kept whole: its shape, layers and layout; the refinement log says what each try gave.
/// Layer edits (params.edits) name layers of the card made without them, so the band is chosen
/// without them and the edits are then applied to that band's layers.
/// `improved` (may be empty) gets each card better than those before it while bands remain, so a
/// window can show it before the search ends.
void runShapeAndLayoutStages(const PipelineParams& params, CardResult& result,
                             const std::function<void(const CardResult&)>& improved = {});

/// True when a cut chosen by runShapeAndLayoutStages under `chosenUnder` is the one it chooses under
/// `now`: the layer, connection and refinement parameters by which it judges each cut's card are the
/// same. Layer edits are not among them (a cut is chosen without them, then edited).
bool sameCutChoice(const PipelineParams& chosenUnder, const PipelineParams& now);

/// True, with `result` marked cancelled, when the caller's hook asks to abandon the run.
bool stopIfCancelled(const PipelineParams& params, CardResult& result);

} // namespace origamic
