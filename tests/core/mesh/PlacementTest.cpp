// Axis parsing and the model-to-card transform: orientation, rotations, fit scale, grounding.

#include "common/Error.h"
#include "mesh/Placement.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace origamic;

namespace {

/// A box [0,w]x[0,h]x[0,d] in model units, shifted by `at`; only positions matter for placement.
Mesh box(double w, double h, double d, Vec3 at = {})
{
    Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back(at + Vec3{(i & 1) * w, ((i >> 1) & 1) * h, ((i >> 2) & 1) * d});
    return m;
}

std::array<Vec3, 2> placedBounds(const Mesh& m, const Mat4& t)
{
    Mesh out = m;
    for (Vec3& p : out.positions) p = t.transformPoint(p);
    return out.bounds();
}

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-9)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

double det3(const Mat4& m)
{
    return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
           m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

} // namespace

TEST(PlacementAxis, ParseAndName)
{
    EXPECT_EQ(parseAxis("+x"), Axis::PosX);
    EXPECT_EQ(parseAxis("-y"), Axis::NegY);
    EXPECT_EQ(parseAxis("z"), Axis::PosZ);
    EXPECT_EQ(parseAxis("-Z"), Axis::NegZ);
    EXPECT_EQ(parseAxis("+Y"), Axis::PosY);
    EXPECT_EQ(parseAxis("X"), Axis::PosX);
    EXPECT_FALSE(parseAxis(""));
    EXPECT_FALSE(parseAxis("w"));
    EXPECT_FALSE(parseAxis("+-x"));
    EXPECT_FALSE(parseAxis("xy"));
    for (Axis a : {Axis::PosX, Axis::NegX, Axis::PosY, Axis::NegY, Axis::PosZ, Axis::NegZ}) {
        EXPECT_EQ(parseAxis(axisName(a)), a);
        EXPECT_DOUBLE_EQ(length(axisVector(a)), 1.0);
    }
    EXPECT_EQ(axisVector(Axis::NegY), (Vec3{0, -1, 0}));
}

TEST(PlacementAxis, OrientationValidity)
{
    EXPECT_TRUE((Orientation{Axis::PosY, Axis::PosZ}).valid());
    EXPECT_TRUE((Orientation{Axis::PosZ, Axis::NegX}).valid());
    EXPECT_FALSE((Orientation{Axis::PosY, Axis::NegY}).valid());
    EXPECT_FALSE((Orientation{Axis::PosX, Axis::PosX}).valid());
}

TEST(PlacementTransform, DefaultOrientationIsIdentityRotation)
{
    Placement p;
    p.scale = 1;
    const Mat4 m = modelToCard(box(2, 3, 4), p, CardSpec{});
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(m(r, c), r == c ? 1.0 : 0.0);
    EXPECT_DOUBLE_EQ(m(3, 3), 1.0);
}

TEST(PlacementTransform, OrientationMapsAxes)
{
    Placement p;
    p.scale = 1;
    p.orientation = {Axis::PosZ, Axis::NegX};  // model +z is up, model -x faces the viewer
    const Mat4 m = modelToCard(box(1, 1, 1), p, CardSpec{});
    expectNear(m.transformVector({0, 0, 1}), {0, 1, 0});
    expectNear(m.transformVector({-1, 0, 0}), {0, 0, 1});
    expectNear(m.transformVector(cross(Vec3{0, 0, 1}, Vec3{-1, 0, 0})), {1, 0, 0});  // model right = up x front
    EXPECT_NEAR(det3(m), 1.0, 1e-12);
    // Every valid orientation is a proper rotation taking up to +y and front to +z.
    for (Axis up : {Axis::PosX, Axis::NegX, Axis::PosY, Axis::NegY, Axis::PosZ, Axis::NegZ})
        for (Axis front : {Axis::PosX, Axis::NegX, Axis::PosY, Axis::NegY, Axis::PosZ, Axis::NegZ}) {
            p.orientation = {up, front};
            if (!p.orientation.valid()) continue;
            const Mat4 r = modelToCard(box(1, 1, 1), p, CardSpec{});
            expectNear(r.transformVector(axisVector(up)), {0, 1, 0});
            expectNear(r.transformVector(axisVector(front)), {0, 0, 1});
            EXPECT_NEAR(det3(r), 1.0, 1e-12);
        }
}

TEST(PlacementTransform, StandsOnGroundCentredAgainstBackdrop)
{
    Placement p;
    p.scale = 2;
    const Mesh m = box(10, 20, 5, {3, -7, 100});
    const auto [lo, hi] = placedBounds(m, modelToCard(m, p, CardSpec{}));
    expectNear(lo, {-10, 0, 0});
    expectNear(hi, {10, 40, 10});
    p.offsetMm = {1, 2, 3};
    const auto [lo2, hi2] = placedBounds(m, modelToCard(m, p, CardSpec{}));
    expectNear(lo2, {-9, 2, 3});
    expectNear(hi2, {11, 42, 13});
}

TEST(PlacementTransform, FitScaleHonoursFitFraction)
{
    CardSpec card;  // 150 x 200: backdrop 150 wide, 100 high
    Placement p;
    p.fitFraction = 0.8;
    const Mesh tall = box(1, 10, 1);
    auto b = placedBounds(tall, modelToCard(tall, p, card));
    EXPECT_NEAR(b[1].y - b[0].y, 80, 1e-9);  // height limited: 0.8 * 100
    const Mesh wide = box(30, 1, 1);
    b = placedBounds(wide, modelToCard(wide, p, card));
    EXPECT_NEAR(b[1].x - b[0].x, 120, 1e-9);  // width limited: 0.8 * 150
    p.fitFraction = 0.5;
    b = placedBounds(wide, modelToCard(wide, p, card));
    EXPECT_NEAR(b[1].x - b[0].x, 75, 1e-9);
    const Mesh deep = box(1, 1, 50);
    p.fitFraction = 0.8;
    b = placedBounds(deep, modelToCard(deep, p, card));
    EXPECT_NEAR(b[1].z - b[0].z, 100, 1e-9);  // depth limited to the ground depth (= backdrop height)
    EXPECT_LE(b[1].y - b[0].y, 80 + 1e-9);
    p.fitFraction = 0;
    EXPECT_THROW(modelToCard(tall, p, card), ParameterError);
}

TEST(PlacementTransform, InvalidOrientationThrows)
{
    Placement p;
    p.orientation = {Axis::PosY, Axis::NegY};
    try {
        modelToCard(box(1, 1, 1), p, CardSpec{});
        FAIL() << "expected ParameterError";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.name(), "--orient");
    }
}

TEST(PlacementTransform, RotationAboutYMovesXToMinusZ)
{
    Placement p;
    p.scale = 1;
    p.rotationDeg = {0, 90, 0};
    const Mat4 m = modelToCard(box(1, 1, 1), p, CardSpec{});
    expectNear(m.transformVector({1, 0, 0}), {0, 0, -1}, 1e-12);
    p.rotationDeg = {90, 0, 0};  // about x: +y goes to +z
    expectNear(modelToCard(box(1, 1, 1), p, CardSpec{}).transformVector({0, 1, 0}), {0, 0, 1}, 1e-12);
    p.rotationDeg = {0, 0, 90};  // about z: +x goes to +y
    expectNear(modelToCard(box(1, 1, 1), p, CardSpec{}).transformVector({1, 0, 0}), {0, 1, 0}, 1e-12);
    p.rotationDeg = {90, 90, 0};  // x first, then y: +y -> +z -> +x
    expectNear(modelToCard(box(1, 1, 1), p, CardSpec{}).transformVector({0, 1, 0}), {1, 0, 0}, 1e-12);
}
