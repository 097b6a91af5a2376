// Stability: the side-view hinge linkage on hand-made bars, and the per-layer report on hand-built
// cards whose answers GEOMETRY.md ("Stability is rigidity") gives.
#include "HandLayouts.h"
#include "stability/Stability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

using namespace origamic;
using namespace origamic::test;

namespace {

int patchOf(const SheetLayout& l, PatchKind kind, int layerOrConnection)
{
    for (const Patch& p : l.patches)
        if (p.kind == kind && (kind == PatchKind::Layer ? p.layer : p.connection) == layerOrConnection) return p.id;
    return -1;
}

std::vector<int> patchesOfKind(const SheetLayout& l, PatchKind kind)
{
    std::vector<int> out;
    for (const Patch& p : l.patches)
        if (p.kind == kind) out.push_back(p.id);
    return out;
}

const LayerStability& layerReport(const StabilityReport& r, int layer)
{
    const auto it = std::find_if(r.layers.begin(), r.layers.end(), [&](const LayerStability& l) { return l.layer == layer; });
    if (it == r.layers.end()) throw std::runtime_error("no report for layer " + std::to_string(layer));
    return *it;
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

} // namespace

// ---- analyseLinkage on hand-made bars: patches 0 and 1 are the held ones unless said otherwise.

TEST(Linkage, BarPinnedAtTwoFixedPointsIsRigid)
{
    const LinkageResult r = analyseLinkage(3, {0, 1}, {{2, 0, 0, 30}, {2, 1, 10, 0}});
    EXPECT_EQ(r.freePatches, 1);
    EXPECT_EQ(r.constraintRows, 4);
    EXPECT_EQ(r.rank, 3);
    EXPECT_EQ(r.degreesOfFreedom, 0);
    EXPECT_TRUE(r.rigid());
    EXPECT_TRUE(r.moving.empty());
    EXPECT_TRUE(r.modes.empty());
}

TEST(Linkage, BarPinnedAtOnePointTurnsAboutIt)
{
    const LinkageResult r = analyseLinkage(3, {0, 1}, {{2, 0, 5, 7}});
    EXPECT_EQ(r.degreesOfFreedom, 1);
    EXPECT_EQ(r.moving, std::vector<int>{2});
    ASSERT_EQ(r.modes.size(), 1u);
    const auto [dz, dy, dt] = r.modes[0][2];
    ASSERT_GT(std::abs(dt), 1e-6);
    // A turn about (5, 7) leaves that point still: u − ω·7 = 0 and w + ω·5 = 0.
    EXPECT_NEAR(dz, 7 * dt, 1e-9);
    EXPECT_NEAR(dy, -5 * dt, 1e-9);
    for (int p : {0, 1}) EXPECT_EQ(r.modes[0][static_cast<std::size_t>(p)], (std::array<double, 3>{0, 0, 0}));
}

TEST(Linkage, TwoFixedPinsAtOnePointStillLeaveTheTurn)
{
    // Different patch pairs, so both count; but their rows repeat each other and the rank says so.
    const LinkageResult r = analyseLinkage(3, {0, 1}, {{2, 0, 5, 5}, {2, 1, 5, 5}});
    EXPECT_EQ(r.constraintRows, 4);
    EXPECT_EQ(r.rank, 2);
    EXPECT_EQ(r.degreesOfFreedom, 1);
}

TEST(Linkage, ParallelogramFourBarHasOneDegreeOfFreedom)
{
    // Fixed link 0 from (0,0) to (10,0); cranks 1 and 2 up to the coupler 3 at height 10.
    const LinkageResult r = analyseLinkage(4, {0}, {{1, 0, 0, 0}, {2, 0, 10, 0}, {1, 3, 0, 10}, {2, 3, 10, 10}});
    EXPECT_EQ(r.freePatches, 3);
    EXPECT_EQ(r.constraintRows, 8);
    EXPECT_EQ(r.degreesOfFreedom, 1);
    EXPECT_EQ(r.moving, (std::vector<int>{1, 2, 3}));
    // The coupler translates without turning.
    ASSERT_EQ(r.modes.size(), 1u);
    EXPECT_NEAR(r.modes[0][3][2], 0, 1e-12);
}

TEST(Linkage, TriangleIsRigidAtAnyScale)
{
    for (double s : {1e-3, 1.0, 1e4}) {
        const LinkageResult r = analyseLinkage(3, {0}, {{1, 0, 0, 0}, {2, 0, 10 * s, 0}, {1, 2, 5 * s, 8 * s}});
        EXPECT_TRUE(r.rigid()) << "scale " << s;
        EXPECT_EQ(r.rank, 6);
    }
}

TEST(Linkage, StraightTwoBarChainFlexesToFirstOrder)
{
    // Collinear pins: finitely the bars cannot move, but the first-order test (GEOMETRY.md) sees a flex.
    const LinkageResult r = analyseLinkage(3, {0}, {{1, 0, 0, 0}, {1, 2, 5, 0}, {2, 0, 10, 0}});
    EXPECT_EQ(r.degreesOfFreedom, 1);
}

TEST(Linkage, DuplicateHingesCountOnce)
{
    const std::vector<Hinge> hinges{{2, 0, 5, 7}, {0, 2, 5, 7}, {2, 0, 5 + 1e-12, 7 - 1e-12}};
    EXPECT_EQ(distinctHinges(hinges).size(), 1u);
    const LinkageResult r = analyseLinkage(3, {0, 1}, hinges);
    EXPECT_EQ(r.constraintRows, 2);
    EXPECT_EQ(r.degreesOfFreedom, 1);
    // A point 1e-6 mm away is another hinge: the bar is then pinned at two points.
    EXPECT_EQ(distinctHinges({{2, 0, 5, 7}, {2, 0, 5, 7 + 1e-6}}).size(), 2u);
}

TEST(Linkage, PatchWithNoHingeHasThreeDegreesOfFreedom)
{
    const LinkageResult r = analyseLinkage(4, {0, 1}, {{2, 0, 0, 30}, {2, 1, 10, 0}});
    EXPECT_EQ(r.freePatches, 2);
    EXPECT_EQ(r.degreesOfFreedom, 3);
    EXPECT_EQ(r.moving, std::vector<int>{3});
    EXPECT_EQ(r.modes.size(), 3u);
}

TEST(Linkage, HingesBetweenHeldPatchesAddNoRows)
{
    const LinkageResult r = analyseLinkage(2, {0, 1}, {{0, 1, 0, 0}});
    EXPECT_EQ(r.freePatches, 0);
    EXPECT_EQ(r.constraintRows, 0);
    EXPECT_TRUE(r.rigid());
}

TEST(Linkage, RejectsPatchesOutOfRange)
{
    EXPECT_THROW(analyseLinkage(3, {0, 3}, {}), std::invalid_argument);
    EXPECT_THROW(analyseLinkage(3, {0}, {{1, 4, 0, 0}}), std::invalid_argument);
}

TEST(Linkage, FiftyPatchesAndTwoHundredHingesAreQuick)
{
    // A connected random linkage of the size of a busy card: every hinge is a distinct point.
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> patch(0, 49);
    std::uniform_real_distribution<double> mm(0, 100);
    std::vector<Hinge> hinges;
    for (int p = 2; p < 50; ++p) hinges.push_back({p, p - 1, mm(rng), mm(rng)});  // one chain through all
    while (hinges.size() < 200) {
        const int a = patch(rng), b = patch(rng);
        if (a != b) hinges.push_back({a, b, mm(rng), mm(rng)});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const LinkageResult r = analyseLinkage(50, {0, 1}, hinges);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.constraintRows, 400);
    EXPECT_TRUE(r.rigid());
    RecordProperty("milliseconds", std::to_string(ms));
    std::printf("analyseLinkage 50 patches / 200 hinges: %.3f ms\n", ms);
}

TEST(Linkage, LadderWithNoTriangleRunsTheFullSvd)
{
    // No two bars share two pins and no three form a triangle: nothing merges, the SVD sees it all.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> mm(0, 100);
    std::vector<Hinge> hinges;
    for (int p = 2; p < 50; ++p) {
        hinges.push_back({p, p - 1, mm(rng), mm(rng)});
        if (p > 3) hinges.push_back({p, p - 3, mm(rng), mm(rng)});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const LinkageResult r = analyseLinkage(50, {0, 1}, hinges);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.freePatches, 48);
    EXPECT_EQ(r.degreesOfFreedom, 0);  // 188 generic rows on 144 columns
    std::printf("analyseLinkage ladder of 48 bars / 94 hinges: %.3f ms\n", ms);
}

// ---- hingesOf and assessStability on hand-built cards.

TEST(Stability, HingesOfAreOnePerFoldAtDistanceAndHeight)
{
    const SheetLayout l = boxCard();
    const std::vector<Hinge> h = hingesOf(l);
    // The layer splits the central fold into two runs: one hinge between the held patches.
    EXPECT_EQ(l.folds.size(), 5u);
    EXPECT_EQ(h.size(), 4u);
    const int layer = patchOf(l, PatchKind::Layer, 1), con = patchOf(l, PatchKind::Connection, 0);
    auto has = [&](int a, int b, double z, double y) {
        return std::any_of(h.begin(), h.end(), [&](const Hinge& x) {
            return x.a == a && x.b == b && std::abs(x.z - z) < 1e-9 && std::abs(x.y - y) < 1e-9;
        });
    };
    EXPECT_TRUE(has(layer, 1, 10, 0));    // stands on the ground
    EXPECT_TRUE(has(layer, con, 10, 30)); // top of the layer
    EXPECT_TRUE(has(0, con, 0, 30));      // connection meets the backdrop
}

TEST(Stability, TwoLegsOnTheGroundAreOneHinge)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, -10, 0, 10);
    b.paint(a, 10, 20, 0, 10);
    b.paint(a, -20, 20, 10, 30);
    b.connect(a, 0, 30, -20, 20);
    const SheetLayout l = b.build();
    const int layer = patchOf(l, PatchKind::Layer, a);
    const auto groundFolds = std::count_if(l.folds.begin(), l.folds.end(), [&](const Fold& f) {
        return f.verticalPatch == layer && f.horizontalPatch == 1;
    });
    ASSERT_EQ(groundFolds, 2);
    EXPECT_EQ(hingesOf(l).size(), 4u);  // central, ground, top, backdrop
    EXPECT_TRUE(assessStability(l).rigid);
}

TEST(Stability, BoxCardIsRigidByRuleOne)
{
    const StabilityReport r = assessStability(boxCard());
    EXPECT_TRUE(r.rigid);
    EXPECT_TRUE(r.paperStable);
    EXPECT_EQ(r.linkage.degreesOfFreedom, 0);
    ASSERT_EQ(r.layers.size(), 1u);
    const LayerStability& a = r.layers[0];
    EXPECT_EQ(a.layer, 1);
    EXPECT_TRUE(a.rigid);
    EXPECT_EQ(a.paperRule, PaperRule::GroundAndBackdrop);
    EXPECT_FALSE(a.disagrees());
    EXPECT_TRUE(a.movingPatches.empty());
    EXPECT_EQ(a.reason, "rigid: stands on the ground and its connection reaches the backdrop");
}

TEST(Stability, StaircaseHasTwoDegreesOfFreedom)
{
    const SheetLayout l = staircaseCard();
    const StabilityReport r = assessStability(l);
    EXPECT_FALSE(r.rigid);
    EXPECT_FALSE(r.paperStable);
    EXPECT_EQ(r.linkage.degreesOfFreedom, 2);
    const std::vector<int> cons = patchesOfKind(l, PatchKind::Connection);
    ASSERT_EQ(cons.size(), 2u);
    ASSERT_EQ(r.layers.size(), 2u);
    for (const LayerStability& s : r.layers) {
        EXPECT_FALSE(s.rigid) << s.layer;
        EXPECT_EQ(s.paperRule, PaperRule::None) << s.layer;
        EXPECT_FALSE(s.disagrees()) << s.layer;
        EXPECT_TRUE(contains(s.movingPatches, patchOf(l, PatchKind::Layer, s.layer))) << s.layer;
        EXPECT_EQ(s.reason, "not rigid: 2 degrees of freedom in the chain ground → layer 1 → connection → layer 2 "
                            "→ connection → backdrop");
    }
    // Layer 1's connection goes to layer 2 only; layer 2 holds both, and every patch moves.
    EXPECT_TRUE(contains(layerReport(r, 1).movingPatches, cons[0]) || contains(layerReport(r, 1).movingPatches, cons[1]));
    for (int c : cons) EXPECT_TRUE(contains(layerReport(r, 2).movingPatches, c));
    EXPECT_EQ(r.linkage.moving.size(), 4u);
}

TEST(Stability, SupportedStaircaseIsRigidByRulesOneAndTwo)
{
    const StabilityReport r = assessStability(supportedStaircaseCard());
    EXPECT_TRUE(r.rigid);
    EXPECT_TRUE(r.paperStable);
    const LayerStability& a = layerReport(r, 1);
    const LayerStability& b = layerReport(r, 2);
    EXPECT_EQ(a.paperRule, PaperRule::GroundAndBackdrop);
    EXPECT_EQ(b.paperRule, PaperRule::GroundOrBackdropAndStable);
    EXPECT_TRUE(a.rigid);
    EXPECT_TRUE(b.rigid);
    EXPECT_FALSE(a.disagrees());
    EXPECT_FALSE(b.disagrees());
    EXPECT_EQ(b.reason, "rigid: its connection reaches the backdrop and it is connected to stable layer 1");
}

TEST(Stability, SlidingLayerTranslatesWithoutTurning)
{
    const SheetLayout l = slidingCard();
    const StabilityReport r = assessStability(l);
    EXPECT_FALSE(r.rigid);
    EXPECT_FALSE(r.paperStable);
    const int layer = patchOf(l, PatchKind::Layer, 1);
    ASSERT_EQ(r.linkage.degreesOfFreedom, 1);
    ASSERT_EQ(r.linkage.modes.size(), 1u);
    const auto [dz, dy, dt] = r.linkage.modes[0][static_cast<std::size_t>(layer)];
    EXPECT_GT(std::abs(dy), 1e-3);
    EXPECT_NEAR(dt, 0, 1e-9);
    EXPECT_NEAR(dz, 0, 1e-9);
    const LayerStability& a = layerReport(r, 1);
    EXPECT_FALSE(a.rigid);
    EXPECT_EQ(a.paperRule, PaperRule::None);  // reaches the backdrop only: no rule applies
    EXPECT_FALSE(a.disagrees());
    EXPECT_EQ(a.reason.rfind("slides up and down: held only by connections to vertical patches", 0), 0u) << a.reason;
    for (int c : patchesOfKind(l, PatchKind::Connection)) EXPECT_TRUE(contains(a.movingPatches, c));
}

TEST(Stability, RuleTwoAcceptsALayerThatSlides)
{
    // A box (layer 1, rigid by its own strip to the backdrop) and layer 2 floating above it, held by
    // one connection from the box's top and one to the backdrop: rule 2, but both connections stay
    // parallel and layer 2 slides.
    LayoutBuilder b(smallCard());
    const int a = b.layer(20, -40, 40, 0, 15);
    const int f = b.layer(10, -15, 15, 15, 30);
    b.connect(a, f, 15, -15, 15);
    b.connect(a, 0, 15, 15, 40);  // the rest of the box's top to the backdrop: no loose ground flap
    b.connect(a, 0, 15, -40, -15);
    b.connect(f, 0, 30, -15, 15);
    const SheetLayout l = b.build();
    ASSERT_EQ(patchesOfKind(l, PatchKind::Connection).size(), 4u);
    const StabilityReport r = assessStability(l);
    EXPECT_FALSE(r.rigid);
    EXPECT_TRUE(r.paperStable);
    const LayerStability& box = layerReport(r, a);
    const LayerStability& top = layerReport(r, f);
    EXPECT_TRUE(box.rigid);
    EXPECT_EQ(box.paperRule, PaperRule::GroundAndBackdrop);
    EXPECT_EQ(top.paperRule, PaperRule::GroundOrBackdropAndStable);
    EXPECT_FALSE(top.rigid);
    EXPECT_TRUE(top.disagrees());
    EXPECT_NE(top.reason.find("rule 2 calls it stable, but it slides up and down"), std::string::npos) << top.reason;
    EXPECT_EQ(r.linkage.degreesOfFreedom, 1);
}

TEST(Stability, RuleThreeAcceptsALayerHungBetweenTwoRigidOnes)
{
    // Two boxes, each rigid by its own strip to the backdrop, and layer 3 above them held only by a
    // connection from each box's top.
    LayoutBuilder b(smallCard());
    const int l1 = b.layer(30, -40, -10, 0, 20);
    const int l2 = b.layer(30, 10, 40, 0, 20);
    const int top = b.layer(10, -25, 25, 20, 35);
    b.connect(l1, 0, 20, -40, -25);
    b.connect(l1, top, 20, -25, -10);
    b.connect(l2, 0, 20, 25, 40);
    b.connect(l2, top, 20, 10, 25);
    const StabilityReport r = assessStability(b.build());
    EXPECT_TRUE(layerReport(r, l1).rigid);
    EXPECT_TRUE(layerReport(r, l2).rigid);
    const LayerStability& s = layerReport(r, top);
    EXPECT_EQ(s.paperRule, PaperRule::TwoStableLayers);
    EXPECT_FALSE(s.rigid);
    EXPECT_TRUE(s.disagrees());
    EXPECT_NE(s.reason.find("rule 3 calls it stable, but it slides"), std::string::npos) << s.reason;
}

TEST(Stability, PieceWithNoFoldFallsOut)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    b.paint(a, 30, 40, 10, 20);  // a second piece of the same layer, touching nothing
    b.connect(a, 0, 30, -20, 20);
    const SheetLayout l = b.build();
    ASSERT_EQ(patchesOfKind(l, PatchKind::Layer).size(), 2u);
    const StabilityReport r = assessStability(l);
    EXPECT_FALSE(r.rigid);
    EXPECT_EQ(r.linkage.degreesOfFreedom, 3);
    const LayerStability& s = layerReport(r, a);
    EXPECT_EQ(s.paperRule, PaperRule::GroundAndBackdrop);
    EXPECT_FALSE(s.rigid);
    EXPECT_TRUE(s.disagrees());
    EXPECT_EQ(s.movingPatches.size(), 1u);
    EXPECT_EQ(s.reason, "the thesis' rule 1 calls it stable, but it falls out: 1 of its 2 pieces has no fold holding it");
}

TEST(Stability, LayerWithNoFoldFallsOut)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 30);
    b.connect(a, 0, 30, -20, 20);
    const int loose = b.layer(10, 30, 40, 10, 20);
    const StabilityReport r = assessStability(b.build());
    EXPECT_TRUE(layerReport(r, a).rigid);
    const LayerStability& s = layerReport(r, loose);
    EXPECT_FALSE(s.rigid);
    EXPECT_FALSE(s.paperStable);
    EXPECT_FALSE(s.disagrees());
    EXPECT_EQ(s.reason, "falls out: no fold holds it");
    EXPECT_FALSE(r.rigid);
    EXPECT_FALSE(r.paperStable);
}

TEST(Stability, LayerHungFromTheBackdropByOneConnectionSwings)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 10, 30);
    b.connect(a, 0, 30, -20, 20);
    const StabilityReport r = assessStability(b.build());
    const LayerStability& s = layerReport(r, a);
    EXPECT_FALSE(s.rigid);
    EXPECT_EQ(r.linkage.degreesOfFreedom, 2);
    EXPECT_FALSE(s.disagrees());
    EXPECT_EQ(s.reason.rfind("slides up and down", 0), 0u) << s.reason;
}

TEST(Stability, StaircaseOnARigidLayerNamesTheChain)
{
    // Layer 2 stands on rigid layer 1 through a connection, layer 3 on layer 2, then the backdrop:
    // the top two form a chain of five bars and six pins between still patches: 15 − 12 = 3 freedoms.
    LayoutBuilder b(smallCard());
    const int a = b.layer(30, -40, 40, 0, 10);
    const int m = b.layer(20, -20, 20, 10, 20);
    const int t = b.layer(10, -20, 20, 20, 30);
    b.connect(a, m, 10, -20, 20);
    b.connect(a, 0, 10, 20, 40);
    b.connect(a, 0, 10, -40, -20);
    b.connect(m, t, 20, -20, 20);
    b.connect(t, 0, 30, -20, 20);
    const StabilityReport r = assessStability(b.build());
    EXPECT_TRUE(layerReport(r, a).rigid);
    const LayerStability& s = layerReport(r, m);
    EXPECT_FALSE(s.rigid);
    EXPECT_EQ(s.paperRule, PaperRule::None);
    EXPECT_EQ(s.reason, "not rigid: 3 degrees of freedom in the chain layer 1 → connection → layer 2 → connection → "
                        "layer 3 → connection → backdrop");
    EXPECT_EQ(r.linkage.degreesOfFreedom, 3);
    EXPECT_EQ(layerReport(r, t).paperRule, PaperRule::None);
}
