#pragma once
// Meshes and scenes with known answers, built in code: axis-aligned boxes, UV spheres with exact
// normals, and placements that leave card coordinates as written.

#include "common/Card.h"
#include "common/Geometry.h"
#include "mesh/Mesh.h"
#include "mesh/Placement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <vector>

namespace origamic::test {

/// Appends `b` to `a` (indices shifted).
inline void append(Mesh& a, const Mesh& b)
{
    const auto base = static_cast<std::uint32_t>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

/// A flat quad with normal `n`, its four corners counter-clockwise seen from the side `n` points to.
inline void addQuad(Mesh& m, const Vec3& n, std::initializer_list<Vec3> corners)
{
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const Vec3& c : corners) {
        m.positions.push_back(c);
        m.normals.push_back(n);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
}

/// An axis-aligned box, 4 vertices per face so every face has its exact flat normal.
/// Triangles are counter-clockwise seen from outside.
inline Mesh makeBox(const Vec3& lo, const Vec3& hi)
{
    Mesh m;
    m.name = "box";
    const auto face = [&](const Vec3& n, std::initializer_list<Vec3> corners) { addQuad(m, n, corners); };
    const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    face({0, 0, 1}, {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}});
    face({0, 0, -1}, {{x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}});
    face({1, 0, 0}, {{x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}});
    face({-1, 0, 0}, {{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}});
    face({0, 1, 0}, {{x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}});
    face({0, -1, 0}, {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}});
    return m;
}

/// A UV sphere whose vertex normals are the exact radial directions.
inline Mesh makeSphere(const Vec3& centre, double radius, int rings = 64, int segments = 128)
{
    Mesh m;
    m.name = "sphere";
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / rings;  // From +y (r = 0) to -y.
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2 * std::numbers::pi * s / segments;
            const Vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
            m.positions.push_back(centre + n * radius);
            m.normals.push_back(n);
        }
    }
    const auto id = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // Counter-clockwise seen from outside (phi grows from +x towards +z).
            if (r > 0) m.triangles.push_back({id(r, s), id(r, s + 1), id(r + 1, s)});
            if (r + 1 < rings) m.triangles.push_back({id(r, s + 1), id(r + 1, s + 1), id(r + 1, s)});
        }
    return m;
}

/// A placement under which modelToCard is the identity: scale 1, and an offset that undoes the
/// centring in x, the standing on the ground and the pushing against the backdrop.
inline Placement asWritten(const Mesh& mesh)
{
    Vec3 lo = mesh.positions.front(), hi = lo;
    for (const Vec3& p : mesh.positions) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    Placement p;
    p.scale = 1;
    p.offsetMm = {(lo.x + hi.x) / 2, lo.y, lo.z};
    return p;
}

/// A scene of one model given directly in card coordinates (mm).
inline Scene sceneInCardCoordinates(const Mesh& mesh)
{
    Scene scene;
    scene.models.push_back({mesh, asWritten(mesh)});
    return scene;
}

/// A card whose front view is `widthPx` x `heightPx` at `pxPerMm`.
inline CardSpec cardWithView(int widthPx, int heightPx, double pxPerMm = 1)
{
    CardSpec card;
    card.pxPerMm = pxPerMm;
    card.widthMm = widthPx / pxPerMm;
    card.heightMm = 2 * heightPx / pxPerMm;
    return card;
}

/// Card x, y (mm) of a pixel's centre; shorthand for tests.
inline Vec2 centreOf(const CardSpec& card, int col, int row) { return card.pixelToCard(col, row); }

} // namespace origamic::test
