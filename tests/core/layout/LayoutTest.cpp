// layoutCard and reinforceLayer on hand-painted layers (thesis ch. 5, GEOMETRY.md): the
// connections, folds and notes are counted by hand.
#include "HandLayouts.h"
#include "layout/LayoutDetail.h"

#include "common/Error.h"
#include "stability/Stability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

using namespace origamic;
using namespace origamic::test;
namespace ld = origamic::layout_detail;

namespace {

int countFolds(const SheetLayout& l, int vertical, int horizontal, FoldKind kind, double v)
{
    return static_cast<int>(std::count_if(l.folds.begin(), l.folds.end(), [&](const Fold& f) {
        return f.verticalPatch == vertical && f.horizontalPatch == horizontal && f.kind == kind
            && std::abs(f.vMm - v) < 1e-9;
    }));
}

int layerPatch(const SheetLayout& l, int layer)
{
    for (const Patch& p : l.patches)
        if (p.kind == PatchKind::Layer && p.layer == layer) return p.id;
    return -1;
}

int connectionPatch(const SheetLayout& l, int index)
{
    for (const Patch& p : l.patches)
        if (p.kind == PatchKind::Connection && p.connection == index) return p.id;
    return -1;
}

/// Index of the first connection from `source` to `target`, −1 if none.
int findConnection(const SheetLayout& l, int source, int target, ConnectionKind kind = ConnectionKind::Horizontal)
{
    for (std::size_t i = 0; i < l.connections.size(); ++i)
        if (l.connections[i].source == source && l.connections[i].target == target && l.connections[i].kind == kind)
            return static_cast<int>(i);
    return -1;
}

std::string allNotes(const SheetLayout& l)
{
    std::string s;
    for (const std::string& n : l.notes) s += n + "\n";
    return s;
}

/// The LayerSet a builder paints (its connections are not used).
LayerSet layersOf(LayoutBuilder& b) { return b.build().layers; }

const ld::ContourSample* sampleAt(const std::vector<ld::ContourSample>& s, int x, int y)
{
    for (const ld::ContourSample& c : s)
        if (c.point.x == x && c.point.y == y) return &c;
    return nullptr;
}

} // namespace

TEST(LayoutParams, ValidateNamesTheOption)
{
    auto nameOf = [](LayoutParams p) {
        try {
            p.validate();
        } catch (const ParameterError& e) {
            return e.name();
        }
        return std::string();
    };
    EXPECT_EQ(nameOf({}), "");
    LayoutParams p;
    p.delta12 = 0;
    EXPECT_EQ(nameOf(p), "--delta");
    p = {};
    p.delta21 = -1;
    EXPECT_EQ(nameOf(p), "--delta");
    p = {};
    p.epsilon = -0.1;
    EXPECT_EQ(nameOf(p), "--epsilon");
    p = {};
    p.minConnectionMm = 0;
    EXPECT_EQ(nameOf(p), "--min-connection");
    p = {};
    p.verticalWidthMm = -2;
    EXPECT_EQ(nameOf(p), "--vertical-width");
    p = {};
    p.nu = 0;
    EXPECT_EQ(nameOf(p), "--nu");
}

TEST(Contours, FlatTopScoresHorizontalAndSideScoresVertical)
{
    LayoutBuilder b(smallCard());
    b.layer(10, -20, 20, 0, 30);  // columns 60..139, rows 40..99
    const LayerSet set = layersOf(b);
    const auto samples = ld::scoreContours(set.labels, LayoutParams{});
    const ld::ContourSample* top = sampleAt(samples, 100, 40);
    const ld::ContourSample* side = sampleAt(samples, 60, 70);
    ASSERT_TRUE(top && side);
    EXPECT_EQ(top->point.neighbour, 0);
    EXPECT_TRUE(top->sides & ld::Up);
    EXPECT_GT(top->point.sH, top->point.sV);
    EXPECT_GT(side->point.sV, side->point.sH);
    EXPECT_NEAR(top->point.sH, 1.0 / 1e-3 + 0.05, 1e-6);  // eq. 5.1 with a flat (clamped) slope
    EXPECT_NEAR(side->point.sV, 1e3 + 0.05, 1e-6);         // eq. 5.2 with an upright slope
    // Layout.contour carries the same points for the layout view.
    EXPECT_EQ(layoutCard(set, LayoutParams{}).contour.size(), samples.size());
}

TEST(Contours, SeedGrowSplitsAnLShapedContourInTwo)
{
    // A block in the card's lower-left corner: only its top and right side border the backdrop.
    LayoutBuilder b(smallCard());
    b.layer(10, -50, -10, 0, 20);
    const LayerSet set = layersOf(b);
    const auto samples = ld::scoreContours(set.labels, LayoutParams{});
    const auto segments = ld::growSegments(samples, set.labels.width, set.labels.height);
    ASSERT_EQ(segments.size(), 2u);
    std::size_t total = 0;
    int horizontal = 0, vertical = 0;
    for (const auto& s : segments) {
        total += s.points.size();
        (s.kind == ConnectionKind::Horizontal ? horizontal : vertical) += 1;
        EXPECT_EQ(s.layer, 1);
        EXPECT_EQ(s.neighbour, 0);
    }
    EXPECT_EQ(horizontal, 1);
    EXPECT_EQ(vertical, 1);
    EXPECT_EQ(total, samples.size());
}

TEST(Layout, BoxGetsAConnectionToTheBackdropAtItsTop)
{
    LayoutBuilder b(smallCard());
    b.layer(10, -20, 20, 0, 30);
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    ASSERT_EQ(l.connections.size(), 1u) << allNotes(l);
    const Connection& c = l.connections[0];
    EXPECT_EQ(c.source, 1);
    EXPECT_EQ(c.target, 0);
    EXPECT_EQ(c.kind, ConnectionKind::Horizontal);
    EXPECT_DOUBLE_EQ(c.heightMm, 30);
    EXPECT_DOUBLE_EQ(c.x0Mm, -20);
    EXPECT_DOUBLE_EQ(c.x1Mm, 20);
    EXPECT_DOUBLE_EQ(c.widthMm, 40);
    EXPECT_DOUBLE_EQ(c.erosion, 0);
    EXPECT_DOUBLE_EQ(c.score, 40);  // eq. 5.7: ℓ·ν
    const int layer = layerPatch(l, 1), con = connectionPatch(l, 0);
    EXPECT_EQ(countFolds(l, layer, 1, FoldKind::Valley, -10), 1);
    EXPECT_EQ(countFolds(l, layer, con, FoldKind::Mountain, 20), 1);
    EXPECT_EQ(countFolds(l, 0, con, FoldKind::Valley, 30), 1);
    EXPECT_TRUE(l.notes.empty()) << allNotes(l);
    EXPECT_EQ(l.front, l.layers.labels);  // a flat top needs no straightening
}

TEST(Layout, ErosionOfABumpIsTheHandCount)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    b.paint(a, 0, 4, 30, 31.5);  // 8 columns x 3 rows above the flat top
    const LayerSet set = layersOf(b);
    const SheetLayout l = layoutCard(set, LayoutParams{});
    ASSERT_EQ(l.connections.size(), 1u) << allNotes(l);
    EXPECT_DOUBLE_EQ(l.connections[0].heightMm, 30);  // B's bottom: Δ = 0.3 ≤ ε
    EXPECT_DOUBLE_EQ(l.connections[0].erosion, 24.0 / 80.0);
    for (int r = 37; r < 40; ++r)
        for (int c = 100; c < 108; ++c) EXPECT_EQ(l.front.at(c, r), 0);  // the bump went to the backdrop

    // The same Δ straight from eq. 5.5, and the bump's own height needs none.
    SheetLayout raw;
    raw.card = set.card;
    raw.layers = set;
    raw.front = set.labels;
    const LayoutParams params;
    const ld::Context ctx = ld::makeContext(raw, params);
    EXPECT_DOUBLE_EQ(ld::erosionScore(ctx, a, 60, 60, 140), 0.3);
    EXPECT_DOUBLE_EQ(ld::erosionScore(ctx, a, 63, 60, 140), 0.0);

    // With ε below 0.3 B moves up to the bump's top and the flat part grows instead.
    LayoutParams strict;
    strict.epsilon = 0.2;
    const SheetLayout s = layoutCard(set, strict);
    ASSERT_EQ(s.connections.size(), 1u) << allNotes(s);
    EXPECT_LE(s.connections[0].erosion, 0.2);
    EXPECT_GT(s.connections[0].heightMm, 30);
}

TEST(Layout, TooNarrowTopGetsNoConnectionAndANote)
{
    LayoutBuilder b(smallCard());
    b.layer(10, -1, 1, 0, 30);  // 2 mm wide < 3 mm
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    EXPECT_TRUE(l.connections.empty());
    EXPECT_FALSE(l.notes.empty());
    // The learner is told which candidate and why, with its numbers.
    ASSERT_EQ(l.refused.size(), 1u) << allNotes(l);
    const RefusedConnection& r = l.refused.front();
    EXPECT_EQ(r.kind, ConnectionKind::Horizontal);
    EXPECT_EQ(r.source, 1);
    EXPECT_EQ(r.target, 0);
    EXPECT_EQ(r.why.reason, Refusal::Reason::TooNarrow);
    EXPECT_NEAR(r.why.a, 2.0, 0.5);
    EXPECT_DOUBLE_EQ(r.why.b, LayoutParams{}.minConnectionMm);
    EXPECT_NEAR(r.xMm, -1.0, 0.5);
}

TEST(Layout, AVerticalBorderTooShortForItsDepthStepIsRefusedWithItsHeights)
{
    // Layer 1 (20 mm out) has layer 2 (10 mm out) beside it for only 10 mm of its side: a vertical
    // connection must be |D| = 10 mm high plus its ensuring part (§5.3).
    LayoutBuilder b(smallCard());
    b.layer(20, -20, 0, 0, 30);
    b.layer(10, 0, 20, 0, 10);
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    const auto it = std::find_if(l.refused.begin(), l.refused.end(), [](const RefusedConnection& r) {
        return r.kind == ConnectionKind::Vertical && r.source == 1 && r.target == 2;
    });
    ASSERT_NE(it, l.refused.end()) << allNotes(l);
    EXPECT_EQ(it->why.reason, Refusal::Reason::TooShort);
    EXPECT_FALSE(it->generated);
    EXPECT_NEAR(it->why.a, 10.0, 1.0);   // the border's height
    EXPECT_GT(it->why.b, 15.0 - 1e-9);   // |D| + |D|/2 + a row
    EXPECT_NE(allNotes(l).find("not generated, " + it->why.text), std::string::npos) << allNotes(l);
}

TEST(Layout, StaircaseGetsFrontToBackAndBackToBackdrop)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -20, 20, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, 30);
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    const int ab = findConnection(l, a, bb), b0 = findConnection(l, bb, 0);
    ASSERT_GE(ab, 0) << allNotes(l);
    ASSERT_GE(b0, 0) << allNotes(l);
    EXPECT_DOUBLE_EQ(l.connections[static_cast<std::size_t>(ab)].heightMm, 15);
    EXPECT_DOUBLE_EQ(l.connections[static_cast<std::size_t>(b0)].heightMm, 30);
    const int pa = layerPatch(l, a), pb = layerPatch(l, bb);
    const int cab = connectionPatch(l, ab), cb0 = connectionPatch(l, b0);
    EXPECT_EQ(countFolds(l, pa, cab, FoldKind::Mountain, -5), 1);
    EXPECT_EQ(countFolds(l, pb, cab, FoldKind::Valley, 5), 1);
    EXPECT_EQ(countFolds(l, pb, cb0, FoldKind::Mountain, 20), 1);
    EXPECT_EQ(countFolds(l, 0, cb0, FoldKind::Valley, 30), 1);
}

TEST(Layout, WiderFrontLayerGetsAStripThatAlsoReachesTheBackdrop)
{
    // The supportedStaircaseCard's layers: A's base extends past B, so one strip folds into both.
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -35, 35, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, 30);
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    int strip = -1;
    for (std::size_t i = 0; i < l.connections.size(); ++i)
        if (l.connections[i].source == a && l.connections[i].heightMm == 15) strip = static_cast<int>(i);
    ASSERT_GE(strip, 0) << allNotes(l);
    const int cs = connectionPatch(l, strip);
    EXPECT_EQ(countFolds(l, 0, cs, FoldKind::Valley, 15), 2);
    EXPECT_EQ(countFolds(l, layerPatch(l, bb), cs, FoldKind::Valley, 5), 1);
}

TEST(Layout, ThirdLayerOnTheSheetEliminatesTheColumnsItTakes)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 20);
    b.layer(30, -10, 10, 40, 50);  // floats in front: its sheet v ∈ [10, 20] is where a's strip goes
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    const int c = findConnection(l, a, 0);
    ASSERT_GE(c, 0) << allNotes(l);
    const Connection& con = l.connections[static_cast<std::size_t>(c)];
    EXPECT_TRUE(con.x1Mm <= -10 || con.x0Mm >= 10) << con.x0Mm << " " << con.x1Mm;
    EXPECT_DOUBLE_EQ(con.widthMm, 10);
    for (const std::string& n : l.notes) EXPECT_EQ(n.find("had no room"), std::string::npos) << n;
}

TEST(Layout, VerticalConnectionBetweenSideBySideLayersWithTheWedge)
{
    LayoutBuilder b(smallCard());
    const int f = b.layer(20, -20, 0, 0, 40);  // columns 60..99, rows 20..99
    const int t = b.layer(10, 0, 20, 0, 40);   // columns 100..139: deeper, right of f
    const SheetLayout l = layoutCard(layersOf(b), LayoutParams{});
    const int v = findConnection(l, f, t, ConnectionKind::Vertical);
    ASSERT_GE(v, 0) << allNotes(l);
    const Connection& con = l.connections[static_cast<std::size_t>(v)];
    // |D| = 20 px, ensuring part 10 px above the segment's bottom: h = 5 mm; W_C = 4 mm on f's side.
    EXPECT_DOUBLE_EQ(con.heightMm, 5);
    EXPECT_DOUBLE_EQ(con.x0Mm, -4);
    EXPECT_DOUBLE_EQ(con.x1Mm, 0);
    EXPECT_DOUBLE_EQ(con.widthMm, 4);
    EXPECT_GT(con.score, 0);
    for (int c = 92; c < 100; ++c) {
        EXPECT_EQ(l.front.at(c, 90), f);   // source just below h
        for (int r = 70; r < 90; ++r) EXPECT_EQ(l.front.at(c, r), t);  // connecting part, |D| rows
    }
    // Eroding part (eq. 5.6): full W_C where it meets the connecting part, narrowing upwards.
    auto targetWidth = [&](int r) {
        int n = 0;
        for (int c = 60; c < 100; ++c) n += l.front.at(c, r) == t ? 1 : 0;
        return n;
    };
    EXPECT_EQ(targetWidth(69), 8);
    int previous = 8;
    for (int r = 68; r >= 21; --r) {
        EXPECT_LE(targetWidth(r), previous) << r;
        previous = targetWidth(r);
    }
    EXPECT_LE(previous, 1);
    const int cp = connectionPatch(l, v);
    EXPECT_EQ(countFolds(l, layerPatch(l, f), cp, FoldKind::Mountain, 5 - 20), 1);
    EXPECT_EQ(countFolds(l, layerPatch(l, t), cp, FoldKind::Valley, 5 - 10), 1);
}

TEST(Reinforce, FloatingLayerGetsAStripThatReachesTheBackdrop)
{
    // staircaseCard-like: the A→B strip covers B's columns only, A is wider.
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -35, 35, 0, 15);
    const int bb = b.layer(10, -20, 20, 15, 30);
    b.connect(a, bb, 15, -20, 20);
    b.connect(bb, 0, 30, -20, 20);
    SheetLayout l = b.build();
    ASSERT_EQ(countFolds(l, 0, connectionPatch(l, 0), FoldKind::Valley, 15), 0);
    EXPECT_TRUE(reinforceLayer(l, bb, LayoutParams{}));
    const int c0 = connectionPatch(l, 0);
    ASSERT_GE(c0, 0);
    EXPECT_TRUE(l.connections[0].reinforcement);
    EXPECT_DOUBLE_EQ(l.connections[0].x0Mm, -35);
    EXPECT_DOUBLE_EQ(l.connections[0].x1Mm, 35);
    EXPECT_DOUBLE_EQ(l.connections[0].widthMm, 70);
    EXPECT_EQ(countFolds(l, 0, c0, FoldKind::Valley, 15), 2);                      // beside B, both sides
    EXPECT_EQ(countFolds(l, layerPatch(l, bb), c0, FoldKind::Valley, 5), 1);       // into B
    EXPECT_EQ(countFolds(l, layerPatch(l, a), c0, FoldKind::Mountain, -5), 1);     // from A, one fold
    // Nothing left to do: B now hangs from a strip pinned to A and the backdrop.
    const std::size_t before = l.connections.size();
    reinforceLayer(l, bb, LayoutParams{});
    EXPECT_EQ(l.connections.size(), before);
}

TEST(Reinforce, LayerWithoutABackConnectionGetsOneAtItsTop)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    SheetLayout l = b.build();
    ASSERT_TRUE(l.connections.empty());
    EXPECT_TRUE(reinforceLayer(l, a, LayoutParams{}));
    ASSERT_EQ(l.connections.size(), 1u);
    EXPECT_TRUE(l.connections[0].reinforcement);
    EXPECT_EQ(countFolds(l, 0, connectionPatch(l, 0), FoldKind::Valley, 30), 1);
    EXPECT_FALSE(reinforceLayer(l, a, LayoutParams{}));  // on the ground and tied back: nothing to add
}

TEST(Layout, DeterministicOnAFullSizeCard)
{
    // Ten layers on a 150 x 200 mm card at 5 px/mm (750 x 500 front view, 750 x 1000 sheet).
    LayoutBuilder b(CardSpec{150, 200, 5});
    for (int i = 0; i < 10; ++i) {
        const double x0 = -70 + 14 * i;
        b.layer(4 + 3 * (i % 4), x0, x0 + 12, 0, 20 + 7 * i);
    }
    const LayerSet set = layersOf(b);
    const auto t0 = std::chrono::steady_clock::now();
    const SheetLayout l1 = layoutCard(set, LayoutParams{});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const SheetLayout l2 = layoutCard(set, LayoutParams{});
    EXPECT_EQ(l1.sheet, l2.sheet);
    EXPECT_EQ(l1.connections.size(), l2.connections.size());
    EXPECT_GE(l1.connections.size(), 10u) << allNotes(l1);
    SheetLayout again = l1;
    const auto t1 = std::chrono::steady_clock::now();
    rebuildSheet(again);
    const double sheetMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    RecordProperty("layoutCardMs", std::to_string(ms));
    std::printf("layoutCard on 10 layers: %.1f ms, of which one rebuildSheet takes %.1f ms\n", ms, sheetMs);
}

TEST(GroundStrip, SlidingLayerStandsOnTheGroundAndIsRigid)
{
    SheetLayout l = test::slidingCard();
    ASSERT_FALSE(assessStability(l).rigid);
    const LabelMap before = l.front;
    const LayoutParams params;
    ASSERT_TRUE(addGroundStrip(l, 1, params));
    // The strip: only empty front pixels became layer 1, minConnection wide, from the layer to y = 0.
    int added = 0, x0 = l.front.width, x1 = -1;
    for (int y = 0; y < l.front.height; ++y)
        for (int x = 0; x < l.front.width; ++x) {
            if (l.front.at(x, y) == before.at(x, y)) continue;
            EXPECT_EQ(before.at(x, y), 0);
            EXPECT_EQ(l.front.at(x, y), 1);
            ++added;
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
        }
    const int widthPx = static_cast<int>(std::ceil(params.minConnectionMm * l.card.pxPerMm - 1e-9));
    EXPECT_EQ(x1 - x0 + 1, widthPx);
    EXPECT_EQ(added, widthPx * static_cast<int>(std::lround(10 * l.card.pxPerMm)));  // the layer starts 10 mm up
    EXPECT_EQ(l.front.at(x0, l.front.height - 1), 1) << "it reaches the ground row";
    bool groundFold = false;
    for (const Fold& f : l.folds)
        groundFold = groundFold || (l.patches[static_cast<std::size_t>(f.horizontalPatch)].kind == PatchKind::Ground
                                    && l.patches[static_cast<std::size_t>(f.verticalPatch)].layer == 1);
    EXPECT_TRUE(groundFold);
    const StabilityReport after = assessStability(l);
    EXPECT_TRUE(after.rigid) << after.layers.front().reason;
}

TEST(GroundStrip, NoEmptyColumnBelowMeansNoStrip)
{
    // The staircase's upper layer rests on the lower one everywhere: nothing empty to stand a strip in.
    SheetLayout l = test::staircaseCard();
    const LabelMap before = l.front;
    EXPECT_FALSE(addGroundStrip(l, 2, LayoutParams{}));
    EXPECT_EQ(l.front, before);
    EXPECT_TRUE(std::any_of(l.notes.begin(), l.notes.end(),
                            [](const std::string& n) { return n.find("supporting strip") != std::string::npos; }));
}

TEST(Layout, BreaksALayerCountsAgainAfterACommit)
{
    // breaksALayer keeps each layer's pieces until commit changes its pixels: after a commit that
    // cuts the block in two, an edit that takes one more pixel from it breaks nothing more.
    LayoutBuilder b(smallCard());
    const int block = b.layer(10, -20, 20, 0, 30);
    SheetLayout layout = b.build();
    const LayoutParams params;
    ld::Context ctx = ld::makeContext(layout, params);
    const auto column = [&](int c) {
        std::vector<ld::PixelEdit> edits;
        for (int r = 0; r < layout.front.height; ++r)
            if (layout.front.at(c, r) == block) edits.push_back({c, r, 0, block});
        return edits;
    };
    const std::vector<ld::PixelEdit> cut = column(100);  // x = 0: the block's middle column
    ASSERT_FALSE(cut.empty());
    EXPECT_TRUE(ld::breaksALayer(ctx, cut));  // counted once here: one piece
    ld::Candidate cand;
    cand.con.source = block;
    cand.edits = cut;
    ld::commit(ctx, cand);
    ASSERT_EQ(layout.front.at(100, 80), 0);
    const std::vector<ld::PixelEdit> corner{{61, 99, 0, block}};  // one pixel at the left half's corner
    ASSERT_EQ(layout.front.at(61, 99), block);
    EXPECT_FALSE(ld::breaksALayer(ctx, corner)) << "two pieces before and after";
    EXPECT_TRUE(ld::breaksALayer(ctx, column(80))) << "a third piece";
}
