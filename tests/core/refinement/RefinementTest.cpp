// Repair before merge on hand-painted layers whose answers are known (GEOMETRY.md, "What holds a
// layer that does not reach the ground").
#include "HandLayouts.h"
#include "PaintedSegments.h"

#include "common/Error.h"
#include "pipeline/Pipeline.h"
#include "refinement/Refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

using namespace origamic;
using namespace origamic::test;

namespace {

// smallCard(): 100 x 100 mm at 2 px/mm, a front view of 200 x 100 px whose last row is the ground.

/// A wide layer A on the ground (rows 60..99, columns 20..179) and a narrower B resting on its
/// top (rows 30..59, columns 70..129). B's mean depth is the smaller: measured, B is in front.
LayerSet pile(double aMeasuredMm, double bMeasuredMm, const std::vector<GraphEdit>& edits = {})
{
    SegmentPainter p(smallCard());
    p.add(20, 60, 180, 100, 0.5);  // A
    p.add(70, 30, 130, 60, 0.4);   // B
    LayerSet set = buildLayers(p.result(), smallCard(), LayerParams{}, edits);
    set.layers[0].measuredMm = aMeasuredMm;
    set.layers[1].measuredMm = bMeasuredMm;
    return set;
}

const LayerHold& holdOf(const RefinementResult& r, int layer)
{
    const auto it = std::find_if(r.holds.begin(), r.holds.end(), [&](const LayerHold& h) { return h.layer == layer; });
    EXPECT_NE(it, r.holds.end()) << "no hold for layer " << layer;
    return *it;
}

std::string allLines(const RefinementResult& r)
{
    std::string s;
    for (const std::string& line : r.log) s += line + "\n";
    for (const std::string& n : r.layout.notes) s += "note: " + n + "\n";
    return s;
}

/// The refinement of painted layers with no sliver absorbed first (the stray pieces under test stay).
RefinementResult refineKeepingSlivers(const SegmentPainter& p)
{
    RefinementParams keepSlivers;
    keepSlivers.minLayerAreaMm2 = 0;
    return refine(buildLayers(p.result(), smallCard(), LayerParams{}), LayerParams{}, LayoutParams{}, keepSlivers);
}

} // namespace

TEST(Refinement, ALayerWithinOneStepStandsBehindWhatItRestsOnAndOnItsShelf)
{
    // B is measured 4 mm in front of A, less than κ = 6: re-ranked behind A, it stands on A's
    // top connection, which runs on to the backdrop beside B (the shoulder).
    const LayerSet set = pile(30, 34);
    ASSERT_EQ(set.layers.size(), 2u);
    ASSERT_LT(set.layers[1].rank, set.layers[0].rank) << "measured, B is in front";
    const RefinementResult r = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(r.failure.empty()) << r.failure << "\n" << allLines(r);
    ASSERT_TRUE(r.stability.rigid) << allLines(r);
    ASSERT_EQ(r.layout.layers.layers.size(), 2u) << "nothing merged\n" << allLines(r);
    const LayerHold& a = holdOf(r, 1);
    const LayerHold& b = holdOf(r, 2);
    EXPECT_EQ(a.kind, HoldKind::Ground);
    EXPECT_EQ(b.kind, HoldKind::Shelf) << b.describe();
    EXPECT_EQ(b.onLayer, 1);
    EXPECT_TRUE(b.shoulder) << b.describe();
    EXPECT_GT(r.layout.layers.layers[1].rank, r.layout.layers.layers[0].rank) << "B now behind A";
    EXPECT_DOUBLE_EQ(b.depthErrorMm, 6) << "one step from its measured rank";
    EXPECT_NE(b.describe().find("re-ranked from 0 to 1"), std::string::npos) << b.describe();
}

TEST(Refinement, ALayerBeyondTheReachIsNotReRankedAndStandsOnASupportStrip)
{
    // Measured 10 mm in front of A (more than one step): B keeps its place in front and needs the
    // ground; a strip down through A hides a column of A, and each piece of A is still held.
    const LayerSet set = pile(30, 40);
    const RefinementResult r = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(r.stability.rigid) << r.failure << "\n" << allLines(r);
    ASSERT_EQ(r.layout.layers.layers.size(), 2u) << allLines(r);
    EXPECT_LT(r.layout.layers.layers[1].rank, r.layout.layers.layers[0].rank) << "B stays in front";
    const LayerHold& b = holdOf(r, 2);
    EXPECT_EQ(b.kind, HoldKind::SupportStrip) << b.describe();
    EXPECT_GT(b.hiddenMm2, 0);
    EXPECT_DOUBLE_EQ(b.depthErrorMm, 0);
    EXPECT_TRUE(holdOf(r, 1).rigid);
}

TEST(Refinement, TheModelsDepthJudgesTheStartsAndLeavesAHeldCardAsItWas)
{
    // The pile of the previous case with the model's distance per pixel: B in front of A, as the
    // card has them. Nothing needs a merge, so the card is the one made without the model's depth,
    // and its depth agreement is what the pipeline measures of it.
    const LayerSet set = pile(30, 40);
    FloatMap distance(set.labels.width, set.labels.height, 0.0f);
    Mask coverage(set.labels.width, set.labels.height, 0);
    for (std::size_t i = 0; i < set.labels.pixels.size(); ++i) {
        if (set.labels.pixels[i] <= 0) continue;
        coverage.pixels[i] = 1;
        distance.pixels[i] = set.labels.pixels[i] == 1 ? 30.0f : 40.0f;
    }
    const RefinementResult without = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{});
    const RefinementResult with = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{}, {}, nullptr,
                                         ModelDepth{&distance, &coverage});
    ASSERT_TRUE(with.stability.rigid) << with.failure << "\n" << allLines(with);
    ASSERT_EQ(with.layout.layers.layers.size(), without.layout.layers.layers.size()) << allLines(with);
    EXPECT_EQ(with.layout.front.pixels, without.layout.front.pixels);
    EXPECT_EQ(holdOf(with, 2).kind, holdOf(without, 2).kind);
    EXPECT_GT(depthAgreementOf(with.layout, distance, coverage), 0.5) << "B in front where the model is nearer";
}

TEST(Refinement, AWiderReachLetsTheSamePileStandOnAShelf)
{
    RefinementParams wide;
    wide.reRankSteps = 2;  // 12 mm: the 10 mm of the previous case is within it
    const RefinementResult r = refine(pile(30, 40), LayerParams{}, LayoutParams{}, wide);
    ASSERT_TRUE(r.stability.rigid) << allLines(r);
    EXPECT_EQ(holdOf(r, 2).kind, HoldKind::Shelf) << holdOf(r, 2).describe();
}

TEST(Refinement, AChosenShelfHoldsALayerBeyondTheReach)
{
    // The case above, where the program stands B on a strip: the user chooses A's shelf instead,
    // which the measured depths alone would not allow.
    const LayerSet plain = pile(30, 40);
    GraphEdit shelf;
    shelf.kind = GraphEdit::Kind::HoldShelf;
    shelf.anchorMm = plain.layers[1].anchorMm;
    shelf.otherMm = plain.layers[0].anchorMm;
    const LayerSet set = pile(30, 40, {shelf});
    ASSERT_EQ(set.layers[1].hold.kind, HoldRequest::Kind::Shelf) << "the edit reached the layer";
    const RefinementResult r = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(r.stability.rigid) << r.failure << "\n" << allLines(r);
    ASSERT_EQ(r.layout.layers.layers.size(), 2u) << allLines(r);
    const LayerHold& b = holdOf(r, 2);
    EXPECT_EQ(b.kind, HoldKind::Shelf) << b.describe();
    EXPECT_TRUE(b.chosen) << b.describe();
    EXPECT_NE(b.describe().find("as you chose"), std::string::npos) << b.describe();
    EXPECT_GT(r.layout.layers.layers[1].rank, r.layout.layers.layers[0].rank) << "B now behind A";
    EXPECT_FALSE(holdOf(r, 1).chosen) << "A was not chosen for";

    // Leaving it to the program again gives back the program's card.
    GraphEdit back;
    back.kind = GraphEdit::Kind::HoldAuto;
    back.anchorMm = shelf.anchorMm;
    const RefinementResult again = refine(pile(30, 40, {shelf, back}), LayerParams{}, LayoutParams{}, RefinementParams{});
    EXPECT_EQ(holdOf(again, 2).kind, HoldKind::SupportStrip) << holdOf(again, 2).describe();
    EXPECT_FALSE(holdOf(again, 2).chosen);
}

TEST(Refinement, AChosenStripRunsDownNearTheChosenX)
{
    // The program would stand B on A's shelf; the user asks for a strip near B's left edge.
    const LayerSet plain = pile(30, 34);
    GraphEdit strip;
    strip.kind = GraphEdit::Kind::HoldStrip;
    strip.anchorMm = plain.layers[1].anchorMm;
    const Vec2 left = smallCard().pixelToCard(76, 80);  // 6 px inside B's left edge (column 70)
    strip.otherMm = {left.x, 0};
    const RefinementResult r = refine(pile(30, 34, {strip}), LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(r.stability.rigid) << r.failure << "\n" << allLines(r);
    const LayerHold& b = holdOf(r, 2);
    EXPECT_EQ(b.kind, HoldKind::SupportStrip) << b.describe();
    EXPECT_TRUE(b.chosen) << b.describe();
    // B's pixels below its own bottom (row 59) are the strip: all of them within a few columns of 76.
    int lo = 1 << 30, hi = -1;
    for (int y = 60; y < r.layout.front.height; ++y)
        for (int x = 0; x < r.layout.front.width; ++x)
            if (r.layout.front.at(x, y) == 2) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
    ASSERT_GE(hi, 0) << "no strip under B";
    EXPECT_LE(std::abs((lo + hi) / 2 - 76), 3) << "strip columns " << lo << ".." << hi;
    EXPECT_NE(allLines(r).find("a strip you chose"), std::string::npos) << allLines(r);
}

TEST(Refinement, RigidAtDistancesTellsWhereADraggedLayerStillStands)
{
    // B stands on A's shelf, behind A. Kept behind A it stays rigid; brought in front of A, the
    // shelf would meet it from behind and nothing would stand it on the ground.
    const RefinementResult r = refine(pile(30, 34), LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(r.stability.rigid) << allLines(r);
    ASSERT_EQ(holdOf(r, 2).kind, HoldKind::Shelf);
    const double dA = r.layout.layers.layers[0].distanceMm, dB = r.layout.layers.layers[1].distanceMm;
    ASSERT_LT(dB, dA);
    const std::vector<char> rigid = rigidAtDistances(r.layout, 2, {dB, dA + 6});
    ASSERT_EQ(rigid.size(), 2u);
    EXPECT_TRUE(rigid[0]) << "where it is";
    EXPECT_FALSE(rigid[1]) << "in front of the layer it rests on";
    EXPECT_DOUBLE_EQ(r.layout.layers.layers[1].distanceMm, dB) << "the layout itself is left alone";
    EXPECT_TRUE(rigidAtDistances(r.layout, 7, {dB}).size() == 1 && !rigidAtDistances(r.layout, 7, {dB})[0]);
}

TEST(Refinement, ForecastHoldsTellsWhichRepairWouldHoldAnUnstableLayer)
{
    // The first layout of the pile measured beyond the reach: B floats in front of A. Behind A it
    // would stand on A's shelf, and a strip down through A would stand it on the ground; the
    // forecast says both without a rerun, and leaves the layout alone.
    const LayerSet set = pile(30, 40);
    const SheetLayout first = layoutCard(set, LayoutParams{});
    const StabilityReport before = assessStability(first);
    ASSERT_EQ(before.layers.size(), 2u);
    ASSERT_FALSE(before.layers[1].rigid) << "B floats before any repair";
    const HoldForecast f = forecastHolds(first, 2, {1}, LayoutParams{});
    ASSERT_EQ(f.onShelf.size(), 1u);
    EXPECT_TRUE(f.onShelf[0]) << "behind A, on A's shelf";
    EXPECT_TRUE(f.stripFits);
    EXPECT_TRUE(f.byStrip) << "a support strip through A";
    EXPECT_EQ(first.patches.size(), layoutCard(set, LayoutParams{}).patches.size()) << "the layout is left alone";
    EXPECT_FALSE(assessStability(first).layers[1].rigid);

    // A strip wider than the card finds no column, and a layer cannot stand on itself or on no layer.
    LayoutParams wide;
    wide.minConnectionMm = 150;
    const HoldForecast none = forecastHolds(first, 2, {2, 9}, wide);
    EXPECT_FALSE(none.stripFits);
    EXPECT_FALSE(none.byStrip);
    EXPECT_EQ(none.onShelf, std::vector<char>({0, 0}));
    EXPECT_TRUE(forecastHolds(first, 7, {1}, LayoutParams{}).onShelf == std::vector<char>{0});
}

TEST(Refinement, AShelfChoiceOnALayerThatDoesNotTouchIsRefusedWithANote)
{
    SegmentPainter p(smallCard());
    p.add(20, 60, 80, 100, 0.5);    // A
    p.add(120, 60, 180, 100, 0.4);  // C, apart from A
    const LayerSet plain = buildLayers(p.result(), smallCard(), LayerParams{});
    GraphEdit shelf;
    shelf.kind = GraphEdit::Kind::HoldShelf;
    shelf.anchorMm = plain.layers[0].anchorMm;
    shelf.otherMm = plain.layers[1].anchorMm;
    const LayerSet set = buildLayers(p.result(), smallCard(), LayerParams{}, {shelf});
    EXPECT_EQ(set.layers[0].hold.kind, HoldRequest::Kind::None);
    ASSERT_FALSE(set.notes.empty());
    EXPECT_NE(set.notes.back().message.find("does not touch"), std::string::npos) << set.notes.back().message;
}

TEST(Refinement, MayLiftOnlyWithinTheReach)
{
    const LayerSet near = pile(30, 34), far = pile(30, 40);
    EXPECT_EQ(restingLayer(near, 2), 1);
    EXPECT_EQ(restingLayer(near, 1), 0) << "A stands on the ground";
    EXPECT_TRUE(mayLift(near, 2, LayerParams{}, RefinementParams{}));
    EXPECT_FALSE(mayLift(far, 2, LayerParams{}, RefinementParams{}));
}

TEST(Refinement, RankingWithoutLiftsIsTheMeasuredOrder)
{
    LayerSet set = pile(30, 34);
    std::vector<int> measured;
    const std::vector<int> rank = rankForSupport(set, LayerParams{}, RefinementParams{}, {}, &measured);
    EXPECT_EQ(rank, measured);
    const std::vector<int> lifted = rankForSupport(set, LayerParams{}, RefinementParams{}, {0, 0, 1});
    EXPECT_GT(lifted[2], lifted[1]);
    EXPECT_EQ(set.layers[1].rank, lifted[2]) << "the ranks are applied";
    EXPECT_LT(set.layers[1].distanceMm, set.layers[0].distanceMm);
}

TEST(Refinement, SliversJoinTheNeighbourWithTheLongestBorder)
{
    SegmentPainter p(smallCard());
    p.add(20, 60, 100, 100, 0.5);
    p.add(100, 60, 180, 100, 0.6);
    p.add(98, 56, 102, 60, 0.1);  // 4 x 4 px = 4 mm², over both; more border with the first
    p.paint(3, 98, 56, 103, 58);
    LayerSet set = buildLayers(p.result(), smallCard(), LayerParams{});
    ASSERT_EQ(set.layers.size(), 3u);
    std::vector<std::string> log;
    absorbSlivers(set, LayerParams{}, RefinementParams{}, log);
    ASSERT_EQ(set.layers.size(), 2u);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_NE(log[0].find("absorbed"), std::string::npos) << log[0];
    int total = 0;
    for (const Layer& l : set.layers) total += l.pixelCount;
    EXPECT_EQ(total, 80 * 40 + 80 * 40 + 4 * 4 + 2) << "absorbed, not cut away";

    RefinementParams none;
    none.minLayerAreaMm2 = 0;
    LayerSet kept = buildLayers(p.result(), smallCard(), LayerParams{});
    log.clear();
    absorbSlivers(kept, LayerParams{}, none, log);
    EXPECT_EQ(kept.layers.size(), 3u);
    EXPECT_TRUE(log.empty());
}

TEST(Refinement, AnUnheldPieceIsCutOffInsteadOfFailingTheCard)
{
    // One layer on the ground plus a stray 3 x 3 px piece of it in the air, touching nothing: the
    // piece has no fold and no layer to merge into, so it is cut off and the rest stands.
    SegmentPainter p(smallCard());
    const int a = p.add(40, 60, 160, 100, 0.5);
    p.paint(a, 20, 10, 23, 13);
    ASSERT_EQ(buildLayers(p.result(), smallCard(), LayerParams{}).layers.size(), 1u);
    const RefinementResult r = refineKeepingSlivers(p);
    ASSERT_TRUE(r.failure.empty()) << r.failure << "\n" << allLines(r);
    EXPECT_TRUE(r.stability.rigid);
    ASSERT_EQ(r.layout.layers.layers.size(), 1u);
    EXPECT_EQ(r.layout.layers.layers[0].pixelCount, 120 * 40) << "the stray piece left the card";
    EXPECT_NE(allLines(r).find("cut off 9 px"), std::string::npos) << allLines(r);
}

TEST(Refinement, AStripThatStandsALayersLargerPieceIsKeptWhileASmallerPieceHangs)
{
    // B floats in the air with a stray 3 x 3 px piece far from it; A stands apart on the ground. A
    // strip under B holds B's large piece though B is not yet rigid (the stray piece hangs): it is
    // kept, the stray piece is cut off, and B stands on its strip instead of failing the card.
    SegmentPainter p(smallCard());
    p.add(120, 60, 180, 100, 0.5);         // A
    const int b = p.add(20, 40, 60, 70, 0.4);  // B
    p.paint(b, 80, 10, 83, 13);
    ASSERT_EQ(buildLayers(p.result(), smallCard(), LayerParams{}).layers.size(), 2u);
    const RefinementResult r = refineKeepingSlivers(p);
    ASSERT_TRUE(r.failure.empty()) << r.failure << "\n" << allLines(r);
    EXPECT_TRUE(r.stability.rigid) << allLines(r);
    ASSERT_EQ(r.layout.layers.layers.size(), 2u) << allLines(r);
    const int floating = r.layout.layers.layers[0].touchesGround ? 2 : 1;
    EXPECT_EQ(holdOf(r, floating).kind, HoldKind::GroundStrip) << holdOf(r, floating).describe();
    EXPECT_NE(allLines(r).find("cut off 9 px"), std::string::npos) << allLines(r);
}

TEST(Refinement, ABoundAnotherCutSetDoesNotStopAStartWhoseSmallLayersMergeToReachIt)
{
    // B (0.7 % of the silhouette) rests on A and C (0.7 %) on B, each nearer than what it rests on.
    // The measured start merges C into B: one layer of 1.5 %, held by a support strip, a card of two
    // layers of at least 1 %. An earlier cut that kept two such layers must not stop that start while
    // it has one: the card chosen would then depend on the other cut (or on which thread finished first).
    SegmentPainter p(smallCard());
    p.add(20, 60, 180, 100, 0.5);  // A
    p.add(90, 52, 96, 60, 0.3);    // B
    p.add(90, 44, 96, 52, 0.2);    // C
    const LayerSet set = buildLayers(p.result(), smallCard(), LayerParams{});
    ASSERT_EQ(set.layers.size(), 3u);
    const RefinementResult alone = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{});
    ASSERT_TRUE(alone.failure.empty()) << alone.failure << "\n" << allLines(alone);
    ASSERT_TRUE(alone.stability.rigid) << allLines(alone);
    ASSERT_EQ(alone.layout.layers.layers.size(), 2u) << allLines(alone);
    const long total = alone.layout.layers.layers[0].pixelCount + alone.layout.layers.layers[1].pixelCount;
    for (const Layer& l : alone.layout.layers.layers) ASSERT_GE(l.pixelCount * 100, total) << "both at least 1 %";

    std::atomic<int> keptElsewhere{2};
    const RefinementResult bounded = refine(set, LayerParams{}, LayoutParams{}, RefinementParams{}, {}, &keptElsewhere);
    EXPECT_TRUE(bounded.failure.empty()) << bounded.failure;
    EXPECT_EQ(bounded.layout.layers.labels.pixels, alone.layout.layers.labels.pixels) << allLines(bounded);
    EXPECT_EQ(bounded.log, alone.log);
}

TEST(Refinement, MaxLayersMakesASimplerCard)
{
    RefinementParams one;
    one.maxLayers = 1;
    const RefinementResult r = refine(pile(30, 34), LayerParams{}, LayoutParams{}, one);
    ASSERT_TRUE(r.stability.rigid) << allLines(r);
    EXPECT_EQ(r.layout.layers.layers.size(), 1u);
    EXPECT_NE(allLines(r).find("for --max-layers 1"), std::string::npos) << allLines(r);
}

TEST(Refinement, BadParametersNameTheirOption)
{
    RefinementParams p;
    p.minLayerAreaMm2 = -1;
    EXPECT_THROW(p.validate(), ParameterError);
    p = {};
    p.maxLayers = -2;
    try {
        p.validate();
        FAIL() << "no error";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("--max-layers"), std::string::npos) << e.what();
    }
}

TEST(DepthAgreement, FollowsTheModelsOrderAndItsReverse)
{
    // Two layers side by side; the model's surface is nearer over the left one, then the reverse.
    LayoutBuilder b(smallCard());
    const int left = b.layer(20, -40, 0, 0, 30);
    b.layer(10, 0, 40, 0, 30);
    const SheetLayout layout = b.build();
    ProjectionMaps maps;
    maps.card = smallCard();
    maps.coverage = Mask(layout.front.width, layout.front.height, 0);
    maps.distanceMm = FloatMap(layout.front.width, layout.front.height, 0.0f);
    for (int y = 0; y < layout.front.height; ++y)
        for (int x = 0; x < layout.front.width; ++x) {
            const int id = layout.front.at(x, y);
            if (id == 0) continue;
            maps.coverage.at(x, y) = 1;
            maps.distanceMm.at(x, y) = id == left ? 40.0f : 20.0f;
        }
    EXPECT_NEAR(depthAgreement(layout, maps), 1.0, 1e-9);
    for (int y = 0; y < layout.front.height; ++y)
        for (int x = 0; x < layout.front.width; ++x)
            if (maps.coverage.at(x, y)) maps.distanceMm.at(x, y) = 60.0f - maps.distanceMm.at(x, y);
    EXPECT_NEAR(depthAgreement(layout, maps), -1.0, 1e-9);
    // Relief inside each layer, which a flat layer cannot follow: two tied groups against distinct
    // ranks correlate by √3/2 at most (equal halves of uniform ranks).
    for (int y = 0; y < layout.front.height; ++y)
        for (int x = 0; x < layout.front.width; ++x)
            if (maps.coverage.at(x, y)) maps.distanceMm.at(x, y) = (layout.front.at(x, y) == left ? 40.0f : 20.0f) + 0.01f * static_cast<float>(x);
    EXPECT_NEAR(depthAgreement(layout, maps), std::sqrt(3.0) / 2, 0.01);
    EXPECT_EQ(depthAgreement(SheetLayout{}, maps), 0.0);
}

TEST(Refinement, ACardThatStandsBeatsOneThatFallsApartWhenNeitherReadsAsTheModel)
{
    // Neither is faithful (IoU under kFaithfulIoU): the one whose linkage holds, with no failure,
    // wins over one with more layers that a loose piece still moves.
    CardMerit fallsApart;
    fallsApart.layers = 5;
    fallsApart.distances = 5;
    CardMerit stands;
    stands.stands = true;
    stands.layers = 3;
    stands.distances = 3;
    EXPECT_TRUE(fallsApart < stands);
    EXPECT_FALSE(stands < fallsApart);
    CardMerit faithful;
    faithful.rigid = faithful.stands = true;
    faithful.layers = 1;
    EXPECT_TRUE(stands < faithful) << "a faithful rigid card still comes first";
}

TEST(Refinement, ACardWithAFaceTooThinToDrawNeitherStandsNorWins)
{
    // B 0.1 mm tall on the sheet between two folds (the cow at 150 x 200 mm, 10.24 px/mm): its
    // linkage holds, but the drawing's cuts cannot keep that face, so in the SVG two horizontal
    // faces meet at a fold. It must lose to the same card with B 2 mm tall.
    const auto meritOfCard = [](const SheetLayout& l) {
        const StabilityReport s = assessStability(l);
        Mask silhouette(l.front.width, l.front.height, 0);
        for (std::size_t i = 0; i < silhouette.pixels.size(); ++i) silhouette.pixels[i] = l.front.pixels[i] > 0 ? 1 : 0;
        return std::make_pair(s.rigid, meritOf(l, s, "", holdsOf(l, s), silhouette));
    };
    const auto [thinHolds, thin] = meritOfCard(thinFaceCard(15.1));
    const auto [drawnHolds, drawn] = meritOfCard(thinFaceCard(17));
    ASSERT_TRUE(thinHolds) << "the linkage alone holds the thin card";
    ASSERT_TRUE(drawnHolds);
    EXPECT_TRUE(drawn.rigid);
    EXPECT_TRUE(drawn.undrawable.empty()) << drawn.undrawable;
    EXPECT_FALSE(thin.stands);
    EXPECT_FALSE(thin.rigid);
    EXPECT_EQ(thin.undrawable, "layer 2's face between connections 1 and 0 is 0.1 mm tall: too thin to fold");
    EXPECT_TRUE(thin < drawn);
    EXPECT_FALSE(drawn < thin);
}
