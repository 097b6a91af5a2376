// Contours between layers, their scores (eqs. 5.1, 5.2) and connecting segments (eqs. 5.3, 5.4).
#include "layout/LayoutDetail.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace origamic::layout_detail {

namespace {

constexpr int kWindow = 3;  // ±3 px: the slope of §5.1 is fitted over a 7x7 neighbourhood of contour pixels.

bool isContourPixel(const LabelMap& f, int x, int y)
{
    const int id = f.at(x, y);
    if (id <= 0) return false;
    const int nx[4] = {x, x, x - 1, x + 1}, ny[4] = {y - 1, y + 1, y, y};
    for (int k = 0; k < 4; ++k)
        if (f.contains(nx[k], ny[k]) && f.at(nx[k], ny[k]) != id) return true;
    return false;
}

/// |slope| of the principal axis of the layer's contour pixels near (x, y): a total least-squares
/// line fit, so vertical runs give a large slope instead of a division by zero.
double fitSlope(const LabelMap& f, const Mask& contour, int x, int y)
{
    const int id = f.at(x, y);
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int dy = -kWindow; dy <= kWindow; ++dy)
        for (int dx = -kWindow; dx <= kWindow; ++dx) {
            const int u = x + dx, w = y + dy;
            if (!f.contains(u, w) || !contour.at(u, w) || f.at(u, w) != id) continue;
            n += 1;
            sx += dx;
            sy += dy;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
    const double cxx = sxx / n - (sx / n) * (sx / n), cyy = syy / n - (sy / n) * (sy / n);
    const double cxy = sxy / n - (sx / n) * (sy / n);
    const double theta = 0.5 * std::atan2(2 * cxy, cxx - cyy);
    return std::clamp(std::abs(std::tan(theta)), 1e-3, 1e3);  // finite scores for flat and upright runs
}

} // namespace

std::vector<ContourSample> scoreContours(const LabelMap& front, const LayoutParams& params)
{
    Mask contour(front.width, front.height, 0);
    for (int y = 0; y < front.height; ++y) {
        const std::int32_t* row = front.data() + front.index(0, y);
        const bool inner = y > 0 && y + 1 < front.height;
        for (int x = 0; x < front.width; ++x) {
            const std::int32_t id = row[x];
            if (id <= 0) continue;
            // Away from the border a pixel whose four neighbours carry its label is inside.
            if (inner && x > 0 && x + 1 < front.width && row[x - 1] == id && row[x + 1] == id
                && row[x - front.width] == id && row[x + front.width] == id)
                continue;
            contour.at(x, y) = isContourPixel(front, x, y) ? 1 : 0;
        }
    }

    std::vector<ContourSample> out;
    for (int y = 0; y < front.height; ++y)
        for (int x = 0; x < front.width; ++x) {
            if (!contour.at(x, y)) continue;
            const int id = front.at(x, y);
            const int nx[4] = {x, x, x - 1, x + 1}, ny[4] = {y - 1, y + 1, y, y};
            const std::uint8_t bit[4] = {Up, Down, Left, Right};
            const double slope = fitSlope(front, contour, x, y);
            const std::size_t first = out.size();
            for (int k = 0; k < 4; ++k) {
                if (!front.contains(nx[k], ny[k])) continue;
                const int n = front.at(nx[k], ny[k]);
                if (n == id) continue;
                auto it = std::find_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                                       [&](const ContourSample& s) { return s.point.neighbour == n; });
                if (it != out.end()) {
                    it->sides |= bit[k];
                    continue;
                }
                ContourSample s;
                s.point = {id, n, x, y, (1.0 / slope + params.delta11) * params.delta12,  // eq. 5.1
                           (slope + params.delta21) * params.delta22};                     // eq. 5.2
                s.sides = bit[k];
                s.slope = slope;
                out.push_back(s);
            }
        }
    return out;
}

std::vector<ContourSegment> growSegments(const std::vector<ContourSample>& samples, int width, int height)
{
    // Samples come in pixel order: the samples of a pixel are contiguous from first[pixel].
    Raster<int> first(width, height, -1);
    for (std::size_t i = samples.size(); i-- > 0;)
        first.at(samples[i].point.x, samples[i].point.y) = static_cast<int>(i);

    auto best = [&](int i) {
        const ContourPoint& p = samples[static_cast<std::size_t>(i)].point;
        return std::max(p.sH, p.sV);
    };
    // Eq. 5.3 compares signs of S_H − S_V; a tie counts as horizontal so a corner joins one side.
    auto sign = [&](int i) {
        const ContourPoint& p = samples[static_cast<std::size_t>(i)].point;
        return p.sH - p.sV >= 0 ? 1 : -1;
    };
    std::vector<int> order(samples.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return best(a) > best(b); });

    // Zeroing an extracted segment's scores (§5.1) = marking it taken; the next seed is the best left.
    std::vector<char> taken(samples.size(), 0);
    std::vector<ContourSegment> segments;
    std::vector<int> stack;
    for (int seed : order) {
        if (taken[static_cast<std::size_t>(seed)]) continue;
        const ContourPoint& sp = samples[static_cast<std::size_t>(seed)].point;
        const int sgn = sign(seed);
        ContourSegment seg;
        seg.layer = sp.layer;
        seg.neighbour = sp.neighbour;
        taken[static_cast<std::size_t>(seed)] = 1;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            const ContourPoint& p = samples[static_cast<std::size_t>(i)].point;
            seg.points.push_back(i);
            seg.sumH += p.sH;
            seg.sumV += p.sV;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = p.x + dx, y = p.y + dy;
                    if ((dx == 0 && dy == 0) || !first.contains(x, y) || first.at(x, y) < 0) continue;
                    for (int j = first.at(x, y);
                         j < static_cast<int>(samples.size()) && samples[static_cast<std::size_t>(j)].point.x == x
                         && samples[static_cast<std::size_t>(j)].point.y == y;
                         ++j) {
                        const ContourPoint& q = samples[static_cast<std::size_t>(j)].point;
                        // Eq. 5.4: same layer and same neighbour N_L; eq. 5.3: same sign.
                        if (taken[static_cast<std::size_t>(j)] || q.layer != seg.layer || q.neighbour != seg.neighbour
                            || sign(j) != sgn)
                            continue;
                        taken[static_cast<std::size_t>(j)] = 1;
                        stack.push_back(j);
                    }
                }
        }
        std::sort(seg.points.begin(), seg.points.end());
        seg.kind = seg.sumH >= seg.sumV ? ConnectionKind::Horizontal : ConnectionKind::Vertical;
        segments.push_back(std::move(seg));
    }
    return segments;
}

} // namespace origamic::layout_detail
