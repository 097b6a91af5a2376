// Layers and their DAG (thesis §4.2, paper §3.2 and §5) on hand-painted segment maps.

#include "layers/Layers.h"

#include "common/Error.h"
#include "projection/Projection.h"
#include "shape/Shape.h"

#include "PaintedSegments.h"
#include "SyntheticScenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace origamic {
namespace {

using test::SegmentPainter;
using Edges = std::vector<std::pair<int, int>>;

// 40 x 20 pixels at 1 px/mm: a 20 mm deep ground, so κ = 6 fits three ranks.
CardSpec smallCard() { return CardSpec{40, 40, 1}; }

LayerParams rankParams(double kappa = 6)
{
    LayerParams p;
    p.kappaMm = kappa;
    return p;
}

/// The thesis' §4.2.2 rule as a learner sees it: orphans merge before any layout.
LayerParams paperParams(double kappa = 6)
{
    LayerParams p = rankParams(kappa);
    p.orphans = OrphanRule::Merge;
    return p;
}

bool hasNote(const LayerSet& set, const std::string& part)
{
    return std::any_of(set.notes.begin(), set.notes.end(),
                       [&](const LayerNote& n) { return n.message.find(part) != std::string::npos; });
}

std::string allNotes(const LayerSet& set)
{
    std::string s;
    for (const LayerNote& n : set.notes) s += n.message + "\n";
    return s;
}

// Full-width staircase: A on the ground, B on A and deeper, C on B deepest; rows 0-1 show backdrop.
// `cWidth` narrows C (columns 0..cWidth-1).
SegmentPainter staircase(int cWidth = 40)
{
    SegmentPainter p(smallCard());
    p.add(0, 14, 40, 20, 0.2);      // A
    p.add(0, 8, 40, 14, 0.5);       // B
    p.add(0, 2, cWidth, 8, 0.8);    // C
    return p;
}

// ---------------------------------------------------------------- graph

TEST(LayerGraph, StaircaseEdgesRunGroundToBackdrop)
{
    const LayerSet set = buildLayers(staircase().result(), smallCard(), rankParams());
    ASSERT_EQ(set.layers.size(), 3u);
    const LayerGraph g(set);
    EXPECT_EQ(g.layerCount(), 3);
    EXPECT_EQ(g.backdrop(), 4);
    EXPECT_EQ(g.edges(), (Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}}));
    EXPECT_EQ(g.parents(2), std::vector<int>{1});
    EXPECT_EQ(g.children(3), std::vector<int>{4});
    EXPECT_EQ(g.sharedBorder(1, 2), 40);
    EXPECT_EQ(g.sharedBorder(2, 1), 40);
    EXPECT_EQ(g.sharedBorder(1, 3), 0);
    EXPECT_EQ(g.sharedBorder(LayerGraph::Ground, 1), 40);
    EXPECT_EQ(g.sharedBorder(3, g.backdrop()), 40);
    EXPECT_TRUE(set.layers[0].touchesGround);
    EXPECT_FALSE(set.layers[1].touchesGround);
    EXPECT_TRUE(set.notes.empty()) << allNotes(set);
}

TEST(LayerGraph, TopologicalOrderAndLongestPath)
{
    const LayerSet set = buildLayers(staircase().result(), smallCard(), rankParams());
    const LayerGraph g(set);
    EXPECT_EQ(g.topologicalOrder(), (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(g.longestPathIndex(), (std::vector<int>{0, 1, 2, 3, 3}));
}

TEST(LayerGraph, LayerShowingBackdropAlsoPointsToIt)
{
    // Narrow C: B shows backdrop to the right of C, so B → backdrop too.
    const LayerSet set = buildLayers(staircase(20).result(), smallCard(), rankParams());
    const LayerGraph g(set);
    EXPECT_EQ(g.edges(), (Edges{{0, 1}, {1, 2}, {2, 3}, {2, 4}, {3, 4}}));
    EXPECT_EQ(g.sharedBorder(2, 3), 20);
    EXPECT_EQ(g.sharedBorder(2, g.backdrop()), 20);      // B's top right of C.
    EXPECT_EQ(g.sharedBorder(3, g.backdrop()), 20 + 6);  // C's top and its right side.
}

TEST(LayerGraph, EqualDepthsBreakTiesByIdAndStayAcyclic)
{
    // Two ground layers side by side at the same depth, and a third above both at the same depth.
    SegmentPainter p(smallCard());
    p.add(0, 10, 20, 20, 0.5);
    p.add(20, 10, 40, 20, 0.5);
    p.add(0, 4, 40, 10, 0.5);
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams());
    ASSERT_EQ(set.layers.size(), 3u);
    const LayerGraph g(set, LayerGraph::Order::MeanDepth);
    EXPECT_EQ(g.edges(), (Edges{{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}, {3, 4}}));
    EXPECT_TRUE(g.shallower(1, 2));
    EXPECT_FALSE(g.shallower(2, 1));
    EXPECT_NO_THROW(g.topologicalOrder());
    // Ranks follow the same tie-break: ids in order.
    EXPECT_EQ(set.layers[0].rank, 0);
    EXPECT_EQ(set.layers[1].rank, 1);
    EXPECT_EQ(set.layers[2].rank, 2);
    // Quantized, the distance order gives the same graph.
    EXPECT_EQ(LayerGraph(set).edges(), g.edges());
}

TEST(LayerGraph, CycleIsReportedWithItsVertices)
{
    // A hand-made cycle 1 → 2 → 3 → 1 behind a ground 0 and before a sink 4: Boost's not_a_dag.
    const Edges cyclic{{0, 1}, {1, 2}, {2, 3}, {3, 1}, {3, 4}};
    try {
        LayerGraph::sortTopologically(5, cyclic);
        FAIL() << "expected std::logic_error";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("vertices 1 2 3"), std::string::npos) << e.what();
    }
    EXPECT_EQ(LayerGraph::sortTopologically(3, {{0, 2}, {2, 1}}), (std::vector<int>{0, 2, 1}));
}

// ---------------------------------------------------------------- §4.2.2 refinement

TEST(Refinement, ParentlessLayerJoinsNearestDepthNeighbour)
{
    // A (0.5) and C (0.9) on the ground; B above both is shallower than either (0.3): nothing
    // holds it, so it joins A, nearer in depth.
    SegmentPainter p(smallCard());
    p.add(0, 10, 20, 20, 0.5);   // A
    p.add(20, 10, 40, 20, 0.9);  // C
    p.add(10, 4, 30, 10, 0.3);   // B
    const LayerSet set = buildLayers(p.result(), smallCard(), paperParams());
    ASSERT_EQ(set.layers.size(), 2u) << allNotes(set);
    const Layer& a = set.layers[0];
    EXPECT_EQ(a.segments, (std::vector<int>{1, 3}));
    EXPECT_EQ(a.pixelCount, 200 + 120);
    EXPECT_NEAR(a.meanDepth, (200 * 0.5 + 120 * 0.3) / 320.0, 1e-12);  // Pixel-weighted eq. 4.3.
    EXPECT_EQ(set.layers[1].segments, std::vector<int>{2});
    EXPECT_TRUE(hasNote(set, "merged into its neighbour")) << allNotes(set);
    for (int c = 0; c < 40; ++c) EXPECT_EQ(set.labels.at(c, 5) == 1, c >= 10 && c < 30) << c;
}

TEST(Refinement, OrphansAreKeptForTheRepairsByDefault)
{
    // The same pile as below without the paper's rule: every layer stays, and a note names the top
    // one, which §4.2.2 would merge first, for the refinement (core/refinement) to hold or merge.
    SegmentPainter p(smallCard());
    p.add(0, 14, 40, 20, 0.6);
    p.add(0, 8, 40, 14, 0.4);
    p.add(0, 2, 40, 8, 0.2);
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams());
    EXPECT_EQ(set.layers.size(), 3u);
    int named = 0;
    for (const LayerNote& n : set.notes) named += n.message.find("§4.2.2 would merge it") != std::string::npos ? 1 : 0;
    EXPECT_EQ(named, 1) << allNotes(set);
}

TEST(Refinement, CascadingOrphansAllMerge)
{
    // Floating pair above the ground layer's top: the whole pile ends in one or two supported layers.
    SegmentPainter p(smallCard());
    p.add(0, 14, 40, 20, 0.6);  // ground layer, deepest
    p.add(0, 8, 40, 14, 0.4);   // shallower than its only support below: orphan
    p.add(0, 2, 40, 8, 0.2);    // shallower still: orphan
    const LayerSet set = buildLayers(p.result(), smallCard(), paperParams());
    const LayerGraph g(set);
    for (int a = 1; a <= g.layerCount(); ++a) EXPECT_FALSE(g.parents(a).empty()) << "layer " << a;
    EXPECT_EQ(set.layers.size(), 1u);
}

TEST(Refinement, FloatingIslandIsKeptWithANote)
{
    SegmentPainter p(smallCard());
    p.add(0, 14, 40, 20, 0.5);
    p.add(15, 3, 25, 8, 0.4);  // Touches nothing.
    const LayerSet set = buildLayers(p.result(), smallCard(), paperParams());
    ASSERT_EQ(set.layers.size(), 2u);
    EXPECT_TRUE(hasNote(set, "floats")) << allNotes(set);
    const LayerGraph g(set);
    EXPECT_TRUE(g.parents(2).empty());
    EXPECT_EQ(g.children(2), std::vector<int>{3});
    EXPECT_EQ(g.longestPathIndex()[2], 1);
    EXPECT_EQ(g.topologicalOrder().front(), LayerGraph::Ground);
}

TEST(Layers, AnchorIsTheMostInteriorPixel)
{
    SegmentPainter p(smallCard());
    p.add(0, 9, 11, 20, 0.5);  // 11 x 11: unique centre pixel (5, 14).
    const LayerSet set = buildLayers(p.result(), smallCard(), paperParams());
    const Vec2 expect = smallCard().pixelToCard(5, 14);
    EXPECT_DOUBLE_EQ(set.layers[0].anchorMm.x, expect.x);
    EXPECT_DOUBLE_EQ(set.layers[0].anchorMm.y, expect.y);
}

TEST(Refinement, GridOfRandomDepthsEndsWithEveryLayerSupported)
{
    // A 15 x 10 grid of cells with scrambled depths on the default card (750 x 500 px).
    const CardSpec card;
    SegmentPainter p(card);
    unsigned seed = 12345;
    for (int r = 0; r < 10; ++r)
        for (int c = 0; c < 15; ++c) {
            seed = seed * 1103515245u + 12345u;
            p.add(c * 50, r * 50, c * 50 + 50, r * 50 + 50, static_cast<double>((seed >> 8) % 1000) / 1000.0);
        }
    const LayerSet set = buildLayers(p.result(), card, paperParams(1));
    ASSERT_FALSE(set.layers.empty());
    const LayerGraph g(set, LayerGraph::Order::MeanDepth);
    for (int a = 1; a <= g.layerCount(); ++a) {
        EXPECT_EQ(set.layers[static_cast<std::size_t>(a - 1)].id, a);
        EXPECT_FALSE(g.parents(a).empty()) << "layer " << a;
    }
    int pixels = 0;
    for (const Layer& l : set.layers) pixels += l.pixelCount;
    EXPECT_EQ(pixels, 750 * 500);  // Merges move pixels, never lose them.
}

// ---------------------------------------------------------------- quantization

TEST(Quantize, RankDistancesAreKappaTimesNMinusI)
{
    const LayerSet set = buildLayers(staircase().result(), smallCard(), rankParams(6));
    EXPECT_EQ(set.mode, DepthMode::Rank);
    EXPECT_EQ(set.rankCount, 3);
    EXPECT_DOUBLE_EQ(set.kappaMm, 6);
    // Eq. 4.4/4.5: shallowest d = κ·N_L, deepest κ, backdrop (rank N_L) 0.
    EXPECT_EQ(set.layers[0].rank, 0);
    EXPECT_EQ(set.layers[1].rank, 1);
    EXPECT_EQ(set.layers[2].rank, 2);
    EXPECT_DOUBLE_EQ(set.layers[0].distanceMm, 18);
    EXPECT_DOUBLE_EQ(set.layers[1].distanceMm, 12);
    EXPECT_DOUBLE_EQ(set.layers[2].distanceMm, 6);
}

TEST(Quantize, RankSortsByMeanDepthNotId)
{
    SegmentPainter p(smallCard());
    p.add(0, 2, 40, 8, 0.8);    // id 1, deepest
    p.add(0, 14, 40, 20, 0.2);  // id 2, ground
    p.add(0, 8, 40, 14, 0.5);   // id 3
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(5));
    ASSERT_EQ(set.layers.size(), 3u);
    EXPECT_EQ(set.layers[0].rank, 2);
    EXPECT_EQ(set.layers[1].rank, 0);
    EXPECT_EQ(set.layers[2].rank, 1);
    EXPECT_DOUBLE_EQ(set.layers[1].distanceMm, 15);
    EXPECT_EQ(LayerGraph(set).edges(), (Edges{{0, 2}, {1, 4}, {2, 3}, {3, 1}}));
}

TEST(Quantize, LongestPathUsesThePlaceOnTheLongestPath)
{
    // Tower A → C → D on the left; B alone on the ground on the right, not touching A.
    SegmentPainter p(smallCard());
    p.add(0, 14, 10, 20, 0.2);   // A
    p.add(20, 14, 30, 20, 0.25); // B
    p.add(0, 8, 10, 14, 0.5);    // C
    p.add(0, 2, 10, 8, 0.8);     // D
    LayerParams params = rankParams(5);
    params.mode = DepthMode::LongestPath;
    const LayerSet set = buildLayers(p.result(), smallCard(), params);
    ASSERT_EQ(set.layers.size(), 4u);
    EXPECT_EQ(set.mode, DepthMode::LongestPath);
    const LayerGraph g(set);
    EXPECT_EQ(g.longestPathIndex(), (std::vector<int>{0, 1, 1, 2, 3, 3}));
    EXPECT_EQ(set.rankCount, 3);
    // d = Δd·(N + 1 − k): the deepest layer on the path stays Δd in front of the backdrop.
    EXPECT_DOUBLE_EQ(set.layers[0].distanceMm, 15);
    EXPECT_DOUBLE_EQ(set.layers[1].distanceMm, 15);
    EXPECT_DOUBLE_EQ(set.layers[2].distanceMm, 10);
    EXPECT_DOUBLE_EQ(set.layers[3].distanceMm, 5);
    EXPECT_EQ(set.layers[3].rank, 2);
    // Rank mode on the same input spends four ranks.
    EXPECT_EQ(buildLayers(p.result(), smallCard(), rankParams(4)).rankCount, 4);
}

TEST(Quantize, DistancesAreWholePixels)
{
    CardSpec card{40, 40, 2};  // 0.5 mm pixels, 80 x 40.
    SegmentPainter p(card);
    p.add(0, 28, 80, 40, 0.2);
    p.add(0, 16, 80, 28, 0.5);
    p.add(0, 4, 80, 16, 0.8);
    for (double kappa : {0.7, 1.3, 2.2, 6.0}) {
        const LayerSet set = buildLayers(p.result(), card, rankParams(kappa));
        const double stepPx = std::max(1.0, std::round(kappa * card.pxPerMm));
        EXPECT_DOUBLE_EQ(set.kappaMm, stepPx / card.pxPerMm) << kappa;
        for (const Layer& l : set.layers) {
            const double px = l.distanceMm * card.pxPerMm;
            EXPECT_DOUBLE_EQ(px, std::round(px)) << "κ " << kappa << " layer " << l.id;
            EXPECT_DOUBLE_EQ(l.distanceMm, set.kappaMm * (set.rankCount - l.rank));
        }
    }
    EXPECT_DOUBLE_EQ(buildLayers(p.result(), card, rankParams(0.7)).layers[0].distanceMm, 1.5);
}

TEST(Quantize, KappaShrinksToFitTheGround)
{
    // Three ranks of 10 mm = 30 mm on a 20 mm ground: κ becomes floor(20 / 3) = 6 mm.
    const LayerSet set = buildLayers(staircase().result(), smallCard(), rankParams(10));
    EXPECT_DOUBLE_EQ(set.kappaMm, 6);
    EXPECT_DOUBLE_EQ(set.layers[0].distanceMm, 18);
    EXPECT_LE(set.layers[0].distanceMm, smallCard().backdropHeightMm());
    EXPECT_TRUE(hasNote(set, "shrunk to 6.0 mm")) << allNotes(set);
    EXPECT_EQ(std::count_if(set.notes.begin(), set.notes.end(),
                            [](const LayerNote& n) { return n.message.find("shrunk") != std::string::npos; }),
              1);
    // Exactly fitting is no shrink.
    EXPECT_FALSE(hasNote(buildLayers(staircase().result(), smallCard(), rankParams(6)), "shrunk"));
}

// ---------------------------------------------------------------- edits

GraphEdit moveTo(const Vec2& at, int rank)
{
    GraphEdit e;
    e.kind = GraphEdit::Kind::MoveToRank;
    e.anchorMm = at;
    e.rank = rank;
    return e;
}

GraphEdit deleteAt(const Vec2& at, bool removeFromCard)
{
    GraphEdit e;
    e.kind = GraphEdit::Kind::Delete;
    e.anchorMm = at;
    e.removeFromCard = removeFromCard;
    return e;
}

GraphEdit mergeAt(const Vec2& at, const Vec2& into)
{
    GraphEdit e;
    e.kind = GraphEdit::Kind::Merge;
    e.anchorMm = at;
    e.otherMm = into;
    return e;
}

TEST(Edits, MoveToRankOverridesQuantization)
{
    const SegmentPainter p = staircase();
    // C (rank 2) to the front: it shares rank 0 with A, which is not its neighbour.
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(6), {moveTo(p.point(5, 4), 0)});
    EXPECT_TRUE(set.notes.empty()) << allNotes(set);
    EXPECT_EQ(set.layers[2].rank, 0);
    EXPECT_EQ(set.layers[2].rankOverride, 0);
    EXPECT_DOUBLE_EQ(set.layers[2].distanceMm, 18);
    EXPECT_EQ(set.layers[1].rank, 1);
    // The graph now follows the distances: C is shallower than B.
    const LayerGraph g(set);
    EXPECT_TRUE(g.shallower(3, 2));
    // The override survives a requantization.
    LayerSet again = set;
    quantizeDepths(again, rankParams(6));
    EXPECT_EQ(again.layers[2].rank, 0);
}

TEST(Edits, MoveToRankSharedWithANeighbourIsRefused)
{
    const SegmentPainter p = staircase();
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(6),
                                     {moveTo(p.point(5, 4), 1), moveTo(p.point(5, 4), 7)});
    EXPECT_EQ(set.layers[2].rank, 2);
    EXPECT_EQ(set.layers[2].rankOverride, -1);
    EXPECT_TRUE(hasNote(set, "would share rank 1")) << allNotes(set);
    EXPECT_TRUE(hasNote(set, "rank 7 is outside 0..2")) << allNotes(set);
}

TEST(Edits, DeleteJoinsTheNeighbourWithTheLongestBorder)
{
    const SegmentPainter p = staircase(20);  // B borders A over 40 px, C over 20 px.
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(6), {deleteAt(p.point(30, 10), false)});
    ASSERT_EQ(set.layers.size(), 2u) << allNotes(set);
    EXPECT_EQ(set.layers[0].segments, (std::vector<int>{1, 2}));
    EXPECT_EQ(set.layers[0].pixelCount, 240 + 240);
    EXPECT_EQ(set.labels.at(30, 10), 1);
    EXPECT_EQ(set.rankCount, 2);
    EXPECT_DOUBLE_EQ(set.layers[1].distanceMm, 6);
}

TEST(Edits, DeleteFromCardClearsThePixels)
{
    const SegmentPainter p = staircase();
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(6), {deleteAt(p.point(30, 4), true)});
    ASSERT_EQ(set.layers.size(), 2u);
    for (int y = 2; y < 8; ++y) EXPECT_EQ(set.labels.at(30, y), 0);
    EXPECT_EQ(set.rankCount, 2);
    EXPECT_EQ(LayerGraph(set).edges(), (Edges{{0, 1}, {1, 2}, {2, 3}}));
}

TEST(Edits, MergeNeighboursAndRefuseNonNeighbours)
{
    const SegmentPainter p = staircase();
    const Vec2 inA = p.point(30, 17), inB = p.point(30, 10), inC = p.point(30, 4);
    const LayerSet merged = buildLayers(p.result(), smallCard(), rankParams(6), {mergeAt(inC, inB)});
    ASSERT_EQ(merged.layers.size(), 2u) << allNotes(merged);
    EXPECT_EQ(merged.layers[1].segments, (std::vector<int>{2, 3}));
    EXPECT_NEAR(merged.layers[1].meanDepth, 0.65, 1e-12);

    const LayerSet refused = buildLayers(p.result(), smallCard(), rankParams(6), {mergeAt(inC, inA)});
    EXPECT_EQ(refused.layers.size(), 3u);
    EXPECT_TRUE(hasNote(refused, "are not neighbours")) << allNotes(refused);
}

TEST(Edits, PointsThatHitNothingAreSkippedAndNearMissesSnap)
{
    const SegmentPainter p = staircase(20);
    // Row 0 above C's columns is 1.5 px above C's top row: within 2 mm, snaps to C.
    const Vec2 nearC = smallCard().pixelToCard(5, 0.5);
    const Vec2 nowhere = smallCard().pixelToCard(35, 0);  // 3+ px from any layer.
    const LayerSet set = buildLayers(p.result(), smallCard(), rankParams(6),
                                     {deleteAt(nowhere, true), deleteAt(nearC, true)});
    EXPECT_TRUE(hasNote(set, "hits no layer")) << allNotes(set);
    EXPECT_EQ(set.layers.size(), 2u);
    EXPECT_EQ(layerAt(set, p.point(5, 4)), 0);
}

TEST(Edits, PointEditSurvivesAChangedSegmentation)
{
    const Vec2 target = staircase().point(30, 4);  // Inside C in both runs.
    const std::vector<GraphEdit> edits{deleteAt(target, true)};

    const LayerSet first = buildLayers(staircase().result(), smallCard(), rankParams(6), edits);
    ASSERT_EQ(first.layers.size(), 2u);
    EXPECT_EQ(layerAt(first, target), 0);

    // A rerun upstream: an extra ground segment first (every label shifts by one), and the
    // boundaries moved by a pixel.
    SegmentPainter p(smallCard());
    p.add(0, 15, 6, 20, 0.15);    // new, label 1
    p.add(6, 15, 40, 20, 0.2);    // A
    p.add(0, 9, 40, 15, 0.5);     // B
    p.add(0, 3, 40, 9, 0.8);      // C
    const LayerSet second = buildLayers(p.result(), smallCard(), rankParams(5), edits);
    ASSERT_EQ(second.layers.size(), 3u) << allNotes(second);
    EXPECT_EQ(layerAt(second, target), 0);
    for (const Layer& l : second.layers) EXPECT_NE(l.segments, std::vector<int>{4});
}

// ---------------------------------------------------------------- mergeLayers and parameters

TEST(MergeLayers, RelabelsAndRequantizes)
{
    LayerSet set = buildLayers(staircase().result(), smallCard(), rankParams(6));
    mergeLayers(set, 1, 2, rankParams(6));
    ASSERT_EQ(set.layers.size(), 2u);
    EXPECT_EQ(set.layers[0].id, 1);
    EXPECT_EQ(set.layers[1].id, 2);
    EXPECT_TRUE(set.layers[0].touchesGround);
    EXPECT_EQ(set.layers[0].segments, (std::vector<int>{1, 2}));
    EXPECT_NEAR(set.layers[0].meanDepth, 0.35, 1e-12);
    EXPECT_EQ(set.labels.at(0, 19), 1);
    EXPECT_EQ(set.labels.at(0, 3), 2);
    EXPECT_EQ(set.rankCount, 2);
    EXPECT_DOUBLE_EQ(set.layers[0].distanceMm, 12);
    EXPECT_THROW(mergeLayers(set, 1, 1, rankParams()), std::invalid_argument);
    EXPECT_THROW(mergeLayers(set, 1, 3, rankParams()), std::invalid_argument);
}

TEST(SplitLayer, AMergedLayerSplitOutAgainGetsBackItsPixelsDepthsAndRank)
{
    const LayerSet original = buildLayers(staircase().result(), smallCard(), rankParams(6));
    LayerSet set = original;
    mergeLayers(set, 1, 2, rankParams(6));  // A (on the ground) joins B
    std::vector<std::size_t> pixelsOfA;
    for (std::size_t i = 0; i < original.labels.pixels.size(); ++i)
        if (original.labels.pixels[i] == 1) pixelsOfA.push_back(i);
    const Layer& a = original.layers[0];
    ASSERT_EQ(splitLayer(set, 1, pixelsOfA, a, rankParams(6)), a.pixelCount);
    ASSERT_EQ(set.layers.size(), 3u);
    // Each layer is found where it was before the merge, with what it had then.
    const int rowOf[] = {0, 19, 10, 3};  // a row of A, B and C (ids 1, 2, 3)
    for (const Layer& before : original.layers) {
        const int id = set.labels.at(0, rowOf[before.id]);
        ASSERT_GT(id, 0);
        const Layer& after = set.layers[static_cast<std::size_t>(id - 1)];
        EXPECT_EQ(after.pixelCount, before.pixelCount) << before.id;
        EXPECT_NEAR(after.meanDepth, before.meanDepth, 1e-9) << before.id;
        EXPECT_EQ(after.segments, before.segments) << before.id;
        EXPECT_EQ(after.rank, before.rank) << before.id;
        EXPECT_EQ(after.touchesGround, before.touchesGround) << before.id;
    }
    // Nothing of the layer, or all of it, to split off: the set is left as it was.
    const LayerSet kept = set;
    EXPECT_EQ(splitLayer(set, 1, {}, a, rankParams(6)), 0);
    EXPECT_EQ(set.labels.pixels, kept.labels.pixels);
    EXPECT_THROW(splitLayer(set, 4, pixelsOfA, a, rankParams(6)), std::invalid_argument);
}

TEST(LayerParams, KappaRange)
{
    for (double bad : {0.49, 100.5, -1.0, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
        try {
            rankParams(bad).validate();
            ADD_FAILURE() << "κ " << bad << " accepted";
        } catch (const ParameterError& e) {
            EXPECT_EQ(e.name(), "--kappa");
        }
    }
    EXPECT_NO_THROW(rankParams(0.5).validate());
    EXPECT_NO_THROW(rankParams(100).validate());
    EXPECT_THROW(buildLayers(staircase().result(), smallCard(), rankParams(0)), ParameterError);
}

TEST(Layers, EmptyShapeGivesNoLayers)
{
    const LayerSet set = buildLayers(ShapeResult{}, smallCard(), rankParams());
    EXPECT_TRUE(set.layers.empty());
    EXPECT_EQ(set.rankCount, 0);
    const LayerGraph g(set);
    EXPECT_EQ(g.edges(), Edges{});
    EXPECT_EQ(g.topologicalOrder(), (std::vector<int>{0, 1}));
}

} // namespace
} // namespace origamic

// ---------------------------------------------------------------- with the real shape stage

namespace origamic {
namespace {

TEST(LayersFromShapeStage, BoxStaircaseBecomesAChainOfLayers)
{
    // Three boxes stacked like steps: the lowest nearest the viewer, each higher one deeper.
    Mesh m = test::makeBox({-20, 0, 0}, {20, 20, 30});
    test::append(m, test::makeBox({-20, 20, 0}, {20, 40, 20}));
    test::append(m, test::makeBox({-20, 40, 0}, {20, 60, 10}));
    const CardSpec card = test::cardWithView(80, 80);
    const ShapeResult shape = runShapeStage(project(test::sceneInCardCoordinates(m), card), ShapeParams{});
    ASSERT_EQ(shape.segmentInfo.size(), 3u);
    const LayerSet set = buildLayers(shape, card, rankParams(6));
    ASSERT_EQ(set.layers.size(), 3u) << allNotes(set);
    const int a = layerAt(set, {0, 10}), b = layerAt(set, {0, 30}), c = layerAt(set, {0, 50});
    ASSERT_TRUE(a && b && c);
    EXPECT_TRUE(set.layers[static_cast<std::size_t>(a - 1)].touchesGround);
    EXPECT_LT(set.layers[static_cast<std::size_t>(a - 1)].meanDepth, set.layers[static_cast<std::size_t>(b - 1)].meanDepth);
    EXPECT_LT(set.layers[static_cast<std::size_t>(b - 1)].meanDepth, set.layers[static_cast<std::size_t>(c - 1)].meanDepth);
    const LayerGraph g(set);
    EXPECT_EQ(g.parents(a), std::vector<int>{LayerGraph::Ground});
    EXPECT_EQ(g.parents(b), std::vector<int>{a});
    EXPECT_EQ(g.parents(c), std::vector<int>{b});
    EXPECT_DOUBLE_EQ(set.layers[static_cast<std::size_t>(a - 1)].distanceMm, 18);
    EXPECT_DOUBLE_EQ(set.layers[static_cast<std::size_t>(c - 1)].distanceMm, 6);
}

TEST(LayersFromShapeStage, MeasuredDepthFollowsTheModelAndJoinsCoplanarNeighbours)
{
    // Four boxes side by side at 10, 12, 30 and 40 mm in front of the backdrop, on the ground.
    Mesh m = test::makeBox({-40, 0, 0}, {-20, 30, 10});
    test::append(m, test::makeBox({-20, 0, 0}, {0, 30, 12}));
    test::append(m, test::makeBox({0, 0, 0}, {20, 30, 30}));
    test::append(m, test::makeBox({20, 0, 0}, {40, 30, 40}));
    const CardSpec card = test::cardWithView(100, 60);
    ShapeParams fine;  // Canny thresholds low enough to see the 2 mm step as an edge
    fine.cannyHigh = 0.03;
    fine.cannyLow = 0.02;
    const ShapeResult shape = runShapeStage(project(test::sceneInCardCoordinates(m), card), fine);
    ASSERT_EQ(shape.segmentInfo.size(), 4u);
    LayerParams params = rankParams(6);
    params.mode = DepthMode::Measured;
    const LayerSet set = buildLayers(shape, card, params);
    // 10 and 12 mm round to one step of κ behind the nearest (40 mm): one plane, one layer.
    ASSERT_EQ(set.layers.size(), 3u) << allNotes(set);
    const int near = layerAt(set, {30, 15}), middle = layerAt(set, {10, 15}), far = layerAt(set, {-30, 15});
    ASSERT_TRUE(near && middle && far);
    EXPECT_EQ(layerAt(set, {-10, 15}), far);
    EXPECT_EQ(set.mode, DepthMode::Measured);
    // Steps no layer stands at are dropped: ranks 0, 1, 2 in the model's order.
    EXPECT_EQ(set.layers[static_cast<std::size_t>(near - 1)].rank, 0);
    EXPECT_EQ(set.layers[static_cast<std::size_t>(middle - 1)].rank, 1);
    EXPECT_EQ(set.layers[static_cast<std::size_t>(far - 1)].rank, 2);
    EXPECT_EQ(set.rankCount, 3);
    EXPECT_DOUBLE_EQ(set.layers[static_cast<std::size_t>(near - 1)].distanceMm, 18);
    EXPECT_DOUBLE_EQ(set.layers[static_cast<std::size_t>(far - 1)].distanceMm, 6);
    // Rank mode keeps the four segments as four layers.
    EXPECT_EQ(buildLayers(shape, card, rankParams(6)).layers.size(), 4u);
}

} // namespace
} // namespace origamic
