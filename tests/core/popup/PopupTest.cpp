// Kinematics of the opening card and the collision check, on hand-built layouts whose poses
// GEOMETRY.md gives, and on generated cards.
#include "popup/Popup.h"
#include "HandLayouts.h"
#include "TestPaths.h"
#include "common/Error.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

using namespace origamic;
using namespace origamic::test;

namespace {

constexpr double kTight = 1e-9;

double rad(double deg)
{
    return deg * std::numbers::pi / 180;
}

int patchOf(const SheetLayout& l, PatchKind kind, int layerOrConnection)
{
    for (const Patch& p : l.patches)
        if (p.kind == kind && (kind == PatchKind::Layer ? p.layer : p.connection) == layerOrConnection) return p.id;
    return -1;
}

/// Centres of every n-th pixel of a patch, in sheet mm.
std::vector<Vec2> samplePoints(const SheetLayout& l, int patch, int every = 7)
{
    std::vector<Vec2> out;
    int k = 0;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 0; c < l.sheet.width; ++c)
            if (l.sheet.at(c, r) == patch && k++ % every == 0)
                out.push_back({l.xOfColumnLeft(c) + 0.5 / l.card.pxPerMm, l.vOfRowTop(r) - 0.5 / l.card.pxPerMm});
    return out;
}

void expectNear(const Vec3& a, const Vec3& b, double tol, const std::string& what)
{
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

std::vector<SheetLayout> handLayouts()
{
    return {boxCard(), staircaseCard(), supportedStaircaseCard(), slidingCard()};
}

} // namespace

TEST(Pose, WorkingPoseIsTheLayoutsIntendedPositions)
{
    for (const SheetLayout& l : handLayouts()) {
        const CardPose pose = poseAt(l, 90);
        EXPECT_FALSE(pose.solvedLinkage);
        for (const Patch& p : l.patches)
            for (const Vec2& s : samplePoints(l, p.id)) {
                const Vec3 got = pose.pointOf(p.id, s.x, s.y);
                // GEOMETRY.md: vertical v = y − d at z = d; horizontal v = h − z at y = h.
                const Vec3 want = p.vertical() ? Vec3{s.x, s.y + p.distanceMm, p.distanceMm}
                                               : Vec3{s.x, p.heightMm, p.heightMm - s.y};
                expectNear(got, want, kTight, "patch " + std::to_string(p.id));
            }
    }
}

TEST(Pose, BoxAtFortyFiveDegrees)
{
    const SheetLayout l = boxCard();
    const int a = patchOf(l, PatchKind::Layer, 1), c = patchOf(l, PatchKind::Connection, 0);
    ASSERT_GE(a, 2);
    ASSERT_GE(c, 2);
    const CardPose pose = poseAt(l, 45);
    const double s = std::sin(rad(45)), co = std::cos(rad(45));
    // Layer at d = 10: its foot (v = −10) sits 10 mm out along the turned ground, it rises along u_b.
    expectNear(pose.pointOf(a, 3, -10), {3, 10 * co, 10 * s}, kTight, "layer foot");
    expectNear(pose.pointOf(a, 3, 20), {3, 30 + 10 * co, 10 * s}, kTight, "layer top");
    // Connection at h = 30: at its backdrop fold (v = 30) it is on the backdrop, 30 mm up.
    expectNear(pose.pointOf(c, -7, 30), {-7, 30, 0}, kTight, "connection at the backdrop");
    expectNear(pose.pointOf(c, -7, 20), {-7, 30 + 10 * co, 10 * s}, kTight, "connection at the layer");
    // Parallel to the backdrop and to the ground: the normals are theirs.
    expectNear(pose.patches[a].normal(), pose.patches[0].normal(), kTight, "layer normal");
    expectNear(pose.patches[c].normal(), pose.patches[1].normal(), kTight, "connection normal");
    // The ground turned by 45° about the central fold: its outward direction is (0, cos, sin).
    const Vec3 out = pose.pointOf(1, 0, -1) - pose.pointOf(1, 0, 0);
    expectNear(out, {0, co, s}, kTight, "ground direction");
    expectNear(pose.pointOf(0, 5, 40), {5, 40, 0}, kTight, "backdrop held");
}

TEST(Pose, ClosedCardLiesFlatInTheBackdropPlane)
{
    for (const SheetLayout& l : handLayouts()) {
        const CardPose pose = poseAt(l, 0);
        for (const Patch& p : l.patches)
            for (const Vec2& s : samplePoints(l, p.id)) {
                EXPECT_NEAR(pose.pointOf(p.id, s.x, s.y).z, 0, kTight) << "patch " << p.id;
                EXPECT_NEAR(std::abs(pose.patches[p.id].normal().z), 1, kTight) << "patch " << p.id;
            }
    }
}

TEST(Pose, FlatOpenCardIsTheSheet)
{
    const SheetLayout l = supportedStaircaseCard();
    const CardPose pose = poseAt(l, 180);
    for (const Patch& p : l.patches)
        for (const Vec2& s : samplePoints(l, p.id))
            expectNear(pose.pointOf(p.id, s.x, s.y), {s.x, s.y, 0}, kTight, "flat");
}

TEST(Pose, PanelsMeetTheirFoldsAtEveryAngle)
{
    for (const SheetLayout& l : handLayouts()) {
        ASSERT_GE(l.folds.size(), 3u);
        for (int deg = 0; deg <= 180; ++deg) {
            const CardPose pose = poseAt(l, deg);
            EXPECT_LT(pose.foldGapMm, kTight) << deg;
            for (const Fold& f : l.folds) {
                const auto v = pose.foldEnds(f, 0), h = pose.foldEnds(f, 1);
                for (int e = 0; e < 2; ++e)
                    EXPECT_LT(length(v[e] - h[e]), kTight) << "fold at v = " << f.vMm << ", " << deg << "°";
            }
        }
    }
}

TEST(Pose, TransformsAreRigidAndKeepX)
{
    const SheetLayout l = staircaseCard();
    for (double deg : {0.0, 17.5, 45.0, 90.0, 133.0, 180.0}) {
        const CardPose pose = poseAt(l, deg);
        for (const PatchPose& p : pose.patches) {
            const Vec3 ex = p.sheetToCard.transformVector({1, 0, 0}), ev = p.sheetToCard.transformVector({0, 1, 0});
            expectNear(ex, {1, 0, 0}, kTight, "x kept");
            EXPECT_NEAR(length(ev), 1, kTight);
            EXPECT_NEAR(dot(ex, ev), 0, kTight);
            expectNear(cross(ex, ev), p.normal(), kTight, "right-handed");
        }
    }
}

TEST(Pose, PositionsComeFromTheFolds)
{
    SheetLayout l = boxCard();
    const int a = patchOf(l, PatchKind::Layer, 1), c = patchOf(l, PatchKind::Connection, 0);
    const FoldPlacement right = placeFromFolds(l);
    EXPECT_NEAR(right.offsetMm[a], 10, kTight);
    EXPECT_NEAR(right.offsetMm[c], 30, kTight);
    EXPECT_TRUE(right.fromFolds[a]);
    EXPECT_LT(right.largestMismatchMm, kTight);
    // Stored numbers that disagree with the folds do not move the paper: the folds decide.
    l.patches[a].distanceMm = 99;
    l.patches[c].heightMm = -5;
    const CardPose pose = poseAt(l, 90);
    expectNear(pose.pointOf(a, 0, 0), {0, 10, 10}, kTight, "layer from its folds");
    expectNear(pose.pointOf(c, 0, 25), {0, 30, 5}, kTight, "connection from its folds");
}

TEST(Pose, RejectsAnglesOutsideTheRange)
{
    const SheetLayout l = boxCard();
    EXPECT_THROW(poseAt(l, -1), ParameterError);
    EXPECT_THROW(poseAt(l, 180.5), ParameterError);
    EXPECT_THROW(poseAt(l, std::nan("")), ParameterError);
    EXPECT_THROW(findCollision(l, {0, 90}), ParameterError);
    EXPECT_THROW(findCollision(l, {1, 90, 95}), ParameterError);
}

TEST(Collision, HandCardsOpenWithoutCrossing)
{
    for (const SheetLayout& l : handLayouts())
        EXPECT_FALSE(findCollision(l).has_value());
}

namespace {

/// A box whose layer's foot was drawn 18 mm too far down the sheet: the ground fold says d = 24,
/// the connection (h = 16, 6 mm deep) says d = 6. The loop cannot close as a parallelogram; the
/// hinge linkage closes by tilting the 34 mm layer back through the backdrop above the connection.
SheetLayout misfoldedBox()
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(6, -20, 20, 0, 16);
    b.connect(a, 0, 16, -20, 20);
    SheetLayout l = b.build();
    const int patch = patchOf(l, PatchKind::Layer, a);
    const double p = l.card.pxPerMm;
    for (int r = 0; r < l.sheet.height; ++r)
        for (int c = 0; c < l.sheet.width; ++c) {
            const double x = l.xOfColumnLeft(c) + 0.5 / p, v = l.vOfRowTop(r) - 0.5 / p;
            if (x > -20 && x < 20 && v > -24 && v < -6 && l.sheet.at(c, r) == 1) l.sheet.at(c, r) = patch;
        }
    for (Fold& f : l.folds)
        if (f.verticalPatch == patch && f.horizontalPatch == 1) f.vMm = -24;
    return l;
}

} // namespace

TEST(Pose, DisagreeingFoldsAreSolvedAsALinkage)
{
    const SheetLayout l = misfoldedBox();
    EXPECT_NEAR(placeFromFolds(l).largestMismatchMm, 18, kTight);
    const int a = patchOf(l, PatchKind::Layer, 1);
    // Side view: the layer (34 mm) and the connection (6 mm) join the ground pin 24 mm out and the
    // backdrop pin 16 mm up; the pins are sqrt(24² + 16² − 2·24·16·cos θ) apart, which reaches
    // 34 − 6 = 28 mm only from θ = acos(48 / 768) ≈ 86.4°: below it the folds cannot all hold.
    const double jamDeg = std::acos(48.0 / 768.0) * 180 / std::numbers::pi;
    for (double deg : {90.0, 88.0, 87.0}) {
        const CardPose pose = poseAt(l, deg);
        EXPECT_TRUE(pose.solvedLinkage);
        EXPECT_LT(pose.foldGapMm, 1e-9) << deg; // the hinges hold, the layer tilts instead
        for (const Fold& f : l.folds) {
            const auto v = pose.foldEnds(f, 0), h = pose.foldEnds(f, 1);
            for (int e = 0; e < 2; ++e)
                EXPECT_LT(length(v[e] - h[e]), 1e-9) << deg;
        }
        EXPECT_GT(std::abs(pose.patches[a].normal().y), 0.1) << deg; // no longer parallel to the backdrop
    }
    EXPECT_GT(poseAt(l, jamDeg - 10).foldGapMm, 0.1);
    // Where it cannot close the folds still move with the angle: the gap grows as the card shuts.
    EXPECT_GT(poseAt(l, 30).foldGapMm, poseAt(l, 60).foldGapMm);
}

TEST(Collision, DetectsALayerPushedThroughTheBackdrop)
{
    const SheetLayout l = misfoldedBox();
    // Where the linkage closes (above ≈ 86.4°) the tilted layer's top stands behind the backdrop.
    const auto hit = findCollision(l, {0.5, 90, 87});
    ASSERT_TRUE(hit.has_value());
    EXPECT_GE(hit->openingDeg, 87);
    EXPECT_LE(hit->openingDeg, 90);
    EXPECT_LT(hit->foldGapMm, 1e-9);
    const int a = patchOf(l, PatchKind::Layer, 1);
    EXPECT_EQ(hit->a, 0); // the backdrop
    EXPECT_EQ(hit->b, a);
    // Check the crossing independently: the two sheet points meet in the card, both lie inside
    // their patches, and the layer has material on both sides of the backdrop's plane there.
    const CardPose pose = poseAt(l, hit->openingDeg);
    const Vec3 onA = pose.pointOf(hit->a, hit->xMm, hit->vA), onB = pose.pointOf(hit->b, hit->xMm, hit->vB);
    EXPECT_LT(length(onA - onB), 1e-6);
    auto patchAt = [&](double x, double v) {
        const int c = static_cast<int>(std::floor((x + l.card.widthMm / 2) * l.card.pxPerMm));
        const int r = static_cast<int>(std::floor((l.card.heightMm / 2 - v) * l.card.pxPerMm));
        return l.sheet.at(c, r);
    };
    const double mm = 1.0;
    for (double dv : {-mm, mm}) {
        EXPECT_EQ(patchAt(hit->xMm, hit->vA + dv), hit->a);
        EXPECT_EQ(patchAt(hit->xMm, hit->vB + dv), hit->b);
    }
    const Vec3 n = pose.patches[hit->a].normal();
    const double below = dot(pose.pointOf(hit->b, hit->xMm, hit->vB - mm) - onA, n);
    const double above = dot(pose.pointOf(hit->b, hit->xMm, hit->vB + mm) - onA, n);
    EXPECT_LT(below * above, 0) << "the layer does not cross the backdrop's plane";
    // The whole range also finds a crossing, at the latest where the restricted search did.
    const auto anywhere = findCollision(l);
    ASSERT_TRUE(anywhere.has_value());
    EXPECT_LE(anywhere->openingDeg, hit->openingDeg + 0.01);
}

namespace {

struct Model {
    std::string name;
    std::filesystem::path path;
    Axis front = Axis::PosZ; ///< So the front view is the animal's side, as the e2e cards.
};

void PrintTo(const Model& m, std::ostream* os)
{
    *os << m.name;
}

class GeneratedCard : public ::testing::TestWithParam<Model> {
};

} // namespace

TEST_P(GeneratedCard, RigidCardOpensWithoutCrossingAndKeepsItsFolds)
{
    const Model& m = GetParam();
    ASSERT_TRUE(std::filesystem::exists(m.path)) << m.path;
    Scene scene;
    SceneModel model{loadMesh(m.path), {}};
    model.placement.orientation.front = m.front;
    scene.models.push_back(std::move(model));
    const CardResult card = generateCard(scene, PipelineParams{});
    ASSERT_TRUE(card.rigid()) << card.failure;
    const SheetLayout& l = card.layout;
    ASSERT_GE(l.patches.size(), 4u);
    EXPECT_LT(placeFromFolds(l).largestMismatchMm, kTight);
    for (double deg : {0.0, 45.0, 90.0, 180.0}) {
        const CardPose pose = poseAt(l, deg);
        EXPECT_FALSE(pose.solvedLinkage);
        EXPECT_LT(pose.foldGapMm, kTight) << deg;
    }
    const CardPose working = poseAt(l, 90);
    for (const Patch& p : l.patches) {
        const auto pts = samplePoints(l, p.id, 101);
        if (pts.empty()) continue;
        const Vec3 got = working.pointOf(p.id, pts.front().x, pts.front().y);
        EXPECT_NEAR(p.vertical() ? got.z : got.y, p.vertical() ? p.distanceMm : p.heightMm, kTight) << "patch " << p.id;
    }
    const auto hit = findCollision(l);
    EXPECT_FALSE(hit.has_value()) << "patches " << hit->a << " and " << hit->b << " cross at " << hit->openingDeg
                                  << "°";
}

INSTANTIATE_TEST_SUITE_P(E2eCards, GeneratedCard,
                         ::testing::Values(Model{"bunny", sampleModel()}, Model{"cow", cgalMesh("cow.off")},
                                           Model{"elephant", cgalMesh("elephant.off")},
                                           Model{"dino", cgalMesh("dino.off"), Axis::PosX},
                                           Model{"pig", cgalMesh("pig.off")}),
                         [](const auto& info) { return info.param.name; });
