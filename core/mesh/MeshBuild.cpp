// RawMesh -> Mesh: the one place that validates indices and coordinates, fans polygons into
// triangles and drops degenerate ones, so every reader reports faults the same way.

#include "common/Error.h"
#include "common/Plural.h"
#include "mesh/MeshReaders.h"

#include <cmath>
#include <limits>

namespace origamic::detail {

namespace {

std::string faceLocation(const RawMesh& raw, std::size_t face)
{
    if (face < raw.faceLine.size()) return "line " + std::to_string(raw.faceLine[face]);
    return "face " + std::to_string(face);
}

bool isFinite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

/// Zero area up to rounding: the cross product is negligible against the edge lengths.
bool zeroArea(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 e1 = b - a, e2 = c - a;
    const double area2 = length(cross(e1, e2));
    return !(area2 > 1e-14 * length(e1) * length(e2));
}

} // namespace

Mesh buildMesh(RawMesh raw, const std::string& file, const std::string& format, const ProgressSpan& progress)
{
    Mesh mesh;
    mesh.report.format = format;
    mesh.report.linesOrPointsSkipped = raw.linesOrPoints;
    mesh.report.degenerateSkipped = raw.degenerateDropped;
    mesh.report.polygonsRead = raw.degenerateDropped;

    const std::size_t nv = raw.positions.size();
    if (nv > std::numeric_limits<std::uint32_t>::max())
        throw InputError(file, "", "too many vertices (" + std::to_string(nv) + ")");
    for (std::size_t i = 0; i < nv; ++i) {
        if (isFinite(raw.positions[i])) continue;
        const std::string where = i < raw.vertexLine.size() ? "line " + std::to_string(raw.vertexLine[i])
                                                             : "vertex " + std::to_string(i);
        const Vec3& p = raw.positions[i];
        const bool nan = std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z);
        throw InputError(file, where,
                         "vertex " + std::to_string(i) + " has a " + (nan ? "NaN" : "infinite") + " coordinate");
    }

    mesh.triangles.reserve(raw.indices.size() / 3 + 1);
    // The faces take most of the time; the normals and the closed test share the last fifth.
    const ProgressSpan faces = progress.part(0, 0.8);
    for (std::size_t f = 0; f < raw.faceCount(); ++f) {
        if (f % 65536 == 0) faces.report(static_cast<double>(f) / static_cast<double>(raw.faceCount()));
        const std::size_t begin = raw.faceStart[f], end = raw.faceStart[f + 1];
        const std::size_t corners = end - begin;
        for (std::size_t k = begin; k < end; ++k) {
            const std::int64_t v = raw.indices[k];
            if (v < 0 || static_cast<std::uint64_t>(v) >= nv)
                throw InputError(file, faceLocation(raw, f),
                                 "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                     ", out of range (the file has " + counted(nv, "vertex", "vertices") + ")");
        }
        if (corners < 3) {
            ++mesh.report.linesOrPointsSkipped;  // a "face" with one or two corners is a point or a line
            continue;
        }
        ++mesh.report.polygonsRead;
        if (corners > 3) ++mesh.report.polygonsTriangulated;
        const auto i0 = static_cast<std::uint32_t>(raw.indices[begin]);
        for (std::size_t k = begin + 1; k + 1 < end; ++k) {
            const auto i1 = static_cast<std::uint32_t>(raw.indices[k]);
            const auto i2 = static_cast<std::uint32_t>(raw.indices[k + 1]);
            if (i0 == i1 || i1 == i2 || i0 == i2 ||
                zeroArea(raw.positions[i0], raw.positions[i1], raw.positions[i2])) {
                ++mesh.report.degenerateSkipped;
                continue;
            }
            mesh.triangles.push_back({i0, i1, i2});
        }
    }
    if (mesh.triangles.empty()) {
        std::string why = "no triangles";
        if (mesh.report.polygonsRead == 0 && mesh.report.linesOrPointsSkipped > 0)
            why += " (only " + counted(mesh.report.linesOrPointsSkipped, "line or point cell", "line or point cells") + ")";
        else if (mesh.report.degenerateSkipped > 0)
            why += mesh.report.degenerateSkipped == 1
                ? std::string(" (its one triangle is degenerate)")
                : " (all " + std::to_string(mesh.report.degenerateSkipped) + " triangles are degenerate)";
        else if (nv > 0)
            why += " (" + counted(nv, "vertex", "vertices") + " but no faces)";
        throw InputError(file, "", why);
    }
    mesh.positions = std::move(raw.positions);
    progress.report(0.8);
    mesh.computeNormals();
    progress.report(0.9);
    mesh.updateClosed();
    progress.report(1);
    return mesh;
}

} // namespace origamic::detail
