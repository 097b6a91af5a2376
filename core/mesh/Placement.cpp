// Model -> card transform: orientation, extra rotations, scale (given or fitted), and the
// translation that stands the model on the ground, centred, against the backdrop.

#include "mesh/Placement.h"

#include "common/Error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

namespace origamic {

std::optional<Axis> parseAxis(const std::string& text)
{
    std::string s;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    bool negative = false;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        negative = s[0] == '-';
        s.erase(0, 1);
    }
    if (s == "x") return negative ? Axis::NegX : Axis::PosX;
    if (s == "y") return negative ? Axis::NegY : Axis::PosY;
    if (s == "z") return negative ? Axis::NegZ : Axis::PosZ;
    return std::nullopt;
}

std::string axisName(Axis axis)
{
    switch (axis) {
    case Axis::PosX: return "+x";
    case Axis::NegX: return "-x";
    case Axis::PosY: return "+y";
    case Axis::NegY: return "-y";
    case Axis::PosZ: return "+z";
    case Axis::NegZ: return "-z";
    }
    return "?";
}

Vec3 axisVector(Axis axis)
{
    switch (axis) {
    case Axis::PosX: return {1, 0, 0};
    case Axis::NegX: return {-1, 0, 0};
    case Axis::PosY: return {0, 1, 0};
    case Axis::NegY: return {0, -1, 0};
    case Axis::PosZ: return {0, 0, 1};
    case Axis::NegZ: return {0, 0, -1};
    }
    return {};
}

bool Orientation::valid() const { return dot(axisVector(up), axisVector(front)) == 0; }

namespace {

Mat4 rotationAbout(int axis, double degrees)
{
    const double a = degrees * std::numbers::pi / 180.0;
    // Snap exact quarter turns so 90 degrees gives exact 0/1 entries, not 6e-17.
    double c = std::cos(a), s = std::sin(a);
    if (std::abs(c) < 1e-15) c = 0;
    if (std::abs(s) < 1e-15) s = 0;
    Mat4 r;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane the rotation turns, right-handed
    r(i, i) = c;
    r(i, j) = -s;
    r(j, i) = s;
    r(j, j) = c;
    return r;
}

} // namespace

Mat4 modelToCard(const Mesh& mesh, const Placement& placement, const CardSpec& card)
{
    const Orientation& o = placement.orientation;
    if (!o.valid())
        throw ParameterError("--orient", "up (" + axisName(o.up) + ") and front (" + axisName(o.front) +
                                             ") must be perpendicular axes");
    const Vec3 up = axisVector(o.up), front = axisVector(o.front);
    const Vec3 right = cross(up, front);  // rows right, up, front: det +1, a proper rotation
    Mat4 r0;
    const Vec3 rows[3] = {right, up, front};
    for (int k = 0; k < 3; ++k) {
        r0(k, 0) = rows[k].x;
        r0(k, 1) = rows[k].y;
        r0(k, 2) = rows[k].z;
    }
    const Vec3& deg = placement.rotationDeg;
    if (!std::isfinite(deg.x) || !std::isfinite(deg.y) || !std::isfinite(deg.z))
        throw ParameterError("--rotate", "rotation angles must be finite");
    const Mat4 rotation = rotationAbout(2, deg.z) * rotationAbout(1, deg.y) * rotationAbout(0, deg.x) * r0;

    // Extents of the rotated model itself (not its rotated box), so fitting is tight.
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi = -lo;
    for (const Vec3& p : mesh.positions) {
        const Vec3 q = rotation.transformVector(p);
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    if (mesh.positions.empty()) lo = hi = Vec3{};

    double s = placement.scale;
    if (!std::isfinite(s)) throw ParameterError("--scale", "scale must be a finite number");
    if (s <= 0) {
        if (!(placement.fitFraction > 0 && placement.fitFraction <= 1))
            throw ParameterError("--scale", "fit fraction must be in (0, 1]");
        const double width = hi.x - lo.x, height = hi.y - lo.y, depth = hi.z - lo.z;
        const double backdrop = card.backdropHeightMm();
        s = std::numeric_limits<double>::infinity();
        if (height > 0) s = std::min(s, placement.fitFraction * backdrop / height);
        if (width > 0) s = std::min(s, placement.fitFraction * card.widthMm / width);
        // A layer at depth d needs d of ground in front of the backdrop, and the ground is as deep as the backdrop is high.
        if (depth > 0) s = std::min(s, backdrop / depth);
        if (!std::isfinite(s)) throw ParameterError("--scale", "cannot fit a model with no extent; give a scale");
    }

    Mat4 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = s * rotation(r, c);
    const Vec3 shift{-(lo.x + hi.x) / 2 * s, -lo.y * s, -lo.z * s};
    m(0, 3) = shift.x + placement.offsetMm.x;
    m(1, 3) = shift.y + placement.offsetMm.y;
    m(2, 3) = shift.z + placement.offsetMm.z;
    return m;
}

} // namespace origamic
