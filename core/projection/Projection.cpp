// Orthographic CPU rasterizer for the front view (thesis §4.1: "orthogonal projection of the input
// model"). Two passes: a z-buffer pass that only records the winning triangle per pixel, then a
// resolve pass that interpolates the normal once per visible pixel.

#include "projection/Projection.h"

#include "common/Memory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace origamic {
namespace {

// 8 bits of sub-pixel precision: exact integer edge functions make shared edges watertight.
constexpr int kSubBits = 8;
constexpr std::int64_t kSub = std::int64_t{1} << kSubBits;
// Beyond this many pixels from the view, int64 edge products could overflow; such triangles are skipped.
constexpr double kMaxAbsPx = double(1 << 21);

struct ScreenVertex {
    std::int64_t x = 0, y = 0;  ///< Fixed-point pixel coordinates (pixel centres at integers).
    double z = 0;               ///< Card z, mm in front of the backdrop.
    bool valid = false;
};

inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }

// Top-left rule in a y-down raster with the interior on the positive side: the top edge runs
// right (dy == 0, dx > 0), left edges run up (dy < 0). The reverse direction is never top-left,
// so of two triangles sharing an edge exactly one owns the pixels on it.
inline bool isTopLeft(const ScreenVertex& a, const ScreenVertex& b)
{
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    return dy < 0 || (dy == 0 && dx > 0);
}

// Edge function of a->b at p: positive on the interior side for the orientation we rasterize.
inline std::int64_t edge(const ScreenVertex& a, const ScreenVertex& b, std::int64_t px, std::int64_t py)
{
    return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Normal matrix = cofactor matrix of the linear part (inverse transpose up to a positive factor
// times sign(det)), so normals stay perpendicular to surfaces even under non-uniform scale.
std::array<double, 9> normalMatrix(const Mat4& m, double& det)
{
    const double a = m(0, 0), b = m(0, 1), c = m(0, 2);
    const double d = m(1, 0), e = m(1, 1), f = m(1, 2);
    const double g = m(2, 0), h = m(2, 1), i = m(2, 2);
    std::array<double, 9> cof{e * i - f * h, -(d * i - f * g), d * h - e * g,
                              -(b * i - c * h), a * i - c * g, -(a * h - b * g),
                              b * f - c * e, -(a * f - c * d), a * e - b * d};
    det = a * cof[0] + b * cof[1] + c * cof[2];
    const double s = det < 0 ? -1.0 : 1.0;
    for (double& v : cof) v *= s;
    return cof;
}

inline Vec3 apply3(const std::array<double, 9>& n, const Vec3& v)
{
    return {n[0] * v.x + n[1] * v.y + n[2] * v.z, n[3] * v.x + n[4] * v.y + n[5] * v.z,
            n[6] * v.x + n[7] * v.y + n[8] * v.z};
}

} // namespace

ProjectionMaps project(const Scene& scene, const CardSpec& card)
{
    retainLargeAllocations();
    const int W = card.viewWidthPx(), H = card.viewHeightPx();
    ProjectionMaps maps;
    maps.card = card;
    maps.coverage = Mask(W, H, 0);
    // The distance map doubles as the z-buffer; pixels left at -inf are reset to 0 at the end.
    constexpr float kEmpty = -std::numeric_limits<float>::infinity();
    maps.distanceMm = FloatMap(W, H, kEmpty);
    maps.normals = Raster<std::array<float, 3>>(W, H, {0.0f, 0.0f, 0.0f});
    maps.modelIndex = Raster<std::int16_t>(W, H, -1);
    if (W <= 0 || H <= 0) return maps;
    if (scene.models.size() > std::size_t(std::numeric_limits<std::int16_t>::max()))
        throw std::invalid_argument("project: at most 32767 models fit the 16-bit model index");

    const std::size_t pixelCount = static_cast<std::size_t>(W) * H;
    float* zbuf = maps.distanceMm.data();
    std::int16_t* ownerModel = maps.modelIndex.data();
    // The winning triangle per pixel; read only where a triangle won, so left uninitialised.
    const std::unique_ptr<std::uint32_t[]> owner(new std::uint32_t[pixelCount]);

    // Per model: screen-space vertices (kept for the resolve pass).
    std::vector<std::vector<ScreenVertex>> screen(scene.models.size());
    std::vector<std::vector<Vec3>> cardPositions(scene.models.size());

    for (std::size_t mi = 0; mi < scene.models.size(); ++mi) {
        const Mesh& mesh = *scene.models[mi].mesh;
        const Mat4 m = modelToCard(mesh, scene.models[mi].placement, card);
        maps.modelToCard.push_back(m);

        auto& sv = screen[mi];
        auto& cp = cardPositions[mi];
        sv.resize(mesh.positions.size());
        cp.resize(mesh.positions.size());
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const Vec3 p = m.transformPoint(mesh.positions[v]);
            cp[v] = p;
            const Vec2 px = card.cardToPixel(p.x, p.y);
            ScreenVertex s;
            s.valid = std::isfinite(px.x) && std::isfinite(px.y) && std::isfinite(p.z) &&
                      std::abs(px.x) < kMaxAbsPx && std::abs(px.y) < kMaxAbsPx;
            if (s.valid) {
                s.x = std::llround(px.x * double(kSub));
                s.y = std::llround(px.y * double(kSub));
                s.z = p.z;
            }
            sv[v] = s;
        }

        // A mirroring placement reverses the winding, so the front faces' normals point away.
        const bool mirrored = m.m[0] * (m.m[5] * m.m[10] - m.m[6] * m.m[9]) - m.m[1] * (m.m[4] * m.m[10] - m.m[6] * m.m[8])
                + m.m[2] * (m.m[4] * m.m[9] - m.m[5] * m.m[8])
            < 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& tri = mesh.triangles[t];
            if (tri[0] >= sv.size() || tri[1] >= sv.size() || tri[2] >= sv.size()) continue;
            ScreenVertex a = sv[tri[0]], b = sv[tri[1]], c = sv[tri[2]];
            if (!a.valid || !b.valid || !c.valid) continue;
            std::int64_t area = edge(a, b, c.x, c.y);
            if (area == 0) continue;
            if (mesh.closedOutward) {
                // A closed surface hides its back faces behind its front ones: skip them (half the work).
                const Vec3& p0 = cp[tri[0]];
                const Vec3 n = cross(cp[tri[1]] - p0, cp[tri[2]] - p0);
                if (mirrored ? n.z >= 0 : n.z <= 0) continue;
            }
            if (area < 0) {  // Rasterize both windings (open meshes show their back faces).
                std::swap(b, c);
                area = -area;
            }
            // Bounding box in whole pixels, clipped to the view; triangles outside are skipped.
            const std::int64_t minX = std::max<std::int64_t>(0, ceilDiv(std::min({a.x, b.x, c.x}), kSub));
            const std::int64_t maxX = std::min<std::int64_t>(W - 1, floorDiv(std::max({a.x, b.x, c.x}), kSub));
            const std::int64_t minY = std::max<std::int64_t>(0, ceilDiv(std::min({a.y, b.y, c.y}), kSub));
            const std::int64_t maxY = std::min<std::int64_t>(H - 1, floorDiv(std::max({a.y, b.y, c.y}), kSub));
            if (minX > maxX || minY > maxY) continue;

            // w0 is the weight of a (edge b->c), w1 of b (edge c->a), w2 of c (edge a->b).
            const std::int64_t bias0 = isTopLeft(b, c) ? 0 : -1;
            const std::int64_t bias1 = isTopLeft(c, a) ? 0 : -1;
            const std::int64_t bias2 = isTopLeft(a, b) ? 0 : -1;
            const std::int64_t sx = minX * kSub, sy = minY * kSub;
            std::int64_t row0 = edge(b, c, sx, sy) + bias0;
            std::int64_t row1 = edge(c, a, sx, sy) + bias1;
            std::int64_t row2 = edge(a, b, sx, sy) + bias2;
            // Stepping one pixel in x or y changes each edge function by a constant.
            const std::int64_t dx0 = -(c.y - b.y) * kSub, dy0 = (c.x - b.x) * kSub;
            const std::int64_t dx1 = -(a.y - c.y) * kSub, dy1 = (a.x - c.x) * kSub;
            const std::int64_t dx2 = -(b.y - a.y) * kSub, dy2 = (b.x - a.x) * kSub;

            // z as a plane over the pixel grid: z = a.z + (w1 (b.z-a.z) + w2 (c.z-a.z)) / area.
            const double inv = 1.0 / double(area);
            const double zb = b.z - a.z, zc = c.z - a.z;
            const double dzdx = (double(dx1) * zb + double(dx2) * zc) * inv;
            const double dzdy = (double(dy1) * zb + double(dy2) * zc) * inv;
            const double z00 = a.z + (double(row1 - bias1) * zb + double(row2 - bias2) * zc) * inv;

            const auto modelId = static_cast<std::int16_t>(mi);
            const auto triangleId = static_cast<std::uint32_t>(t);
            for (std::int64_t y = minY; y <= maxY; ++y) {
                std::int64_t w0 = row0, w1 = row1, w2 = row2;
                double z = z00 + dzdy * double(y - minY);
                const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(W);
                for (std::int64_t x = minX; x <= maxX; ++x) {
                    if ((w0 | w1 | w2) >= 0) {
                        const std::size_t idx = base + static_cast<std::size_t>(x);
                        const float zf = static_cast<float>(z);
                        if (zf > zbuf[idx]) {  // Keep the largest z: nearest to the viewer.
                            zbuf[idx] = zf;
                            owner[idx] = triangleId;
                            ownerModel[idx] = modelId;
                        }
                    }
                    w0 += dx0;
                    w1 += dx1;
                    w2 += dx2;
                    z += dzdx;
                }
                row0 += dy0;
                row1 += dy1;
                row2 += dy2;
            }
        }
    }

    // Resolve: per visible pixel, interpolate the winning triangle's vertex normals.
    std::vector<std::array<double, 9>> nmat(scene.models.size());
    std::vector<double> dets(scene.models.size());
    for (std::size_t mi = 0; mi < scene.models.size(); ++mi) nmat[mi] = normalMatrix(maps.modelToCard[mi], dets[mi]);

    float nearest = -std::numeric_limits<float>::infinity();
    float farthest = std::numeric_limits<float>::infinity();
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const std::size_t idx = maps.coverage.index(x, y);
            if (zbuf[idx] == kEmpty) {
                zbuf[idx] = 0;
                continue;
            }
            const auto model = static_cast<std::size_t>(ownerModel[idx]);
            const Mesh& mesh = *scene.models[model].mesh;
            const auto& tri = mesh.triangles[owner[idx]];
            const auto& cp = cardPositions[model];
            const Vec3 p0 = cp[tri[0]], p1 = cp[tri[1]], p2 = cp[tri[2]];
            // Geometric normal from the card-space winding (counter-clockwise seen from outside).
            Vec3 face = cross(p1 - p0, p2 - p0);
            if (dets[model] < 0) face = -face;

            Vec3 n;
            if (mesh.normals.size() == mesh.positions.size()) {
                // Barycentric weights of the pixel centre in the card-space (x, y) projection.
                const Vec2 c = card.pixelToCard(x, y);
                const double d = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
                double w1 = 1.0 / 3, w2 = 1.0 / 3;
                if (d != 0) {
                    w1 = ((c.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (c.y - p0.y)) / d;
                    w2 = ((p1.x - p0.x) * (c.y - p0.y) - (c.x - p0.x) * (p1.y - p0.y)) / d;
                }
                w1 = std::clamp(w1, 0.0, 1.0);
                w2 = std::clamp(w2, 0.0, 1.0 - w1);
                const double w0 = 1.0 - w1 - w2;
                const Vec3 mn = mesh.normals[tri[0]] * w0 + mesh.normals[tri[1]] * w1 + mesh.normals[tri[2]] * w2;
                n = normalized(apply3(nmat[model], mn));
                if (face.z < 0) n = -n;  // We see the back of an open surface: turn its normal to us.
                if (n.z < 0) {
                    // Silhouette rim of a smooth surface: drop the away-facing part, keep the direction.
                    n.z = 0;
                    n = normalized(n);
                }
            } else {
                n = normalized(face);
                if (n.z < 0) n = -n;
            }
            if (length(n) == 0) n = {0, 0, 1};

            const float z = zbuf[idx];
            maps.coverage.pixels[idx] = 1;
            maps.normals.pixels[idx] = {float(n.x), float(n.y), float(n.z)};
            nearest = std::max(nearest, z);
            farthest = std::min(farthest, z);
        }
    }
    if (nearest >= farthest) {
        maps.nearestMm = nearest;
        maps.farthestMm = farthest;
    }
    return maps;
}

} // namespace origamic
