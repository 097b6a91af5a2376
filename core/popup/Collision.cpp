// Do two patches pass through each other while the card opens? Every patch plane contains the
// x direction, so two planes meet in a line parallel to x: one sheet row in each patch.
#include "popup/Popup.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

namespace origamic {

namespace {

constexpr double kSideMm = 1e-6;     // how far either side of the crossing line material must reach
constexpr double kParallel = 1e-12;  // |sin| between two patch planes below this: parallel
constexpr double kCoplanarMm = 1e-6; // parallel planes closer than this are one plane

using Run = std::pair<int, int>; // columns [first, second)
using Runs = std::vector<Run>;

// A patch's sheet pixels as column runs per row.
struct PatchShape {
    int rowBegin = 0, rowEnd = 0, colBegin = 0, colEnd = 0; // bounding box; empty when rowBegin == rowEnd
    std::vector<Runs> rows;
};

struct SheetShapes {
    std::vector<PatchShape> patches;
    double halfHeightMm = 0, pxPerMm = 1;

    int rowOf(double vMm) const { return static_cast<int>(std::floor((halfHeightMm - vMm) * pxPerMm)); }
    double vOfRowTop(int r) const { return halfHeightMm - r / pxPerMm; }
    const Runs* runsAt(int patch, double vMm) const
    {
        const PatchShape& s = patches[static_cast<std::size_t>(patch)];
        const int r = rowOf(vMm);
        if (r < s.rowBegin || r >= s.rowEnd) return nullptr;
        const Runs& runs = s.rows[static_cast<std::size_t>(r - s.rowBegin)];
        return runs.empty() ? nullptr : &runs;
    }
};

SheetShapes shapesOf(const SheetLayout& layout)
{
    SheetShapes out;
    out.halfHeightMm = layout.card.heightMm / 2;
    out.pxPerMm = layout.card.pxPerMm;
    out.patches.resize(layout.patches.size());
    const LabelMap& sheet = layout.sheet;
    std::vector<std::vector<std::pair<int, Run>>> runsByPatch(layout.patches.size()); // (row, run)
    for (int r = 0; r < sheet.height; ++r)
        for (int c = 0; c < sheet.width;) {
            const int id = sheet.at(c, r);
            int e = c + 1;
            while (e < sheet.width && sheet.at(e, r) == id)
                ++e;
            if (id >= 0 && static_cast<std::size_t>(id) < layout.patches.size())
                runsByPatch[static_cast<std::size_t>(id)].push_back({r, {c, e}});
            c = e;
        }
    for (std::size_t i = 0; i < runsByPatch.size(); ++i) {
        const auto& runs = runsByPatch[i];
        if (runs.empty()) continue;
        PatchShape& s = out.patches[i];
        s.rowBegin = runs.front().first;
        s.rowEnd = runs.back().first + 1;
        s.colBegin = sheet.width;
        s.colEnd = 0;
        s.rows.resize(static_cast<std::size_t>(s.rowEnd - s.rowBegin));
        for (const auto& [r, run] : runs) {
            s.rows[static_cast<std::size_t>(r - s.rowBegin)].push_back(run);
            s.colBegin = std::min(s.colBegin, run.first);
            s.colEnd = std::max(s.colEnd, run.second);
        }
    }
    return out;
}

Runs intersect(const Runs& a, const Runs& b)
{
    Runs out;
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const int lo = std::max(a[i].first, b[j].first), hi = std::min(a[i].second, b[j].second);
        if (lo < hi) out.push_back({lo, hi});
        (a[i].second < b[j].second ? i : j)++;
    }
    return out;
}

struct Line {
    double oy = 0, oz = 0, ay = 0, az = 0;
};

Line lineOf(const PatchPose& p)
{
    const Mat4& m = p.sheetToCard;
    return {m(1, 3), m(2, 3), m(1, 1), m(2, 1)};
}

// Material of `patch` on both sides of sheet line v: the columns where the line runs through its interior.
std::optional<Runs> interiorAt(const SheetShapes& shapes, int patch, double vMm)
{
    const Runs* above = shapes.runsAt(patch, vMm + kSideMm);
    const Runs* below = shapes.runsAt(patch, vMm - kSideMm);
    if (!above || !below) return std::nullopt;
    Runs both = above == below ? *above : intersect(*above, *below);
    if (both.empty()) return std::nullopt;
    return both;
}

std::optional<Collision> crossing(const SheetShapes& shapes, const SheetLayout& layout, const CardPose& pose, int a,
                                  int b)
{
    const PatchShape& sa = shapes.patches[static_cast<std::size_t>(a)];
    const PatchShape& sb = shapes.patches[static_cast<std::size_t>(b)];
    if (sa.rowBegin == sa.rowEnd || sb.rowBegin == sb.rowEnd) return std::nullopt;
    if (sa.colEnd <= sb.colBegin || sb.colEnd <= sa.colBegin) return std::nullopt;
    const Line la = lineOf(pose.patches[static_cast<std::size_t>(a)]);
    const Line lb = lineOf(pose.patches[static_cast<std::size_t>(b)]);
    const double dy = lb.oy - la.oy, dz = lb.oz - la.oz;
    const double sine = la.ay * lb.az - la.az * lb.ay;
    auto columnX = [&](int c) { return layout.xOfColumnLeft(c) + 0.5 / layout.card.pxPerMm; };
    if (std::abs(sine) > kParallel) {
        // o_a + s·a_a = o_b + t·a_b: s and t are the crossing line's sheet v in a and in b.
        const double s = (dy * lb.az - dz * lb.ay) / sine;
        const double t = (dy * la.az - dz * la.ay) / sine;
        const auto ra = interiorAt(shapes, a, s);
        if (!ra) return std::nullopt;
        const auto rb = interiorAt(shapes, b, t);
        if (!rb) return std::nullopt;
        const Runs common = intersect(*ra, *rb);
        if (common.empty()) return std::nullopt;
        return Collision{a, b, pose.openingDeg, columnX(common.front().first), s, t};
    }
    if (std::abs(dy * la.az - dz * la.ay) > kCoplanarMm) return std::nullopt;
    // One plane: b's sheet v of a's point v is offset + sign·v; any shared area is a crossing.
    const double sign = la.ay * lb.ay + la.az * lb.az > 0 ? 1.0 : -1.0;
    const double offset = -(dy * lb.ay + dz * lb.az);
    for (int r = sa.rowBegin; r < sa.rowEnd; ++r) {
        const Runs& runs = sa.rows[static_cast<std::size_t>(r - sa.rowBegin)];
        if (runs.empty()) continue;
        const double v0 = shapes.vOfRowTop(r + 1), v1 = shapes.vOfRowTop(r);
        const double t0 = offset + sign * v0, t1 = offset + sign * v1;
        const double lo = std::min(t0, t1) + kSideMm, hi = std::max(t0, t1) - kSideMm;
        for (int rb = std::max(sb.rowBegin, shapes.rowOf(hi)); rb <= std::min(sb.rowEnd - 1, shapes.rowOf(lo)); ++rb) {
            const Runs common = intersect(runs, sb.rows[static_cast<std::size_t>(rb - sb.rowBegin)]);
            if (common.empty()) continue;
            const double v = (v0 + v1) / 2;
            return Collision{a, b, pose.openingDeg, columnX(common.front().first), v, offset + sign * v};
        }
    }
    return std::nullopt;
}

struct PairList {
    std::vector<std::pair<int, int>> pairs; // not joined by a fold, overlapping in x
};

PairList candidatePairs(const SheetLayout& layout, const SheetShapes& shapes)
{
    std::set<std::pair<int, int>> joined;
    for (const Fold& f : layout.folds)
        joined.insert(std::minmax(f.verticalPatch, f.horizontalPatch));
    PairList out;
    const int n = static_cast<int>(layout.patches.size());
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
            const PatchShape& sa = shapes.patches[static_cast<std::size_t>(a)];
            const PatchShape& sb = shapes.patches[static_cast<std::size_t>(b)];
            if (sa.rowBegin == sa.rowEnd || sb.rowBegin == sb.rowEnd) continue;
            if (sa.colEnd <= sb.colBegin || sb.colEnd <= sa.colBegin) continue;
            if (joined.count({a, b})) continue;
            out.pairs.push_back({a, b});
        }
    return out;
}

std::optional<Collision> firstCrossing(const SheetLayout& layout, const SheetShapes& shapes, const PairList& pairs,
                                       double openingDeg)
{
    const CardPose pose = poseAt(layout, openingDeg);
    for (const auto& [a, b] : pairs.pairs)
        if (auto hit = crossing(shapes, layout, pose, a, b)) {
            hit->foldGapMm = pose.foldGapMm;
            return hit;
        }
    return std::nullopt;
}

} // namespace

std::optional<Collision> crossingAt(const SheetLayout& layout, const CardPose& pose, int a, int b)
{
    const int n = static_cast<int>(layout.patches.size());
    if (a < 0 || b < 0 || a >= n || b >= n || a == b || pose.patches.size() != layout.patches.size())
        throw ParameterError("crossingAt", "patches " + std::to_string(a) + " and " + std::to_string(b) +
                                               " are not two patches of this layout and pose");
    const SheetShapes shapes = shapesOf(layout);
    return crossing(shapes, layout, pose, std::min(a, b), std::max(a, b));
}

std::optional<Collision> findCollision(const SheetLayout& layout, const CollisionParams& params)
{
    if (!(params.stepDeg > 0 && params.stepDeg <= 90))
        throw ParameterError("stepDeg", "collision step " + std::to_string(params.stepDeg) + "° must lie in (0°, 90°]");
    if (!(params.fromDeg >= 0 && params.fromDeg < params.toDeg && params.toDeg <= 180))
        throw ParameterError("toDeg", "collision range " + std::to_string(params.fromDeg) + "° to " +
                                          std::to_string(params.toDeg) + "° must satisfy 0° ≤ from < to ≤ 180°");
    if (!(params.refineDeg > 0))
        throw ParameterError("refineDeg",
                             "collision refinement " + std::to_string(params.refineDeg) + "° must be positive");
    const SheetShapes shapes = shapesOf(layout);
    const PairList pairs = candidatePairs(layout, shapes);
    if (pairs.pairs.empty()) return std::nullopt;
    const double span = params.toDeg - params.fromDeg;
    const int samples = static_cast<int>(std::ceil(span / params.stepDeg - 1e-9));
    double clear = params.fromDeg; // 0°: the pressed-flat card, the limit the samples start from
    if (params.fromDeg > 0)
        if (auto hit = firstCrossing(layout, shapes, pairs, params.fromDeg)) return hit;
    for (int k = 1; k <= samples; ++k) {
        const double angle = std::min(params.toDeg, params.fromDeg + k * params.stepDeg);
        auto hit = firstCrossing(layout, shapes, pairs, angle);
        if (!hit) {
            clear = angle;
            continue;
        }
        // Bisect between the last clear sample and this one for the first crossing angle.
        double lo = clear, hi = angle;
        while (hi - lo > params.refineDeg) {
            const double mid = (lo + hi) / 2;
            if (auto earlier = firstCrossing(layout, shapes, pairs, mid)) {
                hi = mid;
                hit = earlier;
            } else {
                lo = mid;
            }
        }
        return hit;
    }
    return std::nullopt;
}

} // namespace origamic
