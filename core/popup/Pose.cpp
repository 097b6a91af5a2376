// Poses of the opening card (GEOMETRY.md): closed form from the folds, or the solved hinge linkage
// where the folds of a loop disagree.
#include "popup/Popup.h"

#include "common/Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <string>

namespace origamic {

namespace {

constexpr double kAgreeMm = 1e-9;      // folds closer than this to v = h − d agree
constexpr double kClosedMm = 1e-12;    // a solved linkage closes when every hinge is this tight
constexpr double kContinuationDeg = 5; // largest angle step while following the linkage from 90°
constexpr int kNewtonIterations = 60;

double radians(double deg)
{
    return deg * std::numbers::pi / 180.0;
}

// Side view (y, z) of one patch: point(v) = origin + v·along.
struct Bar {
    double oy = 0, oz = 0, phi = 0; // along = (cos φ, sin φ) in (y, z)
};

PatchPose poseOfBar(const Bar& b)
{
    const double ay = std::cos(b.phi), az = std::sin(b.phi);
    PatchPose p;
    Mat4& m = p.sheetToCard;
    m = Mat4::identity();
    m(1, 1) = ay;
    m(2, 1) = az;
    // Normal e_x × along: the printed side faces the viewer on the backdrop and up on the ground.
    m(1, 2) = -az;
    m(2, 2) = ay;
    m(1, 3) = b.oy;
    m(2, 3) = b.oz;
    return p;
}

// u_b = (1, 0) and u_g = (cos θ, sin θ) in (y, z); ground bars run along −u_g.
std::vector<Bar> closedForm(const SheetLayout& layout, const FoldPlacement& place, double theta)
{
    const double gy = std::cos(theta), gz = std::sin(theta);
    const double wy = 1 + gy, wz = gz; // u_b + u_g
    const double groundPhi = std::atan2(-gz, -gy);
    std::vector<Bar> bars(layout.patches.size());
    for (const Patch& p : layout.patches) {
        const double s = place.offsetMm[static_cast<std::size_t>(p.id)];
        Bar& b = bars[static_cast<std::size_t>(p.id)];
        b.oy = s * wy;
        b.oz = s * wz;
        b.phi = p.vertical() ? 0.0 : groundPhi;
    }
    return bars;
}

double hingeGap(const Bar& a, const Bar& b, double v)
{
    const double dy = a.oy + v * std::cos(a.phi) - b.oy - v * std::cos(b.phi);
    const double dz = a.oz + v * std::sin(a.phi) - b.oz - v * std::sin(b.phi);
    return std::hypot(dy, dz);
}

// Gauss–Newton on the hinge equations with the backdrop and the ground held; minimum-norm steps,
// so patches the folds leave free stay where they start.
void solveLinkage(const SheetLayout& layout, double theta, std::vector<Bar>& bars)
{
    const auto n = bars.size();
    bars[0] = Bar{};
    if (n > 1) bars[1] = Bar{0, 0, std::atan2(-std::sin(theta), -std::cos(theta))};
    std::vector<Eigen::Index> column(n, -1);
    Eigen::Index cols = 0;
    for (std::size_t i = 2; i < n; ++i) {
        column[i] = cols;
        cols += 3;
    }
    const auto rows = static_cast<Eigen::Index>(2 * layout.folds.size());
    if (cols == 0 || rows == 0) return;

    auto residual = [&](const std::vector<Bar>& bs) {
        Eigen::VectorXd r(rows);
        for (std::size_t f = 0; f < layout.folds.size(); ++f) {
            const Fold& fold = layout.folds[f];
            const Bar& a = bs[static_cast<std::size_t>(fold.verticalPatch)];
            const Bar& b = bs[static_cast<std::size_t>(fold.horizontalPatch)];
            const double v = fold.vMm;
            const auto k = static_cast<Eigen::Index>(2 * f);
            r(k) = a.oy + v * std::cos(a.phi) - b.oy - v * std::cos(b.phi);
            r(k + 1) = a.oz + v * std::sin(a.phi) - b.oz - v * std::sin(b.phi);
        }
        return r;
    };

    Eigen::VectorXd r = residual(bars);
    for (int it = 0; it < kNewtonIterations && r.lpNorm<Eigen::Infinity>() > kClosedMm; ++it) {
        Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows, cols);
        for (std::size_t f = 0; f < layout.folds.size(); ++f) {
            const Fold& fold = layout.folds[f];
            const auto k = static_cast<Eigen::Index>(2 * f);
            auto add = [&](int patch, double sign) {
                const Eigen::Index c = column[static_cast<std::size_t>(patch)];
                if (c < 0) return;
                const Bar& b = bars[static_cast<std::size_t>(patch)];
                j(k, c) += sign;
                j(k + 1, c + 1) += sign;
                j(k, c + 2) += -sign * fold.vMm * std::sin(b.phi);
                j(k + 1, c + 2) += sign * fold.vMm * std::cos(b.phi);
            };
            add(fold.verticalPatch, 1);
            add(fold.horizontalPatch, -1);
        }
        const Eigen::VectorXd step = j.completeOrthogonalDecomposition().solve(-r);
        // Halve the step until the hinges close further: keeps the solution on the branch it started on.
        double scale = 1;
        bool improved = false;
        for (int half = 0; half < 20 && !improved; ++half, scale /= 2) {
            std::vector<Bar> trial = bars;
            for (std::size_t i = 2; i < n; ++i) {
                const Eigen::Index c = column[i];
                trial[i].oy += scale * step(c);
                trial[i].oz += scale * step(c + 1);
                trial[i].phi += scale * step(c + 2);
            }
            const Eigen::VectorXd rt = residual(trial);
            if (rt.norm() < r.norm()) {
                bars = std::move(trial);
                r = rt;
                improved = true;
            }
        }
        if (!improved) break;
    }
}

} // namespace

FoldPlacement placeFromFolds(const SheetLayout& layout)
{
    const auto n = layout.patches.size();
    FoldPlacement out;
    out.offsetMm.assign(n, 0);
    out.fromFolds.assign(n, false);
    std::vector<std::vector<const Fold*>> foldsOf(n);
    for (const Fold& f : layout.folds) {
        const auto a = static_cast<std::size_t>(f.verticalPatch), b = static_cast<std::size_t>(f.horizontalPatch);
        if (a >= n || b >= n)
            throw ParameterError("fold", "fold at v = " + std::to_string(f.vMm) + " mm names patch " +
                                             std::to_string(std::max(f.verticalPatch, f.horizontalPatch)) +
                                             ", but the layout has " + std::to_string(n) + " patches");
        foldsOf[a].push_back(&f);
        foldsOf[b].push_back(&f);
    }
    std::deque<std::size_t> queue;
    for (const Patch& p : layout.patches) {
        const auto i = static_cast<std::size_t>(p.id);
        out.offsetMm[i] = p.vertical() ? p.distanceMm : p.heightMm;
        if (p.kind == PatchKind::Backdrop || p.kind == PatchKind::Ground) {
            out.offsetMm[i] = 0;
            out.fromFolds[i] = true;
            queue.push_back(i);
        }
    }
    // Breadth first from the held sheet: each fold gives its other patch h = v + d or d = h − v.
    while (!queue.empty()) {
        const std::size_t i = queue.front();
        queue.pop_front();
        for (const Fold* f : foldsOf[i]) {
            const bool fromVertical = static_cast<std::size_t>(f->verticalPatch) == i;
            const auto other = static_cast<std::size_t>(fromVertical ? f->horizontalPatch : f->verticalPatch);
            if (out.fromFolds[other]) continue;
            out.offsetMm[other] = fromVertical ? f->vMm + out.offsetMm[i] : out.offsetMm[i] - f->vMm;
            out.fromFolds[other] = true;
            queue.push_back(other);
        }
    }
    for (const Fold& f : layout.folds) {
        const double d = out.offsetMm[static_cast<std::size_t>(f.verticalPatch)];
        const double h = out.offsetMm[static_cast<std::size_t>(f.horizontalPatch)];
        out.largestMismatchMm = std::max(out.largestMismatchMm, std::abs(f.vMm - (h - d)));
    }
    return out;
}

Vec3 CardPose::pointOf(int patch, double xMm, double vMm) const
{
    return patches.at(static_cast<std::size_t>(patch)).map(xMm, vMm);
}

std::array<Vec3, 2> CardPose::foldEnds(const Fold& fold, int side) const
{
    const int patch = side == 0 ? fold.verticalPatch : fold.horizontalPatch;
    return {pointOf(patch, fold.x0Mm, fold.vMm), pointOf(patch, fold.x1Mm, fold.vMm)};
}

CardPose poseAt(const SheetLayout& layout, double openingDeg)
{
    if (!(openingDeg >= 0 && openingDeg <= 180))
        throw ParameterError("openingDeg", "opening angle " + std::to_string(openingDeg) + "° is outside [0°, 180°]");
    if (layout.patches.size() < 2)
        throw ParameterError("layout", "the layout has " + std::to_string(layout.patches.size()) +
                                           " patches; a card needs at least the backdrop and the ground");
    const FoldPlacement place = placeFromFolds(layout);
    CardPose pose;
    pose.openingDeg = openingDeg;
    std::vector<Bar> bars = closedForm(layout, place, radians(openingDeg));
    if (place.largestMismatchMm > kAgreeMm) {
        // Follow the linkage from the working pose, so every angle lands on the branch of 90°.
        pose.solvedLinkage = true;
        bars = closedForm(layout, place, radians(90));
        solveLinkage(layout, radians(90), bars);
        const int steps = static_cast<int>(std::ceil(std::abs(openingDeg - 90) / kContinuationDeg));
        for (int s = 1; s <= steps; ++s)
            solveLinkage(layout, radians(90 + (openingDeg - 90) * s / steps), bars);
    }
    for (const Fold& f : layout.folds)
        pose.foldGapMm = std::max(pose.foldGapMm, hingeGap(bars[static_cast<std::size_t>(f.verticalPatch)],
                                                           bars[static_cast<std::size_t>(f.horizontalPatch)], f.vMm));
    pose.patches.reserve(bars.size());
    for (const Bar& b : bars)
        pose.patches.push_back(poseOfBar(b));
    return pose;
}

} // namespace origamic
