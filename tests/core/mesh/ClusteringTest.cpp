// Vertex clustering for drawing: under the cap the mesh is kept as it is; over it, the triangles fit
// the cap, the surface stays where it was within a grid cell, and the normals still face outwards.

#include "mesh/Clustering.h"

#include "SyntheticScenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace origamic;

TEST(Clustering, AMeshUnderTheCapIsKeptAsItIs)
{
    const Mesh sphere = test::makeSphere({0, 0, 0}, 1, 16, 32);
    const Mesh same = clusterVertices(sphere, sphere.triangles.size());
    EXPECT_EQ(same.triangles, sphere.triangles);
    EXPECT_EQ(same.positions.size(), sphere.positions.size());
}

TEST(Clustering, AFineSphereFitsTheCapAndKeepsItsShape)
{
    const Vec3 centre{3, -2, 5};
    const Mesh sphere = test::makeSphere(centre, 2, 300, 600);  // 359,400 triangles
    constexpr std::size_t cap = 20000;
    const Mesh light = clusterVertices(sphere, cap);
    ASSERT_LE(light.triangles.size(), cap);
    // Not coarser than it needs to be: the cap is the aim, not a bound far above the result.
    EXPECT_GE(light.triangles.size(), cap / 3);
    ASSERT_EQ(light.normals.size(), light.positions.size());

    // Each vertex is a mean of vertices of one cell: within a cell of the sphere, and the cell is small.
    const double cellBound = 4.0 * std::sqrt(3.0) * 4 / std::sqrt(double(light.positions.size()));
    for (std::size_t i = 0; i < light.positions.size(); ++i) {
        const Vec3 out = light.positions[i] - centre;
        EXPECT_NEAR(length(out), 2.0, cellBound) << "vertex " << i;
        EXPECT_NEAR(length(light.normals[i]), 1.0, 1e-9);
        EXPECT_GT(dot(light.normals[i], normalized(out)), 0.95) << "vertex " << i;
    }
    // Triangles keep their turn: each one's face normal points out of the sphere, and none repeats.
    std::set<std::array<std::uint32_t, 3>> seen;
    for (const auto& t : light.triangles) {
        const Vec3 a = light.positions[t[0]], b = light.positions[t[1]], c = light.positions[t[2]];
        EXPECT_NE(t[0], t[1]);
        EXPECT_NE(t[1], t[2]);
        EXPECT_NE(t[0], t[2]);
        EXPECT_GE(dot(cross(b - a, c - a), (a + b + c) * (1.0 / 3) - centre), 0.0);
        EXPECT_TRUE(seen.insert(t).second);
    }
    // The bounds stay within a cell of the sphere's.
    const auto [lo, hi] = light.bounds();
    EXPECT_NEAR(hi.x - lo.x, 4.0, 2 * cellBound);
    EXPECT_NEAR(hi.y - lo.y, 4.0, 2 * cellBound);
}
