#pragma once
// generateCard in three steps, for callers that keep earlier stages and rerun only from the first
// stage a change affects (the studio): projection, shape, then layers + layout + refinement.

#include "pipeline/Pipeline.h"

namespace origamic {

enum class PipelineStage { Projection = 0, Shape = 1, Layout = 2 };

/// Fills result.projection; clears everything downstream. Validates params.
void runProjectionStage(const Scene& scene, const PipelineParams& params, CardResult& result);
/// Needs result.projection; fills result.shape and clears the layout stage.
void runShapeStageOf(const PipelineParams& params, CardResult& result);
/// Needs result.shape; fills layers, layout, stability, refinement log, failure and IoU. Stops early,
/// with `result.cancelled`, when params.cancelled says so (checked before and during the refinement).
void runLayoutStage(const PipelineParams& params, CardResult& result);

/// True, with `result` marked cancelled, when the caller's hook asks to abandon the run.
bool stopIfCancelled(const PipelineParams& params, CardResult& result);

} // namespace origamic
