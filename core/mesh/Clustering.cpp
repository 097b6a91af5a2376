#include "mesh/Clustering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace origamic {

namespace {

constexpr int kMaxCells = 1 << 20;  // cells per axis: three of them pack into one 64-bit key

struct Grid {
    Vec3 lo;
    double cell = 1;
    int cells = 1;

    std::uint64_t key(const Vec3& p) const
    {
        const auto index = [this](double v, double from) {
            return static_cast<std::uint64_t>(std::clamp(static_cast<int>((v - from) / cell), 0, cells - 1));
        };
        return index(p.x, lo.x) << 42 | index(p.y, lo.y) << 21 | index(p.z, lo.z);
    }
};

/// Cluster of each vertex, numbered from 0 in key order; returns how many clusters there are.
std::size_t clusterOf(const Mesh& mesh, const Grid& grid, std::vector<std::uint32_t>& cluster)
{
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(mesh.positions.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) keyed[i] = {grid.key(mesh.positions[i]), static_cast<std::uint32_t>(i)};
    std::sort(keyed.begin(), keyed.end());
    cluster.resize(keyed.size());
    std::size_t count = 0;
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        if (i > 0 && keyed[i].first != keyed[i - 1].first) ++count;
        cluster[keyed[i].second] = static_cast<std::uint32_t>(count);
    }
    return keyed.empty() ? 0 : count + 1;
}

/// The triangles that keep three distinct clusters, each once, its smallest corner first so a repeat sorts beside it.
std::vector<std::array<std::uint32_t, 3>> clusteredTriangles(const Mesh& mesh, const std::vector<std::uint32_t>& cluster)
{
    std::vector<std::array<std::uint32_t, 3>> out;
    out.reserve(mesh.triangles.size() / 4);
    for (const auto& t : mesh.triangles) {
        std::array<std::uint32_t, 3> c{cluster[t[0]], cluster[t[1]], cluster[t[2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // same turn, so the same face
        out.push_back(c);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

} // namespace

Mesh clusterVertices(const Mesh& mesh, std::size_t maxTriangles)
{
    if (mesh.triangles.size() <= maxTriangles || mesh.positions.empty()) return mesh;
    const auto [lo, hi] = mesh.bounds();
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    if (!(extent > 0) || !std::isfinite(extent)) return mesh;

    Grid grid{lo, extent, 1};
    const auto withCells = [&](int cells) {
        grid.cells = std::clamp(cells, 1, kMaxCells);
        grid.cell = extent / grid.cells * (1 + 1e-9);  // the far corner falls inside the last cell
    };
    std::vector<std::uint32_t> cluster;
    std::size_t count = 0;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    // A surface's occupied cells grow with the square of the grid's resolution, and its triangles are
    // about twice its vertices: guess from a trial grid, then coarsen until the count fits.
    withCells(256);
    const std::size_t trial = clusterOf(mesh, grid, cluster);
    double cells = 256 * std::sqrt(0.5 * static_cast<double>(maxTriangles) / static_cast<double>(std::max<std::size_t>(trial, 1)));
    for (int attempt = 0; attempt < 8; ++attempt) {
        withCells(static_cast<int>(cells));
        count = clusterOf(mesh, grid, cluster);
        triangles = clusteredTriangles(mesh, cluster);
        if (triangles.size() <= maxTriangles || grid.cells == 1) break;
        cells = grid.cells * 0.95 * std::sqrt(static_cast<double>(maxTriangles) / static_cast<double>(triangles.size()));
    }

    Mesh out;
    out.name = mesh.name;
    out.report = mesh.report;
    out.positions.assign(count, Vec3{});
    out.normals.assign(count, Vec3{});
    std::vector<std::uint32_t> members(count, 0);
    const bool hasNormals = mesh.normals.size() == mesh.positions.size();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const std::uint32_t c = cluster[i];
        out.positions[c] = out.positions[c] + mesh.positions[i];
        if (hasNormals) out.normals[c] = out.normals[c] + mesh.normals[i];
        ++members[c];
    }
    for (std::size_t c = 0; c < count; ++c) out.positions[c] = out.positions[c] * (1.0 / members[c]);
    out.triangles = std::move(triangles);
    if (!hasNormals) {
        out.computeNormals();
    } else {
        for (Vec3& n : out.normals) {
            const double l = length(n);
            n = l > 0 ? n * (1.0 / l) : Vec3{0, 0, 1};  // opposite normals cancelled: any unit one, as computeNormals does
        }
    }
    out.updateClosed();
    return out;
}

} // namespace origamic
