// The whole pipeline in one call: the cancellation hook a worker thread uses to drop a stale run.
#include "TestPaths.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"

#include <gtest/gtest.h>

using namespace origamic;

namespace {

Scene bunny()
{
    Scene scene;
    scene.models.push_back({loadMesh(test::sampleModel()), {}});
    return scene;
}

PipelineParams smallCard()
{
    PipelineParams params;
    params.card.pxPerMm = 2;  // quick, still several layers
    return params;
}

} // namespace

TEST(Pipeline, HookThatNeverCancelsChangesNothing)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    const CardResult plain = generateCard(scene, params);
    int calls = 0;
    params.cancelled = [&] {
        ++calls;
        return false;
    };
    const CardResult hooked = generateCard(scene, params);
    EXPECT_FALSE(hooked.cancelled);
    EXPECT_EQ(hooked.failure, plain.failure);
    EXPECT_EQ(hooked.layout.sheet, plain.layout.sheet);
    EXPECT_EQ(hooked.layout.connections.size(), plain.layout.connections.size());
    EXPECT_EQ(hooked.refinementLog, plain.refinementLog);
    // Before projection, shape, layers and the refinement, and once per refinement round.
    EXPECT_GE(calls, 4 + static_cast<int>(plain.refinementLog.empty() ? 0 : 1));
}

TEST(Pipeline, CancelledBeforeTheStartDoesNoWork)
{
    PipelineParams params = smallCard();
    params.cancelled = [] { return true; };
    const CardResult r = generateCard(bunny(), params);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.failure, "cancelled");
    EXPECT_FALSE(r.rigid());
    EXPECT_TRUE(r.projection.coverage.empty());
    EXPECT_TRUE(r.times.empty());
}

TEST(Pipeline, CancelledBetweenStagesKeepsTheStagesDone)
{
    // The third question comes after the shape stage: projection and segments are there, no layers.
    PipelineParams params = smallCard();
    int calls = 0;
    params.cancelled = [&] { return ++calls >= 3; };
    const CardResult r = generateCard(bunny(), params);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.failure, "cancelled");
    EXPECT_EQ(calls, 3);
    EXPECT_FALSE(r.projection.coverage.empty());
    EXPECT_FALSE(r.shape.segmentInfo.empty());
    EXPECT_TRUE(r.initialLayers.layers.empty());
    EXPECT_TRUE(r.layout.sheet.empty());
}

TEST(Pipeline, CancelledRefinementStopsAtTheNextRound)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    const CardResult full = generateCard(scene, params);
    ASSERT_FALSE(full.initialStability.rigid) << "the bunny's first layout needs refinement, so rounds are asked";

    CardResult r;
    r.initialLayers = full.initialLayers;
    int calls = 0;
    params.cancelled = [&] { return ++calls >= 1; };
    refineUntilRigid(r.initialLayers, params, r);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.failure, "cancelled");
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(r.refinementLog.empty()) << "no round ran";
    EXPECT_FALSE(r.layout.sheet.empty()) << "the first layout is there";
}
