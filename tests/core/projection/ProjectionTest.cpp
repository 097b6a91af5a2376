// The front-view rasterizer on scenes whose pixels we can count by hand.

#include "projection/Projection.h"

#include "SyntheticScenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace origamic {
namespace {

using test::cardWithView;
using test::makeBox;
using test::makeSphere;
using test::sceneInCardCoordinates;

int coveredCount(const ProjectionMaps& maps)
{
    int n = 0;
    for (auto c : maps.coverage.pixels) n += c;
    return n;
}

TEST(Projection, MapsHaveTheViewSize)
{
    const CardSpec card = cardWithView(120, 70, 2);
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeBox({-5, 5, 0}, {5, 20, 5})), card);
    EXPECT_EQ(maps.coverage.width, 120);
    EXPECT_EQ(maps.coverage.height, 70);
    EXPECT_EQ(maps.distanceMm.width, 120);
    EXPECT_EQ(maps.normals.height, 70);
    EXPECT_EQ(maps.modelIndex.width, 120);
}

TEST(Projection, PlacementAsWrittenIsTheIdentity)
{
    // The test scenes rely on modelToCard leaving card coordinates unchanged (scale 1, offset undoing
    // the centring, grounding and backdrop push).
    const Mesh box = makeBox({-7, 3, 2}, {11, 30, 9});
    const ProjectionMaps maps = project(sceneInCardCoordinates(box), cardWithView(100, 80));
    ASSERT_EQ(maps.modelToCard.size(), 1u);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(maps.modelToCard[0](r, c), r == c ? 1.0 : 0.0, 1e-9) << r << "," << c;
}

TEST(Projection, BoxCoversExactlyItsPixels)
{
    // 1 px/mm, view 100 x 80: pixel (c, r) has its centre at x = c - 49.5, y = 79.5 - r.
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeBox({-10, 20, 0}, {10, 40, 15})), card);
    for (int r = 0; r < 80; ++r)
        for (int c = 0; c < 100; ++c) {
            const bool inside = c >= 40 && c <= 59 && r >= 40 && r <= 59;
            ASSERT_EQ(maps.coverage.at(c, r), inside ? 1 : 0) << c << "," << r;
            if (inside) {
                EXPECT_FLOAT_EQ(maps.distanceMm.at(c, r), 15.0f);
                EXPECT_EQ(maps.modelIndex.at(c, r), 0);
                EXPECT_FLOAT_EQ(maps.normals.at(c, r)[2], 1.0f);
            } else {
                EXPECT_EQ(maps.modelIndex.at(c, r), -1);
                EXPECT_EQ(maps.distanceMm.at(c, r), 0.0f);
            }
        }
    EXPECT_EQ(coveredCount(maps), 400);
    EXPECT_FLOAT_EQ(maps.nearestMm, 15.0f);
    EXPECT_FLOAT_EQ(maps.farthestMm, 15.0f);
}

TEST(Projection, NearerBoxWins)
{
    const CardSpec card = cardWithView(100, 80);
    Scene scene;
    const Mesh back = makeBox({-20, 10, 0}, {10, 50, 10});
    const Mesh front = makeBox({0, 20, 0}, {30, 40, 25});
    scene.models.push_back({back, test::asWritten(back)});
    scene.models.push_back({front, test::asWritten(front)});
    const ProjectionMaps maps = project(scene, card);
    // Overlap x in [0, 10], y in [20, 40]: the front box (z = 25) is seen.
    const Vec2 overlap = card.cardToPixel(5.5, 30.5);
    EXPECT_FLOAT_EQ(maps.distanceMm.at(int(overlap.x), int(overlap.y)), 25.0f);
    EXPECT_EQ(maps.modelIndex.at(int(overlap.x), int(overlap.y)), 1);
    const Vec2 backOnly = card.cardToPixel(-10.5, 30.5);
    EXPECT_FLOAT_EQ(maps.distanceMm.at(int(backOnly.x), int(backOnly.y)), 10.0f);
    EXPECT_EQ(maps.modelIndex.at(int(backOnly.x), int(backOnly.y)), 0);
    EXPECT_FLOAT_EQ(maps.nearestMm, 25.0f);
    EXPECT_FLOAT_EQ(maps.farthestMm, 10.0f);
    // Union of the two rectangles: 30 x 40 + 20 x 20 (the front box's part right of x = 10).
    EXPECT_EQ(coveredCount(maps), 30 * 40 + 20 * 20);
}

TEST(Projection, SphereNormalsAndDepthMatchTheAnalyticSphere)
{
    const CardSpec card = cardWithView(200, 160, 2);  // 100 x 80 mm.
    const Vec3 c{0, 40, 30};
    const double R = 30;
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeSphere(c, R)), card);
    int checked = 0;
    for (int row = 0; row < maps.coverage.height; ++row)
        for (int col = 0; col < maps.coverage.width; ++col) {
            const Vec2 p = card.pixelToCard(col, row);
            const double dx = (p.x - c.x) / R, dy = (p.y - c.y) / R, rr = dx * dx + dy * dy;
            if (rr > 1.02) {
                ASSERT_EQ(maps.coverage.at(col, row), 0) << col << "," << row;
                continue;
            }
            if (rr > 0.98) continue;  // The polygonal rim.
            ASSERT_EQ(maps.coverage.at(col, row), 1) << col << "," << row;
            if (rr > 0.8) continue;  // Normals near the rim vary too fast for a tight bound.
            const double nz = std::sqrt(1 - rr);
            const auto& n = maps.normals.at(col, row);
            EXPECT_NEAR(n[0], dx, 5e-3);
            EXPECT_NEAR(n[1], dy, 5e-3);
            EXPECT_NEAR(n[2], nz, 5e-3);
            EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
            EXPECT_NEAR(maps.distanceMm.at(col, row), c.z + R * nz, 0.05);
            ++checked;
        }
    EXPECT_GT(checked, 3000);
    const Vec2 centre = card.cardToPixel(c.x + 0.25, c.y + 0.25);
    const auto& n = maps.normals.at(int(std::lround(centre.x)), int(std::lround(centre.y)));
    EXPECT_NEAR(n[2], 1.0, 1e-3);
    EXPECT_NEAR(maps.nearestMm, c.z + R, 0.05);
}

TEST(Projection, EmptySceneGivesEmptyMaps)
{
    const ProjectionMaps maps = project(Scene{}, cardWithView(64, 32));
    EXPECT_EQ(coveredCount(maps), 0);
    EXPECT_TRUE(maps.modelToCard.empty());
    EXPECT_EQ(maps.nearestMm, 0.0f);
    EXPECT_EQ(maps.farthestMm, 0.0f);
    for (auto i : maps.modelIndex.pixels) ASSERT_EQ(i, -1);
}

TEST(Projection, ModelOutsideTheViewLeavesItEmpty)
{
    const ProjectionMaps maps = project(sceneInCardCoordinates(makeBox({200, 100, 0}, {240, 120, 5})),
                                        cardWithView(100, 80));
    EXPECT_EQ(coveredCount(maps), 0);
}

// A quad split along a diagonal that runs exactly through pixel centres: the top-left rule must
// give every pixel on it to exactly one triangle, so there is no hole along the diagonal.
TEST(Projection, SharedEdgesAreWatertight)
{
    const CardSpec card = cardWithView(100, 80);
    Mesh quad;
    // Corners at whole millimetres shifted by half a pixel so the outline also passes through centres.
    const double x0 = -9.5, x1 = 10.5, y0 = 20.5, y1 = 40.5;
    quad.positions = {{x0, y0, 5}, {x1, y0, 5}, {x1, y1, 5}, {x0, y1, 5}};
    quad.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    const ProjectionMaps maps = project(sceneInCardCoordinates(quad), card);
    // The diagonal (x0, y0)-(x1, y1) passes through the centres of pixels (50 + i, 59 - i)... every
    // one of them must be covered.
    for (int i = 0; i <= 20; ++i) {
        const Vec2 p = card.cardToPixel(x0 + i, y0 + i);
        const int col = int(std::lround(p.x)), row = int(std::lround(p.y));
        if (i > 0 && i < 20) {
            EXPECT_EQ(maps.coverage.at(col, row), 1) << "diagonal pixel " << i;
        }
    }
    // A 20 x 20 mm square whose outline runs through centres: the top-left rule keeps the top and
    // left rows and drops the bottom and right ones, so exactly 20 x 20 pixels.
    EXPECT_EQ(coveredCount(maps), 400);

    // A fan of slivers around an interior point covers the same disc area as one polygon: no holes.
    Mesh fan;
    const int n = 37;
    fan.positions.push_back({0.123, 40.377, 5});
    for (int k = 0; k < n; ++k) {
        const double a = 2 * 3.141592653589793 * k / n;
        fan.positions.push_back({0.123 + 25.7 * std::cos(a), 40.377 + 25.7 * std::sin(a), 5});
    }
    fan.normals.assign(fan.positions.size(), {0, 0, 1});
    for (int k = 0; k < n; ++k)
        fan.triangles.push_back({0, static_cast<std::uint32_t>(1 + k), static_cast<std::uint32_t>(1 + (k + 1) % n)});
    const ProjectionMaps fanMaps = project(sceneInCardCoordinates(fan), card);
    const Vec2 centre{0.123, 40.377};
    for (int row = 0; row < 80; ++row)
        for (int col = 0; col < 100; ++col) {
            const Vec2 p = card.pixelToCard(col, row);
            const double r = std::hypot(p.x - centre.x, p.y - centre.y);
            if (r < 25.7 * std::cos(3.141592653589793 / n) - 0.01) {
                ASSERT_EQ(fanMaps.coverage.at(col, row), 1) << col << "," << row;
            }
            if (r > 25.71) {
                ASSERT_EQ(fanMaps.coverage.at(col, row), 0) << col << "," << row;
            }
        }
}

TEST(Projection, BackFacesOfOpenMeshesFaceTheViewer)
{
    // A single quad wound clockwise seen from the viewer (its outside faces the backdrop).
    Mesh quad;
    quad.positions = {{-10, 10, 5}, {-10, 30, 5}, {10, 30, 5}, {10, 10, 5}};
    quad.normals.assign(4, {0, 0, -1});
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(quad), card);
    EXPECT_EQ(coveredCount(maps), 400);
    const Vec2 p = card.cardToPixel(0.5, 20.5);
    EXPECT_FLOAT_EQ(maps.normals.at(int(p.x), int(p.y))[2], 1.0f);
}

TEST(Projection, MeshWithoutNormalsUsesFaceNormals)
{
    Mesh box = makeBox({-10, 20, 0}, {10, 40, 15});
    box.normals.clear();
    const CardSpec card = cardWithView(100, 80);
    const ProjectionMaps maps = project(sceneInCardCoordinates(box), card);
    EXPECT_EQ(coveredCount(maps), 400);
    EXPECT_FLOAT_EQ(maps.normals.at(50, 50)[2], 1.0f);
}

TEST(Projection, IsDeterministic)
{
    const CardSpec card = cardWithView(160, 120, 2);
    const Scene scene = sceneInCardCoordinates(makeSphere({3, 30, 20}, 25, 40, 80));
    const ProjectionMaps a = project(scene, card), b = project(scene, card);
    EXPECT_EQ(a.coverage, b.coverage);
    EXPECT_EQ(a.distanceMm, b.distanceMm);
    EXPECT_EQ(a.normals, b.normals);
}

} // namespace
} // namespace origamic
