// outlineOf on hand-built cards: exact folds, straight side cuts on fold ends, smooth curves within tolerance.
#include "HandLayouts.h"
#include "output/CardOutline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

using namespace origamic;
using namespace origamic::test;

namespace {

struct Seg {
    SheetPoint a, b;
};

double distToSeg(SheetPoint p, SheetPoint a, SheetPoint b)
{
    const double dx = b.x - a.x, dv = b.v - a.v, l2 = dx * dx + dv * dv;
    const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.v - a.v) * dv) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * dx), p.v - (a.v + t * dv));
}

SheetPoint bezier(const CubicSegment& s, double t)
{
    const double u = 1 - t;
    const double a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
    return {a * s.p0.x + b * s.c0.x + c * s.c1.x + d * s.p1.x, a * s.p0.v + b * s.c0.v + c * s.c1.v + d * s.p1.v};
}

/// Pixel edges that must be cut, derived here independently: different values, not on a fold.
std::vector<Seg> boundaryEdges(const SheetLayout& l)
{
    const double p = l.card.pxPerMm, hw = l.card.widthMm / 2;
    const int front = l.front.height;
    auto X = [&](int i) { return i / p - hw; };
    auto V = [&](int j) { return (front - j) / p; };
    auto onFold = [&](int c, int j) {
        for (const Fold& f : l.folds)
            if (std::abs(f.vMm - V(j)) < 1e-9 && X(c) >= f.x0Mm - 1e-9 && X(c + 1) <= f.x1Mm + 1e-9) return true;
        return false;
    };
    std::vector<Seg> out;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 1; c < l.sheet.width; ++c)
            if (l.sheet.at(c - 1, r) != l.sheet.at(c, r)) out.push_back({{X(c), V(r)}, {X(c), V(r + 1)}});
    for (int j = 1; j < l.sheet.height; ++j)
        for (int c = 0; c < l.sheet.width; ++c)
            if (l.sheet.at(c, j - 1) != l.sheet.at(c, j) && !onFold(c, j)) out.push_back({{X(c), V(j)}, {X(c + 1), V(j)}});
    return out;
}

/// Largest distance between the fitted cuts and the pixel boundary, both ways.
double maxDeviation(const CardOutline& o, const std::vector<Seg>& edges)
{
    std::vector<SheetPoint> samples;
    for (const CutPath& c : o.cuts)
        for (const CubicSegment& s : c.segments)
            for (int k = 0; k <= 64; ++k) samples.push_back(bezier(s, k / 64.0));
    double worst = 0;
    for (const SheetPoint& q : samples) {
        double best = std::numeric_limits<double>::max();
        for (const Seg& e : edges) best = std::min(best, distToSeg(q, e.a, e.b));
        worst = std::max(worst, best);
    }
    for (const Seg& e : edges)
        for (SheetPoint q : {e.a, e.b, SheetPoint{(e.a.x + e.b.x) / 2, (e.a.v + e.b.v) / 2}}) {
            double best = std::numeric_limits<double>::max();
            for (const CutPath& c : o.cuts)
                for (const CubicSegment& s : c.segments)
                    for (int k = 0; k < 64; ++k) best = std::min(best, distToSeg(q, bezier(s, k / 64.0), bezier(s, (k + 1) / 64.0)));
            worst = std::max(worst, best);
        }
    return worst;
}

bool straight(const CubicSegment& s)
{
    return distToSeg(s.c0, s.p0, s.p1) < 1e-9 && distToSeg(s.c1, s.p0, s.p1) < 1e-9;
}

bool isFoldEnd(const CardOutline& o, SheetPoint p)
{
    for (const FoldLine& f : o.folds)
        if ((f.a.x == p.x && f.a.v == p.v) || (f.b.x == p.x && f.b.v == p.v)) return true;
    return false;
}

/// Paints a disk into layer `id`, row by row (LayoutBuilder paints rectangles).
void paintDisk(LayoutBuilder& b, const CardSpec& card, int id, double cx, double cy, double radius)
{
    for (int r = 0; r < card.viewHeightPx(); ++r) {
        const double y = card.pixelToCard(0, r).y;
        const double dy = y - cy;
        if (std::abs(dy) >= radius) continue;
        const double half = std::sqrt(radius * radius - dy * dy);
        b.paint(id, cx - half, cx + half, y - 0.5 / card.pxPerMm, y + 0.5 / card.pxPerMm);
    }
}

/// A layer with a rectangular window cut out of it (sheet x −5..5, v 5..15); `windowPatch` gets the
/// patch the window was cut from.
SheetLayout cardWithWindow(int* windowPatch = nullptr)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    b.connect(a, 0, 30, -20, 20);
    SheetLayout l = b.build();
    const double p = l.card.pxPerMm;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 0; c < l.sheet.width; ++c) {
            const double x = (c + 0.5) / p - 50, v = (l.front.height - r - 0.5) / p;
            if (x > -5 && x < 5 && v > 5 && v < 15) {
                if (windowPatch) *windowPatch = l.sheet.at(c, r);
                l.sheet.at(c, r) = -1;
            }
        }
    return l;
}

void expectConsecutive(const CutPath& c)
{
    for (std::size_t k = 0; k + 1 < c.segments.size(); ++k) {
        EXPECT_EQ(c.segments[k].p1.x, c.segments[k + 1].p0.x);
        EXPECT_EQ(c.segments[k].p1.v, c.segments[k + 1].p0.v);
    }
    if (c.closed) {
        EXPECT_EQ(c.segments.back().p1.x, c.segments.front().p0.x);
        EXPECT_EQ(c.segments.back().p1.v, c.segments.front().p0.v);
    }
}

} // namespace

TEST(Outline, BoxCardFoldsAreExact)
{
    const SheetLayout l = boxCard();
    const CardOutline o = outlineOf(l);
    EXPECT_DOUBLE_EQ(o.widthMm, 100);
    EXPECT_DOUBLE_EQ(o.heightMm, 100);
    ASSERT_EQ(o.folds.size(), l.folds.size());
    std::set<double> vs;
    for (std::size_t i = 0; i < o.folds.size(); ++i) {
        const FoldLine& f = o.folds[i];
        EXPECT_EQ(f.a.v, l.folds[i].vMm);
        EXPECT_EQ(f.b.v, l.folds[i].vMm);
        EXPECT_EQ(f.a.x, l.folds[i].x0Mm);
        EXPECT_EQ(f.b.x, l.folds[i].x1Mm);
        EXPECT_EQ(f.kind, l.folds[i].kind);
        vs.insert(f.a.v);
    }
    EXPECT_EQ(vs, (std::set<double>{-10, 0, 20, 30}));
    // Central fold in two pieces beside the strip, plus the three folds of the box.
    EXPECT_EQ(o.folds.size(), 5u);
}

TEST(Outline, BoxCardCutsAreTheTwoStraightSides)
{
    const SheetLayout l = boxCard();
    const CardOutline o = outlineOf(l);
    ASSERT_FALSE(o.cuts.empty());
    std::map<double, std::vector<std::pair<double, double>>> sides;  // x → v ranges
    for (const CutPath& c : o.cuts) {
        EXPECT_FALSE(c.closed);
        expectConsecutive(c);
        for (const CubicSegment& s : c.segments) {
            EXPECT_TRUE(straight(s));
            EXPECT_EQ(s.p0.x, s.p1.x);  // vertical
            ASSERT_TRUE(s.p0.x == -20 || s.p0.x == 20) << s.p0.x;
            sides[s.p0.x].push_back({std::min(s.p0.v, s.p1.v), std::max(s.p0.v, s.p1.v)});
        }
        // Every cut ends exactly on a fold's end: the paper is cut up to the fold, not short of it.
        EXPECT_TRUE(isFoldEnd(o, c.segments.front().p0));
        EXPECT_TRUE(isFoldEnd(o, c.segments.back().p1));
        // Nothing along the sheet border.
        for (const CubicSegment& s : c.segments)
            for (SheetPoint q : {s.p0, s.p1}) {
                EXPECT_LT(std::abs(q.x), 50);
                EXPECT_LT(std::abs(q.v), 50);
            }
    }
    ASSERT_EQ(sides.size(), 2u);
    for (auto& [x, ranges] : sides) {
        std::sort(ranges.begin(), ranges.end());
        EXPECT_EQ(ranges.front().first, -10) << x;
        EXPECT_EQ(ranges.back().second, 30) << x;
        for (std::size_t k = 0; k + 1 < ranges.size(); ++k) EXPECT_EQ(ranges[k].second, ranges[k + 1].first);
    }
    // One straight segment per piece; pieces split only where three regions meet (v = 0 and v = 20).
    std::size_t segments = 0;
    for (const CutPath& c : o.cuts) segments += c.segments.size();
    EXPECT_EQ(segments, 6u);
    EXPECT_EQ(o.cuts.size(), 6u);
}

TEST(Outline, StaircasesHaveOnlyVerticalCutsOnFoldEnds)
{
    for (const SheetLayout& l : {staircaseCard(), supportedStaircaseCard(), slidingCard()}) {
        const CardOutline o = outlineOf(l);
        EXPECT_EQ(o.folds.size(), l.folds.size());
        for (const CutPath& c : o.cuts) {
            expectConsecutive(c);
            for (const CubicSegment& s : c.segments) EXPECT_TRUE(straight(s));
        }
        EXPECT_LE(maxDeviation(o, boundaryEdges(l)), 1e-9);
    }
}

TEST(Outline, CurvedSideIsSmoothWithinToleranceAndEndsOnFolds)
{
    const CardSpec card = smallCard();
    LayoutBuilder b(card);
    const int a = b.layer(10, -20, 20, 0, 30);
    paintDisk(b, card, a, 20, 15, 10);  // a round bump on the right side
    b.connect(a, 0, 30, -20, 20);
    const SheetLayout l = b.build();
    const double tol = 0.25;
    const CardOutline o = outlineOf(l, tol);
    const auto edges = boundaryEdges(l);
    EXPECT_LE(maxDeviation(o, edges), tol + 1e-6);
    std::size_t segments = 0;
    for (const CutPath& c : o.cuts) {
        expectConsecutive(c);
        segments += c.segments.size();
        ASSERT_FALSE(c.closed);
        for (SheetPoint end : {c.segments.front().p0, c.segments.back().p1}) EXPECT_TRUE(isFoldEnd(o, end));
    }
    EXPECT_LT(segments, edges.size() / 4) << "staircase left in the cut";
    bool curved = false;
    for (const CutPath& c : o.cuts)
        for (const CubicSegment& s : c.segments) curved = curved || !straight(s);
    EXPECT_TRUE(curved);
    // The left side is a straight pixel line: it stays straight, exactly at x = -20.
    for (const CutPath& c : o.cuts)
        if (c.segments.front().p0.x < 0)
            for (const CubicSegment& s : c.segments) {
                EXPECT_TRUE(straight(s));
                EXPECT_EQ(s.p0.x, -20);
                EXPECT_EQ(s.p1.x, -20);
            }
}

TEST(Outline, FloatingDiskIsOneClosedSmoothLoop)
{
    const CardSpec card{100, 100, 4};
    LayoutBuilder b(card);
    const int a = b.layer(10, 100, 101, 100, 101);  // empty rectangle; the disk is painted next
    paintDisk(b, card, a, 0, 30, 12);
    const SheetLayout l = b.build();
    for (double tol : {0.1, 0.25, 0.5}) {
        const CardOutline o = outlineOf(l, tol);
        ASSERT_EQ(o.cuts.size(), 1u);
        const CutPath& c = o.cuts.front();
        EXPECT_TRUE(c.closed);
        expectConsecutive(c);
        const auto edges = boundaryEdges(l);
        EXPECT_LE(maxDeviation(o, edges), tol + 1e-6) << tol;
        // Below half a pixel the staircase itself is the tolerance band; only coarser ones must be smooth.
        if (tol >= 0.5 / card.pxPerMm) {
            EXPECT_LT(c.segments.size(), edges.size() / 4) << tol;
        }
        std::printf("disk, tolerance %.2f mm: %zu segments for %zu pixel edges\n", tol, c.segments.size(), edges.size());
    }
}

TEST(Outline, RectangularHoleKeepsSharpCorners)
{
    // A layer with a rectangular window: a closed loop whose four corners stay exact lattice corners.
    const SheetLayout l = cardWithWindow();
    const CardOutline o = outlineOf(l);
    int closed = 0;
    for (const CutPath& c : o.cuts) {
        if (!c.closed) continue;
        ++closed;
        EXPECT_EQ(c.segments.size(), 4u);
        for (const CubicSegment& s : c.segments) {
            EXPECT_TRUE(straight(s));
            EXPECT_TRUE(std::abs(s.p0.x) == 5 && (s.p0.v == 5 || s.p0.v == 15)) << s.p0.x << " " << s.p0.v;
        }
    }
    EXPECT_EQ(closed, 1);
}

namespace {

/// Even-odd test of a sheet point against a region's loops, each flattened finely.
bool insideRegion(const PatchRegion& region, SheetPoint q)
{
    bool inside = false;
    for (const auto& loop : region.loops) {
        std::vector<SheetPoint> pts{loop.front().p0};
        for (const CubicSegment& s : loop)
            for (int k = 1; k <= 16; ++k) pts.push_back(bezier(s, k / 16.0));
        for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
            const SheetPoint a = pts[k], b = pts[k + 1];
            if ((a.v > q.v) != (b.v > q.v) && q.x < a.x + (q.v - a.v) * (b.x - a.x) / (b.v - a.v)) inside = !inside;
        }
    }
    return inside;
}

/// Every region is closed loops of exactly joined pieces, and fills its patch's pixels (even-odd)
/// wherever the patch is more than the tolerance from its border.
void expectRegionsFillTheirPatches(const SheetLayout& l, const CardOutline& o, double tol)
{
    std::set<int> labels;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 0; c < l.sheet.width; ++c)
            if (l.sheet.at(c, r) >= 0) labels.insert(l.sheet.at(c, r));
    std::set<int> regions;
    for (const PatchRegion& region : o.regions) {
        regions.insert(region.patch);
        ASSERT_FALSE(region.loops.empty()) << region.patch;
        for (const auto& loop : region.loops) {
            CutPath asPath;
            asPath.segments = loop;
            asPath.closed = true;
            expectConsecutive(asPath);
        }
    }
    EXPECT_EQ(regions, labels);
    const double p = l.card.pxPerMm;
    const int reach = static_cast<int>(std::ceil(tol * p)) + 1;
    int checked = 0;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 0; c < l.sheet.width; ++c) {
            const int id = l.sheet.at(c, r);
            bool interior = true;
            for (int dr = -reach; dr <= reach && interior; ++dr)
                for (int dc = -reach; dc <= reach && interior; ++dc)
                    interior = l.sheet.contains(c + dc, r + dr) && l.sheet.at(c + dc, r + dr) == id;
            if (!interior || (c + r) % 3 != 0) continue;  // every third pixel keeps the test quick
            const SheetPoint q{(c + 0.5) / p - l.card.widthMm / 2, (l.front.height - r - 0.5) / p};
            for (const PatchRegion& region : o.regions)
                EXPECT_EQ(insideRegion(region, q), region.patch == id)
                    << "patch " << region.patch << " at pixel " << c << "," << r << " (label " << id << ")";
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

} // namespace

TEST(Outline, PatchRegionsFillTheirPatchesWithTheCutCurves)
{
    const CardSpec card = smallCard();
    LayoutBuilder b(card);
    const int a = b.layer(10, -20, 20, 0, 30);
    paintDisk(b, card, a, 20, 15, 10);
    b.connect(a, 0, 30, -20, 20);
    const SheetLayout l = b.build();
    const CardOutline o = outlineOf(l, 0.25);
    expectRegionsFillTheirPatches(l, o, 0.25);
    // A region's curved pieces are the cuts' own segments, bit for bit (the shade meets the line);
    // a straight piece of a cut lies on a line of the region (joined there with the fold edges beyond).
    for (const CutPath& c : o.cuts)
        for (int side : c.sides) {
            if (side < 0) continue;
            const auto region = std::find_if(o.regions.begin(), o.regions.end(), [&](const PatchRegion& r) { return r.patch == side; });
            ASSERT_NE(region, o.regions.end());
            for (const CubicSegment& s : c.segments) {
                bool found = false;
                for (const auto& loop : region->loops)
                    for (const CubicSegment& t : loop) {
                        if (straight(s))
                            found = found || (straight(t) && distToSeg(s.p0, t.p0, t.p1) == 0 && distToSeg(s.p1, t.p0, t.p1) == 0);
                        else
                            found = found || (t.p0.x == s.p0.x && t.p0.v == s.p0.v && t.c0.x == s.c0.x && t.c0.v == s.c0.v
                                              && t.c1.x == s.c1.x && t.c1.v == s.c1.v && t.p1.x == s.p1.x && t.p1.v == s.p1.v)
                                || (t.p0.x == s.p1.x && t.p0.v == s.p1.v && t.c0.x == s.c1.x && t.c0.v == s.c1.v
                                    && t.c1.x == s.c0.x && t.c1.v == s.c0.v && t.p1.x == s.p0.x && t.p1.v == s.p0.v);
                    }
                EXPECT_TRUE(found) << "a segment of a cut beside patch " << side << " is not in its region";
            }
        }
}

TEST(Outline, PatchRegionWithAHoleHasTwoLoops)
{
    int layerPatch = -1;
    const SheetLayout l = cardWithWindow(&layerPatch);
    const CardOutline o = outlineOf(l);
    expectRegionsFillTheirPatches(l, o, 0.25);
    const auto region = std::find_if(o.regions.begin(), o.regions.end(), [&](const PatchRegion& r) { return r.patch == layerPatch; });
    ASSERT_NE(region, o.regions.end());
    EXPECT_EQ(region->loops.size(), 2u) << "its outline and the window";
    EXPECT_FALSE(insideRegion(*region, {0, 10})) << "the window is a hole";
    EXPECT_TRUE(insideRegion(*region, {0, 2})) << "below the window is the layer";
}
