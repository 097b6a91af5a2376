#include "pipeline/Stages.h"

#include <algorithm>

namespace origamic {

namespace {

/// Drops the times of `stage` and of every later stage, so a rerun reports fresh figures only.
void dropTimesFrom(StageTimes& times, PipelineStage stage)
{
    auto later = [stage](const StageTime& t) {
        const bool shape = t.stage.rfind("shape.", 0) == 0;
        const bool layout = t.stage == "layers" || t.stage == "layout+refinement" || t.stage == "outline";
        switch (stage) {
        case PipelineStage::Projection: return true;
        case PipelineStage::Shape: return shape || layout;
        case PipelineStage::Layout: return layout;
        }
        return true;
    };
    times.erase(std::remove_if(times.begin(), times.end(), later), times.end());
}

void clearLayout(CardResult& result)
{
    result.initialLayers = {};
    result.layout = {};
    result.stability = {};
    result.initialStability = {};
    result.refinementLog.clear();
    result.failure.clear();
    result.cancelled = false;
    result.silhouetteIoU = 0;
    result.depthAgreement = 0;
    result.holds.clear();
    result.outline.reset();
}

} // namespace

void runProjectionStage(const Scene& scene, const PipelineParams& params, CardResult& result)
{
    params.validate();
    dropTimesFrom(result.times, PipelineStage::Projection);
    result.shape = {};
    clearLayout(result);
    Stopwatch clock;
    result.projection = project(scene, params.card);
    clock.lap(result.times, "project");
}

void runShapeStageOf(const PipelineParams& params, CardResult& result)
{
    dropTimesFrom(result.times, PipelineStage::Shape);
    clearLayout(result);
    result.shape = runShapeStage(result.projection, params.shape, params.merges);
    for (const StageTime& t : result.shape.times) result.times.push_back({"shape." + t.stage, t.milliseconds});
}

void runLayoutStage(const PipelineParams& params, CardResult& result)
{
    dropTimesFrom(result.times, PipelineStage::Layout);
    clearLayout(result);
    Stopwatch clock;
    result.initialLayers = buildLayers(result.shape, params.card, params.layers, params.edits);
    clock.lap(result.times, "layers");
    if (result.initialLayers.layers.empty()) {
        result.failure = "the model is not visible on the card; check its orientation, rotation and scale";
        return;
    }
    if (stopIfCancelled(params, result)) return;
    refineUntilRigid(result.initialLayers, params, result);
    clock.lap(result.times, "layout+refinement");
    if (result.cancelled) return;
    result.silhouetteIoU = silhouetteIoU(result.layout, result.projection.coverage);
    result.depthAgreement = depthAgreement(result.layout, result.projection);
}

} // namespace origamic
