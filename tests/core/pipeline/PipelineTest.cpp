// The whole pipeline in one call: the cancellation hook a worker thread uses to drop a stale run.
#include "TestPaths.h"
#include "common/Error.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "pipeline/Stages.h"

#include <gtest/gtest.h>

#include <functional>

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

/// The small card from the thesis' segments alone, in one quantization: the stages without a search.
PipelineParams oneCutCard()
{
    PipelineParams params = smallCard();
    params.shape.searchDepthBands = false;
    params.layers.searchDepthModes = false;
    return params;
}

/// A delete of `card`'s smallest first layer: a graph edit the studio reruns the layout stage for.
GraphEdit deleteSmallestLayer(const CardResult& card)
{
    const Layer* smallest = &card.initialLayers.layers.front();
    for (const Layer& l : card.initialLayers.layers)
        if (l.pixelCount < smallest->pixelCount) smallest = &l;
    GraphEdit del;
    del.kind = GraphEdit::Kind::Delete;
    del.anchorMm = smallest->anchorMm;
    return del;
}

/// The cancel hook's calls (one per refinement round and stage) while `run` runs: the work it did.
int hookCalls(PipelineParams params, const std::function<void(const PipelineParams&)>& run)
{
    int calls = 0;
    params.cancelled = [&] {
        ++calls;
        return false;
    };
    run(params);
    return calls;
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

TEST(PipelineMemory, GrowsWithThePixelsOfTheFrontView)
{
    const CardSpec base{150, 200, 5};  // 750 x 500 pixels
    CardSpec finer = base;
    finer.pxPerMm = 10;
    EXPECT_EQ(pipelineMemoryBytes(base), static_cast<std::uint64_t>(750.0 * 500 * pipelineBytesPerPixel));
    EXPECT_EQ(pipelineMemoryBytes(finer), 4 * pipelineMemoryBytes(base));
    EXPECT_GT(physicalMemoryBytes(), std::uint64_t{1} << 28);
}

TEST(PipelineMemory, ACardTheMachineCannotHoldIsRefusedWithWhatItNeeds)
{
    const CardSpec huge{2000, 2000, 20};  // 40000 x 20000 pixels
    try {
        checkCardFitsInMemory(huge);
        FAIL() << "a 2 m x 2 m card at 20 px/mm was accepted";
    } catch (const ParameterError& e) {
        const std::string m = e.what();
        EXPECT_EQ(e.name(), "--px-per-mm");
        EXPECT_NE(m.find("a 2000 x 2000 mm card at 20 px/mm (40000 x 20000 pixels) needs about 134.1 GiB"), std::string::npos) << m;
        EXPECT_NE(m.find("this machine has"), std::string::npos) << m;
    }
    // The same card at 5 px/mm fits in 16 GiB and not in 1 GiB, whose figure the message gives.
    const CardSpec coarse{2000, 2000, 5};
    EXPECT_NO_THROW(checkCardFitsInMemory(coarse, std::uint64_t{16} << 30));
    try {
        checkCardFitsInMemory(coarse, std::uint64_t{1} << 30);
        FAIL() << "8.4 GiB fitted into 1 GiB";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("needs about 8.4 GiB of memory; this machine has 1.0 GiB"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(checkCardFitsInMemory(CardSpec{}));
}

TEST(PipelineMemory, GenerateCardRefusesBeforeAllocatingAnything)
{
    PipelineParams params;
    params.card = {2000, 2000, 20};
    if (physicalMemoryBytes() >= pipelineMemoryBytes(params.card)) GTEST_SKIP() << "this machine could hold it";
    EXPECT_THROW(generateCard(Scene{}, params), ParameterError);
}

namespace {

/// A card's merit as the searches judge it, its depth agreement filled.
CardMerit meritOfCard(const CardResult& c)
{
    CardMerit m = meritOf(c.layout, c.stability, c.failure, c.holds, c.projection.coverage);
    m.agreement = c.depthAgreement;
    return m;
}

} // namespace

TEST(DepthBandSearch, KeepsTheBestOfTheCardsEachBandMakes)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    ASSERT_TRUE(params.shape.searchDepthBands) << "the search is the default";
    const CardResult searched = generateCard(scene, params);
    ASSERT_TRUE(searched.rigid()) << searched.failure;
    const CardMerit kept = meritOfCard(searched);
    bool madeByABand = false;
    for (double band : autoDepthBandsMm()) {
        PipelineParams fixed = params;
        fixed.shape.searchDepthBands = false;
        fixed.shape.depthBandMm = band;
        const CardResult alone = generateCard(scene, fixed);
        EXPECT_FALSE(kept < meritOfCard(alone)) << "the " << band << " mm band alone makes a better card";
        if (band == searched.shape.depthBandMm) {
            madeByABand = true;
            EXPECT_EQ(searched.layout.sheet, alone.layout.sheet) << "the kept card is that band's card";
            EXPECT_EQ(searched.shape.segments.pixels, alone.shape.segments.pixels);
            // The search makes the kept cut's shape again at its end: all of it, as that cut made it.
            EXPECT_EQ(searched.shape.shading, alone.shape.shading);
            EXPECT_EQ(searched.shape.depthEdges, alone.shape.depthEdges);
            EXPECT_EQ(searched.shape.pieces, alone.shape.pieces);
            EXPECT_EQ(searched.shape.unmergedSegments, alone.shape.unmergedSegments);
            EXPECT_EQ(searched.shape.segmentInfo.size(), alone.shape.segmentInfo.size());
            EXPECT_FALSE(searched.shape.times.empty()) << "the kept cut's shape times stay";
        }
    }
    EXPECT_TRUE(madeByABand) << searched.shape.depthBandMm << " mm is not a band of the search";
    ASSERT_FALSE(searched.refinementLog.empty());
    EXPECT_EQ(searched.refinementLog.front().rfind("segments cut ", 0), 0u) << searched.refinementLog.front();
}

TEST(DepthBandSearch, ShowsEachBetterCardWhileBandsRemain)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    CardResult result;
    runProjectionStage(scene, params, result);
    std::vector<CardMerit> shown;
    runShapeAndLayoutStages(params, result, [&](const CardResult& better) {
        EXPECT_FALSE(better.projection.coverage.empty()) << "a card shown has its projection";
        const CardMerit m = meritOfCard(better);
        if (!shown.empty()) {
            EXPECT_TRUE(shown.back() < m) << "each card shown is better than the one before";
        }
        shown.push_back(m);
    });
    ASSERT_FALSE(shown.empty()) << "the thesis' segments' card comes first, before the bands";
    const CardMerit final = meritOfCard(result);
    EXPECT_FALSE(final < shown.back());
}

TEST(DepthModeSearch, KeepsTheBetterOfRankAndLongestPath)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    params.shape.searchDepthBands = false;
    ASSERT_TRUE(params.layers.searchDepthModes) << "the search is the default";
    const CardResult searched = generateCard(scene, params);
    ASSERT_TRUE(searched.rigid()) << searched.failure;
    const CardMerit kept = meritOfCard(searched);
    bool madeByAMode = false;
    for (DepthMode mode : autoDepthModes()) {
        PipelineParams fixed = params;
        fixed.layers.searchDepthModes = false;
        fixed.layers.mode = mode;
        const CardResult alone = generateCard(scene, fixed);
        EXPECT_FALSE(kept < meritOfCard(alone)) << depthModeName(mode) << " alone makes a better card";
        if (mode == searched.initialLayers.mode) {
            madeByAMode = true;
            EXPECT_EQ(searched.layout.sheet, alone.layout.sheet) << "the kept card is that mode's card";
        }
    }
    EXPECT_TRUE(madeByAMode) << depthModeName(searched.initialLayers.mode) << " is not a mode of the search";
    ASSERT_GE(searched.refinementLog.size(), 3u);
    EXPECT_EQ(searched.refinementLog.front().rfind("layers quantized 2 ways, the best card kept (", 0), 0u)
        << searched.refinementLog.front();
    EXPECT_EQ(searched.refinementLog[1].rfind("  rank: ", 0), 0u) << searched.refinementLog[1];
    EXPECT_EQ(searched.refinementLog[2].rfind("  longest-path: ", 0), 0u) << searched.refinementLog[2];
}

TEST(DepthModeSearch, LayerEditsApplyInTheModeChosenWithoutThem)
{
    const Scene scene = bunny();
    PipelineParams params = smallCard();
    params.shape.searchDepthBands = false;
    const CardResult plain = generateCard(scene, params);
    ASSERT_TRUE(plain.rigid()) << plain.failure;
    ASSERT_GE(plain.initialLayers.layers.size(), 2u);
    // Deleting the smallest layer: the card is made again in the mode the search kept.
    params.edits.push_back(deleteSmallestLayer(plain));
    const CardResult edited = generateCard(scene, params);
    EXPECT_EQ(edited.initialLayers.mode, plain.initialLayers.mode);
    EXPECT_EQ(edited.initialLayers.layers.size() + 1, plain.initialLayers.layers.size());
}

TEST(DepthBandSearch, AFixedBandIsNotSearched)
{
    PipelineParams params = smallCard();
    params.shape.searchDepthBands = false;
    params.shape.depthBandMm = 4;
    const CardResult r = generateCard(bunny(), params);
    EXPECT_EQ(r.shape.depthBandMm, 4);
    for (const std::string& line : r.refinementLog) EXPECT_EQ(line.rfind("segments cut ", 0), std::string::npos) << line;
}

TEST(DepthBandSearch, TheCutChosenStandsUnlessWhatJudgesItsCardsChanged)
{
    const PipelineParams chosenUnder = smallCard();
    PipelineParams now = chosenUnder;
    now.edits.push_back(GraphEdit{GraphEdit::Kind::Delete, {1, 2}, {}, 0, false});
    now.shape.k += 0.1;  // a shape input reruns the search anyway; it does not judge the cards
    EXPECT_TRUE(sameCutChoice(chosenUnder, now)) << "cuts are chosen without the layer edits";
    now = chosenUnder;
    now.layout.minConnectionMm += 1;
    EXPECT_FALSE(sameCutChoice(chosenUnder, now));
    now = chosenUnder;
    now.layers.kappaMm += 1;
    EXPECT_FALSE(sameCutChoice(chosenUnder, now));
    now = chosenUnder;
    now.refinement.minLayerAreaMm2 += 1;
    EXPECT_FALSE(sameCutChoice(chosenUnder, now));
    now = chosenUnder;
    now.maxRefinements += 1;
    EXPECT_FALSE(sameCutChoice(chosenUnder, now));
}

TEST(RoundSharing, TheStartsShareRoundsAndMakeTheCardsTheyMakeAlone)
{
    // The refinement's starts take rounds from each other (RoundMemo): on every cut and in both
    // quantizations the card, its notes and its log must be the ones made with every round laid out.
    const Scene scene = bunny();
    int shared = 0;
    for (double band : {0.0, 6.0, 4.0, 2.0})
        for (DepthMode mode : {DepthMode::Rank, DepthMode::LongestPath}) {
            SCOPED_TRACE(std::to_string(band) + " mm bands, " + depthModeName(mode));
            PipelineParams params = smallCard();
            params.shape.searchDepthBands = false;
            params.shape.depthBandMm = band;
            params.layers.searchDepthModes = false;
            params.layers.mode = mode;
            const CardResult card = generateCard(scene, params);
            ASSERT_FALSE(card.initialLayers.layers.empty()) << card.failure;
            RefinementParams alone = params.refinement;
            alone.shareRounds = false;
            const RefinementResult with = refine(card.initialLayers, params.layers, params.layout, params.refinement);
            const RefinementResult without = refine(card.initialLayers, params.layers, params.layout, alone);
            shared += with.sharedRounds;
            EXPECT_EQ(without.sharedRounds, 0);
            EXPECT_EQ(with.failure, without.failure);
            EXPECT_EQ(with.stability.rigid, without.stability.rigid);
            EXPECT_TRUE(with.layout.front == without.layout.front) << "the front views differ";
            EXPECT_TRUE(with.layout.sheet == without.layout.sheet) << "the sheets differ";
            EXPECT_TRUE(with.layout.layers.layers == without.layout.layers.layers) << "the layers differ";
            EXPECT_EQ(with.layout.notes, without.layout.notes);
            EXPECT_EQ(with.log, without.log);
            ASSERT_EQ(with.holds.size(), without.holds.size());
            for (std::size_t i = 0; i < without.holds.size(); ++i) EXPECT_EQ(with.holds[i].describe(), without.holds[i].describe());
            EXPECT_EQ(with.initialStability.layers.size(), without.initialStability.layers.size());
            EXPECT_EQ(with.stability.linkage.modes.size(), without.stability.linkage.modes.size());
        }
    EXPECT_GT(shared, 0) << "no round was shared: the test shows nothing";
}

TEST(Pipeline, TheLayoutStageGivesTheShapeStagesMapsBack)
{
    // The refinement parks the shape stage's label maps as runs: finished or cancelled, they come back.
    const Scene scene = bunny();
    PipelineParams params = oneCutCard();
    CardResult r;
    runProjectionStage(scene, params, r);
    runShapeStageOf(params, r);
    const ShapeResult before = r.shape;
    ASSERT_FALSE(before.segments.pixels.empty());
    runLayoutStage(params, r);
    ASSERT_FALSE(r.cancelled);
    ASSERT_FALSE(r.layout.sheet.empty());
    EXPECT_EQ(r.shape.pieces, before.pieces);
    EXPECT_EQ(r.shape.grownSegments, before.grownSegments);
    EXPECT_EQ(r.shape.unmergedSegments, before.unmergedSegments);
    EXPECT_EQ(r.shape.segments, before.segments);

    int calls = 0;
    params.cancelled = [&] { return ++calls >= 2; };  // inside the refinement
    runLayoutStage(params, r);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.shape.segments, before.segments);
    EXPECT_EQ(r.shape.pieces, before.pieces);
}

TEST(Stages, EachTimeNamesTheStageThatMadeIt)
{
    // The studio shows a rerun's own times and names the kept stages by stageOfTime: every figure a
    // stage adds must map to that stage, and a rerun must keep the earlier stages' figures alone.
    const Scene scene = bunny();
    PipelineParams params = oneCutCard();
    CardResult r;
    const auto addedBy = [&](PipelineStage stage, const std::function<void()>& run) {
        const std::size_t before = r.times.size();
        run();
        ASSERT_GT(r.times.size(), before);
        for (std::size_t i = before; i < r.times.size(); ++i) EXPECT_EQ(stageOfTime(r.times[i].stage), stage) << r.times[i].stage;
    };
    addedBy(PipelineStage::Projection, [&] { runProjectionStage(scene, params, r); });
    addedBy(PipelineStage::Shape, [&] { runShapeStageOf(params, r); });
    const StageTimes kept = r.times;
    addedBy(PipelineStage::Layout, [&] { runLayoutStage(params, r); });
    const std::size_t laidOut = r.times.size();
    runLayoutStage(params, r);
    ASSERT_EQ(r.times.size(), laidOut);
    for (std::size_t i = 0; i < kept.size(); ++i) {
        EXPECT_EQ(r.times[i].stage, kept[i].stage);
        EXPECT_EQ(r.times[i].milliseconds, kept[i].milliseconds);
    }
}

TEST(SearchChoice, AnEditsRerunLaysOutTheEditedCardAloneAsAFreshRunMakesIt)
{
    // The studio's graph edit reruns the layout stage on the kept cut: the search's choice, made
    // without edits, stands, so only the edited card is made, and it is the fresh run's card and log.
    const Scene scene = bunny();
    for (const bool bands : {true, false}) {
        SCOPED_TRACE(bands ? "cut and mode searched" : "mode searched");
        PipelineParams params = smallCard();
        params.shape.searchDepthBands = bands;
        CardResult kept;
        runProjectionStage(scene, params, kept);
        runShapeAndLayoutStages(params, kept);
        ASSERT_TRUE(kept.rigid()) << kept.failure;
        ASSERT_TRUE(kept.choice);
        EXPECT_EQ(kept.choice->mode, kept.initialLayers.mode);
        EXPECT_TRUE(kept.choice->chosenUnder.edits.empty());
        EXPECT_FALSE(kept.choice->chosenUnder.cancelled) << "the caller's hook is not kept";

        PipelineParams edited = params;
        edited.edits.push_back(deleteSmallestLayer(kept));
        CardResult rerun = kept;
        const int rerunCalls = hookCalls(edited, [&](const PipelineParams& p) { runLayoutStage(p, rerun); });
        const CardResult fresh = generateCard(scene, edited);
        ASSERT_FALSE(rerun.cancelled);
        EXPECT_EQ(rerun.layout.sheet, fresh.layout.sheet);
        EXPECT_EQ(rerun.refinementLog, fresh.refinementLog);
        EXPECT_EQ(rerun.initialLayers.layers.size() + 1, kept.initialLayers.layers.size());
        ASSERT_TRUE(rerun.choice) << "the choice stays for the next edit";
        EXPECT_EQ(rerun.choice.get(), kept.choice.get()) << "the same choice, not made again";

        // The work of laying out that one card in the chosen mode, not the modes' search again (at least
        // two layouts more). The starts' threads share rounds as they meet, so the count moves by a few.
        PipelineParams oneMode = edited;
        oneMode.shape.searchDepthBands = false;
        oneMode.layers.searchDepthModes = false;
        oneMode.layers.mode = kept.choice->mode;
        CardResult alone = kept;
        const int aloneCalls = hookCalls(oneMode, [&](const PipelineParams& p) { runLayoutStage(p, alone); });
        EXPECT_LT(rerunCalls, 2 * aloneCalls) << aloneCalls << " for the one card";
        EXPECT_EQ(alone.layout.sheet, rerun.layout.sheet);

        if (!bands) continue;
        // The edit undone: the unedited card and its whole log, as the search made them.
        CardResult undone = rerun;
        runLayoutStage(params, undone);
        EXPECT_EQ(undone.layout.sheet, kept.layout.sheet);
        EXPECT_EQ(undone.refinementLog, kept.refinementLog);

        // Another κ judges the cards otherwise: the choice does not stand and the modes are searched.
        PipelineParams otherKappa = edited;
        otherKappa.layers.kappaMm += 1;
        CardResult other = kept;
        runLayoutStage(otherKappa, other);
        ASSERT_FALSE(other.refinementLog.empty());
        EXPECT_EQ(other.refinementLog.front().rfind("layers quantized ", 0), 0u) << other.refinementLog.front();
    }
}
