// The shape stage (thesis §4.1) on synthetic scenes with known answers, and on the bundled bunny.

#include "shape/Shape.h"

#include "common/Error.h"
#include "mesh/Mesh.h"
#include "projection/Projection.h"

#include "SyntheticScenes.h"
#include "TestPaths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace origamic {
namespace {

using test::cardWithView;
using test::makeBox;
using test::makeSphere;
using test::sceneInCardCoordinates;

// Three boxes side by side, each 20 mm wide and 40 mm high, at distances 10, 20 and 30 mm.
Mesh threeBoxes()
{
    Mesh m = makeBox({-30, 20, 0}, {-10, 60, 10});
    test::append(m, makeBox({-10, 20, 0}, {10, 60, 20}));
    test::append(m, makeBox({10, 20, 0}, {30, 60, 30}));
    return m;
}

// Two boxes side by side: left at z = 10, right at z = 20.
Mesh twoBoxes()
{
    Mesh m = makeBox({-30, 20, 0}, {0, 60, 10});
    test::append(m, makeBox({0, 20, 0}, {30, 60, 20}));
    return m;
}

int labelAt(const LabelMap& labels, const CardSpec& card, Vec2 p)
{
    const Vec2 f = card.cardToPixel(p.x, p.y);
    return labels.at(int(std::lround(f.x)), int(std::lround(f.y)));
}

void expectPartition(const LabelMap& segments, const Mask& coverage, int count)
{
    std::set<int> seen;
    for (std::size_t i = 0; i < coverage.pixels.size(); ++i) {
        if (coverage.pixels[i]) {
            ASSERT_GE(segments.pixels[i], 1) << "unlabelled silhouette pixel " << i;
            ASSERT_LE(segments.pixels[i], count);
            seen.insert(segments.pixels[i]);
        } else {
            ASSERT_EQ(segments.pixels[i], 0) << "labelled background pixel " << i;
        }
    }
    EXPECT_EQ(static_cast<int>(seen.size()), count);
}

TEST(Shading, BoundaryOnASphereIsWhereNDotLEqualsK)
{
    const CardSpec card = cardWithView(200, 160, 2);
    const Vec3 c{0, 40, 30};
    const double R = 30;
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeSphere(c, R)), card);
    const Vec3 light{-0.45, 0.75, 0.5};
    const Vec3 l = normalized(light);
    for (double k : {0.0, 0.3, 0.5, 0.8}) {
        const Mask shading = bilevelShading(maps, light, k);
        int lit = 0, dark = 0;
        for (int row = 0; row < 160; ++row)
            for (int col = 0; col < 200; ++col) {
                const Vec2 p = card.pixelToCard(col, row);
                const double dx = (p.x - c.x) / R, dy = (p.y - c.y) / R, rr = dx * dx + dy * dy;
                if (!maps.coverage.at(col, row)) {
                    ASSERT_EQ(shading.at(col, row), 0);
                    continue;
                }
                if (rr > 0.9) continue;
                const double ndotl = dx * l.x + dy * l.y + std::sqrt(1 - rr) * l.z;
                // About two pixels away from the analytic boundary n . l = k.
                if (std::abs(ndotl - k) < 0.05) continue;
                ASSERT_EQ(shading.at(col, row), ndotl >= k ? 1 : 0) << "k " << k << " at " << col << "," << row;
                (ndotl >= k ? lit : dark)++;
            }
        EXPECT_GT(lit, 100) << k;
        if (k > 0.2) {
            EXPECT_GT(dark, 100) << k;
        }
    }
}

TEST(Depth, NearIsBrightAndRemapFollowsEq42)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(twoBoxes()), card);
    const FloatMap depth = depthMap(maps);
    const Vec2 left{-15.5, 40.5}, right{15.5, 40.5};
    const auto at = [&](const FloatMap& f, Vec2 p) {
        const Vec2 q = card.cardToPixel(p.x, p.y);
        return f.at(int(q.x), int(q.y));
    };
    EXPECT_FLOAT_EQ(at(depth, right), 1.0f);  // z = 20, nearest.
    EXPECT_FLOAT_EQ(at(depth, left), 0.0f);   // z = 10, farthest.
    EXPECT_EQ(depth.at(0, 0), 0.0f);          // Outside.

    const FloatMap plain = remapDepth(depth, maps.coverage, 1, 1);
    EXPECT_FLOAT_EQ(at(plain, right), 0.0f);  // Nearest: shallowest.
    EXPECT_FLOAT_EQ(at(plain, left), 1.0f);
    EXPECT_EQ(plain.at(0, 0), 0.0f);

    // Formula values and clamping on hand-made inputs.
    FloatMap d(5, 1);
    d.pixels = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
    Mask all(5, 1, 1);
    const FloatMap a = remapDepth(d, all, 0.5, 2);  // 2 (0.5 - C_d): 1, 0.5, 0, -0.5 -> 0, -1 -> 0.
    EXPECT_FLOAT_EQ(a.pixels[0], 1.0f);
    EXPECT_FLOAT_EQ(a.pixels[1], 0.5f);
    EXPECT_FLOAT_EQ(a.pixels[2], 0.0f);
    EXPECT_FLOAT_EQ(a.pixels[3], 0.0f);
    EXPECT_FLOAT_EQ(a.pixels[4], 0.0f);
    const FloatMap b = remapDepth(d, all, 4.12, 0.23);  // Figure 4.2's example parameters.
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(b.pixels[i], std::clamp(0.23 * (4.12 - d.pixels[i]), 0.0, 1.0), 1e-6);
    const FloatMap c = remapDepth(d, all, 1, 3);  // Gain 3: 3, 2.25, 1.5 clamp to 1; 0.75; 0.
    EXPECT_FLOAT_EQ(c.pixels[0], 1.0f);
    EXPECT_FLOAT_EQ(c.pixels[2], 1.0f);
    EXPECT_FLOAT_EQ(c.pixels[3], 0.75f);
    EXPECT_FLOAT_EQ(c.pixels[4], 0.0f);
    Mask some(5, 1, 0);
    some.pixels[1] = 1;
    const FloatMap e = remapDepth(d, some, 1, 1);
    EXPECT_FLOAT_EQ(e.pixels[0], 0.0f);  // Outside the coverage: 0.
    EXPECT_FLOAT_EQ(e.pixels[1], 0.75f);
}

TEST(Edges, DepthStepBetweenTwoBoxesAndNoneElsewhere)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(twoBoxes()), card);
    const FloatMap remapped = remapDepth(depthMap(maps), maps.coverage, 1, 1);
    const Mask edges = detectEdges(remapped, maps.coverage, 0.25, 0.1);
    // Shared border at x = 0: between columns 49 and 50.
    int onBorder = 0, elsewhere = 0;
    for (int row = 0; row < 80; ++row)
        for (int col = 0; col < 100; ++col) {
            if (!edges.at(col, row)) continue;
            ASSERT_EQ(maps.coverage.at(col, row), 1);
            if (col >= 48 && col <= 51) ++onBorder;
            else ++elsewhere;
        }
    EXPECT_GE(onBorder, 38);  // Nearly all 40 rows of the border.
    EXPECT_EQ(elsewhere, 0);  // Neither the box interiors nor the silhouette outline fire.

    // Same normals everywhere: the bi-level shading is flat, so it has no edges at all.
    const Mask shading = bilevelShading(maps, {-0.45, 0.75, 0.5}, 0.5);
    const Mask shadingEdges = detectEdges(shading, maps.coverage, 0.25, 0.1);
    for (auto e : shadingEdges.pixels) ASSERT_EQ(e, 0);
}

TEST(Edges, FlatBoxHasNoDepthEdges)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeBox({-20, 10, 0}, {25, 60, 12})), card);
    const FloatMap remapped = remapDepth(depthMap(maps), maps.coverage, 1, 1);
    const Mask edges = detectEdges(remapped, maps.coverage, 0.05, 0.0);
    for (auto e : edges.pixels) ASSERT_EQ(e, 0);
}

TEST(Edges, ThresholdsAreSharesOfAFullStep)
{
    // A half step (0.5) fires with a high threshold below 0.5 and not above it.
    FloatMap img(40, 20, 0.0f);
    Mask cov(40, 20, 0);
    for (int y = 3; y < 17; ++y)
        for (int x = 3; x < 37; ++x) {
            cov.at(x, y) = 1;
            img.at(x, y) = x < 20 ? 0.25f : 0.75f;
        }
    const auto count = [](const Mask& m) {
        int n = 0;
        for (auto v : m.pixels) n += v;
        return n;
    };
    EXPECT_GT(count(detectEdges(img, cov, 0.4, 0.2)), 10);
    EXPECT_EQ(count(detectEdges(img, cov, 0.6, 0.55)), 0);
}

TEST(Segments, TwoBoxesBecomeTwoSegments)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(twoBoxes()), card);
    const ShapeResult r = runShapeStage(maps, ShapeParams{});
    EXPECT_EQ(r.pieceCount, 2);
    ASSERT_EQ(r.segmentInfo.size(), 2u);
    expectPartition(r.segments, maps.coverage, 2);
    expectPartition(r.unmergedSegments, maps.coverage, 2);
    const int left = labelAt(r.segments, card, {-15.5, 40.5}), right = labelAt(r.segments, card, {15.5, 40.5});
    EXPECT_NE(left, right);
    // Each segment stays on its own box (the edge pixels went to one side or the other).
    for (int row = 0; row < 80; ++row)
        for (int col = 0; col < 100; ++col) {
            if (!maps.coverage.at(col, row)) continue;
            const double x = card.pixelToCard(col, row).x;
            if (x < -2) {
                EXPECT_EQ(r.segments.at(col, row), left);
            } else if (x > 2) {
                EXPECT_EQ(r.segments.at(col, row), right);
            }
        }
    // Eq. 4.3 with the default remap: the far box is deeper.
    EXPECT_NEAR(r.segmentInfo[static_cast<std::size_t>(left - 1)].meanDepth, 1.0, 0.06);
    EXPECT_NEAR(r.segmentInfo[static_cast<std::size_t>(right - 1)].meanDepth, 0.0, 0.06);
    for (const StageTime& t : r.times) EXPECT_GE(t.milliseconds, 0.0);
    std::vector<std::string> names;
    for (const StageTime& t : r.times) names.push_back(t.stage);
    EXPECT_EQ(names, (std::vector<std::string>{"shading", "depth", "edges", "pieces", "segments", "bands", "merge", "depths", "paste"}));
}

// A 40 x 20 silhouette cut by a vertical edge line at column 8: a 3-px sliver (columns 5..7) and
// a large piece (columns 9..44).
struct Sliver {
    Mask coverage{50, 30, 0};
    Mask edges{50, 30, 0};
    Mask none{50, 30, 0};
    Sliver()
    {
        for (int y = 5; y < 25; ++y) {
            for (int x = 5; x < 45; ++x) coverage.at(x, y) = 1;
            edges.at(8, y) = 1;
        }
    }
};

TEST(Segments, ErosionDropsASliverAndGrowthRefillsIt)
{
    Sliver s;
    LabelMap pieces;
    ASSERT_EQ(splitPieces(s.coverage, s.edges, s.none, pieces), 2);
    EXPECT_EQ(pieces.at(6, 10), 1);  // Raster order of first pixel.
    EXPECT_EQ(pieces.at(20, 10), 2);
    EXPECT_EQ(pieces.at(8, 10), 0);  // Edge pixels belong to no piece.

    LabelMap segments;
    int survivors = -1;
    EXPECT_EQ(erodeAndGrow(pieces, s.coverage, 3, segments, &survivors), 1);
    EXPECT_EQ(survivors, 1);
    expectPartition(segments, s.coverage, 1);

    // Radius 1 keeps the 3-px sliver (its middle column lies 1 px inside); radius 2 does not.
    EXPECT_EQ(erodeAndGrow(pieces, s.coverage, 1, segments, &survivors), 2);
    EXPECT_EQ(survivors, 2);
    expectPartition(segments, s.coverage, 2);
    EXPECT_EQ(segments.at(6, 10), 1);
    EXPECT_EQ(segments.at(8, 10) == 1 || segments.at(8, 10) == 2, true);
    EXPECT_EQ(erodeAndGrow(pieces, s.coverage, 2, segments, &survivors), 1);
    EXPECT_EQ(survivors, 1);
    EXPECT_EQ(erodeAndGrow(pieces, s.coverage, 0, segments, &survivors), 2);
}

TEST(Segments, ErosionRadiusMatchesADiscOfThatRadius)
{
    // A 7-px-wide strip survives radius 3 (a 7-px disc fits), a 6-px strip does not.
    for (int width : {6, 7}) {
        Mask cov(40, 20, 0), none(40, 20, 0);
        for (int y = 5; y < 5 + width; ++y)
            for (int x = 5; x < 35; ++x) cov.at(x, y) = 1;
        LabelMap pieces, segments;
        ASSERT_EQ(splitPieces(cov, none, none, pieces), 1);
        int survivors = -1;
        EXPECT_EQ(erodeAndGrow(pieces, cov, 3, segments, &survivors), 1);
        EXPECT_EQ(survivors, width == 7 ? 1 : 0) << width;
        expectPartition(segments, cov, 1);  // The lone piece of a component is kept regardless.
    }
}

TEST(Segments, ComponentWithoutSurvivorKeepsItsLargestPiece)
{
    // Two silhouette components: a big square, and a thin bar cut into two slivers of 3 and 5 px.
    Mask cov(60, 30, 0), edges(60, 30, 0), none(60, 30, 0);
    for (int y = 2; y < 28; ++y)
        for (int x = 2; x < 28; ++x) cov.at(x, y) = 1;
    for (int y = 10; y < 13; ++y)
        for (int x = 35; x < 58; ++x) cov.at(x, y) = 1;
    for (int y = 10; y < 13; ++y) edges.at(45, y) = 1;
    LabelMap pieces, segments;
    ASSERT_EQ(splitPieces(cov, edges, none, pieces), 3);
    int survivors = -1;
    EXPECT_EQ(erodeAndGrow(pieces, cov, 3, segments, &survivors), 2);
    EXPECT_EQ(survivors, 1);
    expectPartition(segments, cov, 2);
    EXPECT_EQ(segments.at(40, 11), segments.at(56, 11));  // The whole bar is one segment.
}

TEST(Segments, DepthBandsKeepADomesCapButNotItsRings)
{
    // A sphere lit from the viewer (k = 0 lights all of it): no edge inside, one segment, though its
    // surface spans 30 mm of depth. Its bands are rings, each around the one in front: no ring is a
    // part of its own (it would stand only on strips), but the cap in front of them all is (a snout
    // on a face), so the dome becomes the cap and the rest.
    const CardSpec card = cardWithView(160, 120);
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeSphere({0, 60, 0}, 30)), card);
    ShapeParams params;
    params.light = {0, 0, 1};
    params.k = 0;
    const ShapeResult plain = runShapeStage(maps, params);
    ASSERT_EQ(plain.segmentInfo.size(), 1u);
    params.depthBandMm = 6;
    const ShapeResult banded = runShapeStage(maps, params);
    ASSERT_EQ(banded.segmentInfo.size(), 2u);
    expectPartition(banded.segments, maps.coverage, static_cast<int>(banded.segmentInfo.size()));
    const int cap = labelAt(banded.segments, card, {0, 60}), rim = labelAt(banded.segments, card, {0, 32});
    const int side = labelAt(banded.segments, card, {-27, 60});
    EXPECT_NE(cap, rim);
    EXPECT_EQ(rim, side);  // the rings rejoined one another, all round
    double capDepth = 0, rimDepth = 0;
    for (const Segment& s : banded.segmentInfo) (s.label == cap ? capDepth : rimDepth) = s.meanDepth;
    EXPECT_LT(capDepth, rimDepth);  // eq. 4.3: the cap is the shallower
}

namespace {

/// One segment, 1 px = 1 mm: a 60 x 40 body at 30 mm and a 16 x 16 head beside it at 10 mm, joined
/// along 8 rows, with a 4 mm ramp between them so no depth edge parts them.
std::pair<LabelMap, FloatMap> bodyAndHead()
{
    LabelMap segments(100, 60, 0);
    FloatMap distance(100, 60, 0.0f);
    for (int y = 10; y < 50; ++y)
        for (int x = 5; x < 65; ++x) {
            segments.at(x, y) = 1;
            distance.at(x, y) = 30.0f;
        }
    for (int y = 10; y < 26; ++y)
        for (int x = 65; x < 81; ++x) {
            segments.at(x, y) = 1;
            distance.at(x, y) = 10.0f;
        }
    for (int y = 10; y < 18; ++y)
        for (int x = 61; x < 69; ++x) distance.at(x, y) = 30.0f - 20.0f * static_cast<float>(x - 61) / 8.0f;
    for (int y = 18; y < 26; ++y)
        for (int x = 61; x < 65; ++x) distance.at(x, y) = 30.0f;
    // Rows 18..25 of the head touch the body only through the body's last column (x = 64).
    return {segments, distance};
}

} // namespace

TEST(Segments, DepthBandsCutAPartAtItsOwnDepthButNotARing)
{
    auto [segments, distance] = bodyAndHead();
    LabelMap pieces;
    EXPECT_EQ(splitByDepthBands(segments, distance, 0.0f, 6.0, 1.0, pieces), 2);
    EXPECT_NE(pieces.at(30, 30), pieces.at(75, 15));  // the head is a part of its own

    // A frame around the body at 10 mm, joining the head: the body has all of its outline on the
    // frame, but it stands in front of everything around it, a cap and not a ring, so it stays.
    for (int y = 4; y < 56; ++y)
        for (int x = 0; x < 90; ++x)
            if (segments.at(x, y) == 0) {
                segments.at(x, y) = 1;
                distance.at(x, y) = 10.0f;
            }
    EXPECT_EQ(splitByDepthBands(segments, distance, 0.0f, 6.0, 1.0, pieces), 2);
    EXPECT_NE(pieces.at(30, 30), pieces.at(2, 30));
    EXPECT_EQ(pieces.at(75, 15), pieces.at(2, 30));  // the head, at the frame's depth, is one with it
    // The same frame in front of the body (at 50 mm): now the body is the hole of a ring, and rejoins it.
    for (int y = 4; y < 56; ++y)
        for (int x = 0; x < 90; ++x)
            if (distance.at(x, y) == 10.0f) distance.at(x, y) = 50.0f;
    EXPECT_EQ(splitByDepthBands(segments, distance, 0.0f, 6.0, 1.0, pieces), 1);
}

TEST(Merges, PointsOfTwoBoxesMergeIntoOneSegment)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(twoBoxes()), card);
    const ShapeResult r = runShapeStage(maps, ShapeParams{}, {{{-15, 40}, {15, 40}}});
    EXPECT_TRUE(r.mergeNotes.empty());
    ASSERT_EQ(r.segmentInfo.size(), 1u);
    expectPartition(r.segments, maps.coverage, 1);
    // The unmerged map is kept.
    int unmerged = 0;
    for (auto l : r.unmergedSegments.pixels) unmerged = std::max(unmerged, int(l));
    EXPECT_EQ(unmerged, 2);
}

TEST(Merges, SurviveRerunsWithOtherUpstreamParameters)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(threeBoxes()), card);
    const std::vector<MergeGroup> merges{{{-20, 30}, {0, 50}}};
    ShapeParams a;
    ShapeParams b;
    b.k = 0.2;
    b.cannyHigh = 0.2;
    b.cannyLow = 0.05;
    b.erodePx = 2;
    for (const ShapeParams& p : {a, b}) {
        const ShapeResult r = runShapeStage(maps, p, merges);
        EXPECT_TRUE(r.mergeNotes.empty());
        EXPECT_EQ(r.segmentInfo.size(), 2u);
        const int first = labelAt(r.segments, card, {-20, 30}), second = labelAt(r.segments, card, {0, 50});
        const int third = labelAt(r.segments, card, {20, 40});
        EXPECT_EQ(first, second);
        EXPECT_NE(first, third);
    }
}

TEST(Merges, PointJustOutsideSnapsAndFarPointIsNoted)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(twoBoxes()), card);
    // 1 mm left of the left box: snapped.
    const ShapeResult snapped = runShapeStage(maps, ShapeParams{}, {{{-31, 40}, {15, 40}}});
    EXPECT_TRUE(snapped.mergeNotes.empty());
    EXPECT_EQ(snapped.segmentInfo.size(), 1u);
    // 10 mm away: noted, and nothing merged.
    const ShapeResult far = runShapeStage(maps, ShapeParams{}, {{{-15, 40}, {15, 40}}, {{-40, 40}, {15, 40}}});
    ASSERT_EQ(far.mergeNotes.size(), 1u);
    EXPECT_EQ(far.mergeNotes[0].group, 1);
    EXPECT_NE(far.mergeNotes[0].message.find("point 1"), std::string::npos) << far.mergeNotes[0].message;
    EXPECT_NE(far.mergeNotes[0].message.find("outside"), std::string::npos) << far.mergeNotes[0].message;
    EXPECT_EQ(far.segmentInfo.size(), 1u);  // Group 0 still merged.
}

TEST(Merges, NonNeighboursAreNotedAndNotJoined)
{
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(threeBoxes()), card);
    const ShapeResult r = runShapeStage(maps, ShapeParams{}, {{{-20, 40}, {20, 40}}});
    ASSERT_EQ(r.mergeNotes.size(), 1u);
    EXPECT_EQ(r.mergeNotes[0].group, 0);
    EXPECT_NE(r.mergeNotes[0].message.find("point 2"), std::string::npos) << r.mergeNotes[0].message;
    EXPECT_NE(r.mergeNotes[0].message.find("neighbour"), std::string::npos);
    EXPECT_EQ(r.segmentInfo.size(), 3u);

    // With the middle box in the group, all three are connected and merge.
    const ShapeResult all = runShapeStage(maps, ShapeParams{}, {{{-20, 40}, {20, 40}, {0, 40}}});
    EXPECT_TRUE(all.mergeNotes.empty());
    EXPECT_EQ(all.segmentInfo.size(), 1u);
    // And across groups: the second group sees the first group's merged segment as one neighbour.
    const ShapeResult chained = runShapeStage(maps, ShapeParams{}, {{{-20, 40}, {0, 40}}, {{0, 30}, {20, 40}}});
    EXPECT_TRUE(chained.mergeNotes.empty());
    EXPECT_EQ(chained.segmentInfo.size(), 1u);
}

TEST(SegmentDepth, Eq43IsTheMeanOfRemappedDepth)
{
    const CardSpec card = cardWithView(200, 160, 2);
    Mesh m = makeSphere({-12, 35, 25}, 22);
    test::append(m, makeBox({5, 5, 0}, {40, 60, 18}));
    const ProjectionMaps maps = project(sceneInCardCoordinates(m), card);
    ShapeParams p;
    p.alpha = 1.3;
    p.beta = 0.8;
    const ShapeResult r = runShapeStage(maps, p);
    ASSERT_GE(r.segmentInfo.size(), 2u);
    std::map<int, std::pair<double, int>> brute;
    for (std::size_t i = 0; i < r.segments.pixels.size(); ++i)
        if (r.segments.pixels[i] > 0) {
            auto& [sum, n] = brute[r.segments.pixels[i]];
            sum += r.remappedDepth.pixels[i];
            ++n;
        }
    for (std::size_t s = 0; s < r.segmentInfo.size(); ++s) {
        const Segment& seg = r.segmentInfo[s];
        EXPECT_EQ(seg.label, int(s) + 1);
        EXPECT_EQ(seg.pixelCount, brute[seg.label].second);
        EXPECT_NEAR(seg.meanDepth, brute[seg.label].first / brute[seg.label].second, 1e-9);
        // The anchor lies in its own segment, inside the bounding box.
        EXPECT_EQ(labelAt(r.segments, card, seg.anchorMm), seg.label);
        const Vec2 a = card.cardToPixel(seg.anchorMm.x, seg.anchorMm.y);
        EXPECT_GE(std::lround(a.x), seg.bboxX0);
        EXPECT_LE(std::lround(a.x), seg.bboxX1);
        EXPECT_GE(std::lround(a.y), seg.bboxY0);
        EXPECT_LE(std::lround(a.y), seg.bboxY1);
    }
}

TEST(SegmentDepth, AnchorIsTheMostInteriorPixel)
{
    LabelMap seg(30, 20, 0);
    for (int y = 2; y < 17; ++y)
        for (int x = 3; x < 26; ++x) seg.at(x, y) = 1;
    const CardSpec card = cardWithView(30, 20);
    const auto info = describeSegments(seg, FloatMap(30, 20, 0.5f), card);
    ASSERT_EQ(info.size(), 1u);
    const Vec2 a = card.cardToPixel(info[0].anchorMm.x, info[0].anchorMm.y);
    EXPECT_NEAR(a.y, 9, 0.01);  // Rows 2..16: the middle row.
    EXPECT_GE(a.x, 9);
    EXPECT_LE(a.x, 19);
    EXPECT_EQ(info[0].pixelCount, 15 * 23);
    EXPECT_DOUBLE_EQ(info[0].meanDepth, 0.5);
    EXPECT_EQ(info[0].bboxX0, 3);
    EXPECT_EQ(info[0].bboxX1, 25);
    EXPECT_EQ(info[0].bboxY0, 2);
    EXPECT_EQ(info[0].bboxY1, 16);
}

TEST(ShapeParams, ValidationNamesTheParameter)
{
    const auto expectName = [](ShapeParams p, const std::string& name) {
        try {
            p.validate();
            ADD_FAILURE() << "no error for " << name;
        } catch (const ParameterError& e) {
            EXPECT_EQ(e.name(), name);
        }
    };
    EXPECT_NO_THROW(ShapeParams{}.validate());
    ShapeParams p;
    p.k = 1.5;
    expectName(p, "--k");
    p = {};
    p.k = -0.1;
    expectName(p, "--k");
    p = {};
    p.alpha = std::nan("");
    expectName(p, "--alpha");
    p = {};
    p.beta = 0;
    expectName(p, "--beta");
    p = {};
    p.beta = INFINITY;
    expectName(p, "--beta");
    p = {};
    p.cannyHigh = 1.2;
    expectName(p, "--canny-high");
    p = {};
    p.cannyLow = 0.3;  // Above the default high of 0.25.
    expectName(p, "--canny-low");
    p = {};
    p.cannyLow = -0.1;
    expectName(p, "--canny-low");
    p = {};
    p.erodePx = -1;
    expectName(p, "--erode");
    p = {};
    p.erodePx = 101;
    expectName(p, "--erode");
    p = {};
    p.depthBandMm = -1;
    expectName(p, "--depth-band");
    p = {};
    p.light = {0, 0, 0};
    expectName(p, "--light");
    p = {};
    p.light = {0, NAN, 1};
    expectName(p, "--light");

    const ProjectionMaps maps = project(Scene{}, cardWithView(10, 10));
    ShapeParams bad;
    bad.k = 2;
    EXPECT_THROW(runShapeStage(maps, bad), ParameterError);
}

TEST(ShapeStage, EmptySceneGivesNoSegments)
{
    const ProjectionMaps maps = project(Scene{}, cardWithView(40, 30));
    const ShapeResult r = runShapeStage(maps, ShapeParams{}, {{{0, 10}, {5, 10}}});
    EXPECT_EQ(r.pieceCount, 0);
    EXPECT_TRUE(r.segmentInfo.empty());
    EXPECT_EQ(r.mergeNotes.size(), 2u);  // Both points lie outside the (empty) silhouette.
}

TEST(LabelColour, BlackForBackgroundDistinctAndStable)
{
    EXPECT_EQ(labelColour(0), (std::array<std::uint8_t, 3>{0, 0, 0}));
    std::set<std::array<std::uint8_t, 3>> colours;
    for (int l = 1; l <= 64; ++l) {
        EXPECT_EQ(labelColour(l), labelColour(l));
        EXPECT_NE(labelColour(l), labelColour(0));
        colours.insert(labelColour(l));
    }
    EXPECT_EQ(colours.size(), 64u);
}

bool isPng(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(StageImages, WritesEveryIntermediateAsPng)
{
    const CardSpec card = cardWithView(100, 80);
    const ShapeResult r = runShapeStage(project(sceneInCardCoordinates(threeBoxes()), card), ShapeParams{});
    const auto dir = std::filesystem::temp_directory_path() / "origamic-shape-test" / "images";
    std::filesystem::remove_all(dir.parent_path());
    writeStageImages(r, dir);
    for (const char* name : {"shading.png", "depth.png", "remapped-depth.png", "shading-edges.png", "depth-edges.png",
                             "pieces.png", "segments-unmerged.png", "segments.png"})
        EXPECT_TRUE(isPng(dir / name)) << name;

    // A directory that cannot be created: the error names the path.
    const auto blocker = dir.parent_path() / "a-file";
    std::ofstream(blocker) << "x";
    try {
        writeStageImages(r, blocker / "sub");
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("a-file"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir.parent_path());
}

// The bundled bunny, seen from the side: model +y up, model +z towards the viewer gives the classic
// side silhouette (facing left); +x would show it from the front.
Scene bunnyScene()
{
    Scene scene;
    SceneModel model{loadMesh(test::sampleModel()), {}};
    model.placement.orientation.up = Axis::PosY;
    model.placement.orientation.front = Axis::PosZ;
    scene.models.push_back(std::move(model));
    return scene;
}

TEST(ShapeStage, BunnyGivesSensibleSegmentsDeterministically)
{
    const CardSpec card;  // 150 x 200 mm at 5 px/mm: a 750 x 500 view.
    const Scene scene = bunnyScene();
    const ProjectionMaps maps = project(scene, card);
    int covered = 0;
    for (auto c : maps.coverage.pixels) covered += c;
    const double share = double(covered) / double(maps.coverage.pixels.size());
    EXPECT_GT(share, 0.2);
    EXPECT_LT(share, 0.8);
    const ShapeResult a = runShapeStage(maps, ShapeParams{});
    EXPECT_GE(a.segmentInfo.size(), 3u);
    EXPECT_LE(a.segmentInfo.size(), 60u);
    expectPartition(a.segments, maps.coverage, static_cast<int>(a.segmentInfo.size()));

    const ShapeResult b = runShapeStage(project(scene, card), ShapeParams{});
    EXPECT_EQ(a.shading, b.shading);
    EXPECT_EQ(a.depthEdges, b.depthEdges);
    EXPECT_EQ(a.pieces, b.pieces);
    EXPECT_EQ(a.segments, b.segments);
    if (const char* dir = std::getenv("ORIGAMIC_SHAPE_IMAGES")) writeStageImages(a, dir);
}

} // namespace
} // namespace origamic
