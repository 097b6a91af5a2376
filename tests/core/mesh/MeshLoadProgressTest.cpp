// loadMesh with a LoadProgress: the fractions climb to 1 and the mesh is the one loadMesh(path) gives;
// a callback that says stop ends the load with LoadCancelled and is not asked again.

#include "MeshTestUtil.h"
#include "mesh/LoadProgress.h"

#include <algorithm>
#include <sstream>

using namespace origamic;
using origamic::test::TempDir;

namespace {

/// A wavy n × n grid of vertices: 2 (n − 1)² triangles, enough for the OFF reader to report many times.
std::string gridOff(int n)
{
    std::ostringstream s;
    s << "OFF\n" << n * n << ' ' << 2 * (n - 1) * (n - 1) << " 0\n";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) s << x << ' ' << y << ' ' << ((x * 7 + y * 3) % 5) * 0.1 << '\n';
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const int i = y * n + x;
            s << "3 " << i << ' ' << i + 1 << ' ' << i + n + 1 << '\n';
            s << "3 " << i << ' ' << i + n + 1 << ' ' << i + n << '\n';
        }
    return s.str();
}

std::string triangleStl()
{
    return "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "endloop\nendfacet\nendsolid t\n";
}

} // namespace

TEST(MeshLoadProgress, OffClimbsToOneAndGivesTheSameMesh)
{
    TempDir dir;
    const auto path = dir.write("grid.off", gridOff(200));
    std::vector<double> seen;
    const Mesh m = loadMesh(path, [&seen](double done) {
        seen.push_back(done);
        return true;
    });
    const Mesh plain = loadMesh(path);
    EXPECT_EQ(m.triangles, plain.triangles);
    EXPECT_EQ(m.triangles.size(), 2u * 199 * 199);
    ASSERT_GT(seen.size(), 10u);  // the reader and the mesh builder report as they go, not only at the ends
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GE(seen.front(), 0.0);
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    EXPECT_GT(std::count_if(seen.begin(), seen.end(), [](double d) { return d > 0.1 && d < 0.75; }), 2);
}

TEST(MeshLoadProgress, StopEndsTheLoadWithLoadCancelled)
{
    TempDir dir;
    const auto path = dir.write("grid.off", gridOff(200));
    int callsBefore = 0, callsAfter = 0;
    double stoppedAt = -1;
    EXPECT_THROW(loadMesh(path,
                          [&](double done) {
                              if (stoppedAt >= 0) ++callsAfter;
                              else ++callsBefore;
                              if (done < 0.3) return true;
                              stoppedAt = done;
                              return false;
                          }),
                 LoadCancelled);
    EXPECT_GE(stoppedAt, 0.3);
    EXPECT_LT(stoppedAt, 0.75);  // stopped while parsing, not after the whole load
    EXPECT_GT(callsBefore, 1);
    EXPECT_EQ(callsAfter, 0);
}

TEST(MeshLoadProgress, VtkReadersReportTheirEndsAndStop)
{
    TempDir dir;
    const auto path = dir.write("t.stl", triangleStl());
    std::vector<double> seen;
    const Mesh m = loadMesh(path, [&seen](double done) {
        seen.push_back(done);
        return true;
    });
    EXPECT_EQ(m.triangles.size(), 1u);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    // Told to stop once VTK has started (its share begins at 0.1): LoadCancelled, not a reader error.
    EXPECT_THROW(loadMesh(path, [](double done) { return done <= 0.1; }), LoadCancelled);
}

TEST(MeshLoadProgress, AFaultyFileStillThrowsInputError)
{
    TempDir dir;
    const auto path = dir.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
    EXPECT_THROW(loadMesh(path, [](double) { return true; }), InputError);
}
