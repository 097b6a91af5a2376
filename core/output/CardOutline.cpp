// Pixel boundaries of the sheet → fold lines and fitted cut curves (CardOutline.h).
//
// Work happens on the pixel lattice (vertex (i, j) = column boundary i, row boundary j) in pixel
// units; only at the end are points mapped to mm with the same formulas the folds use, so chain
// ends that sit on fold ends are bit-identical to them.
#include "output/CardOutline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

namespace origamic {

namespace {

struct P2 {
    double x = 0, y = 0;  // lattice units: x = column boundary, y = row boundary (down)
};
P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator*(P2 a, double s) { return {a.x * s, a.y * s}; }
double norm(P2 a) { return std::hypot(a.x, a.y); }
P2 unit(P2 a)
{
    const double l = norm(a);
    return l > 0 ? a * (1 / l) : P2{};
}

double distToSegment(P2 p, P2 a, P2 b)
{
    const P2 ab = b - a;
    const double l2 = ab.x * ab.x + ab.y * ab.y;
    double t = l2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    return norm(p - (a + ab * t));
}

P2 bezierAt(P2 p0, P2 c0, P2 c1, P2 p1, double t)
{
    const double s = 1 - t;
    return p0 * (s * s * s) + c0 * (3 * s * s * t) + c1 * (3 * s * t * t) + p1 * (t * t * t);
}

/// Sheet lattice with cut and fold edges marked.
class Lattice {
public:
    explicit Lattice(const SheetLayout& layout) : sheet_(layout.sheet), cols_(sheet_.width), rows_(sheet_.height)
    {
        vcut_.assign(static_cast<std::size_t>((cols_ + 1) * rows_), 0);
        hcut_.assign(static_cast<std::size_t>(cols_ * (rows_ + 1)), 0);
        hfold_.assign(hcut_.size(), 0);
        const double p = layout.card.pxPerMm;
        frontRows_ = layout.front.height > 0 ? layout.front.height : rows_ / 2;
        // Fold edges from the layout's folds: they are authoritative, not re-derived here.
        for (const Fold& f : layout.folds) {
            const int j = frontRows_ - static_cast<int>(std::lround(f.vMm * p));
            const int c0 = static_cast<int>(std::lround((f.x0Mm + layout.card.widthMm / 2) * p));
            const int c1 = static_cast<int>(std::lround((f.x1Mm + layout.card.widthMm / 2) * p));
            if (j < 0 || j > rows_) continue;
            for (int c = std::max(0, c0); c < std::min(cols_, c1); ++c) hfold_[hIndex(c, j)] = 1;
        }
        for (int r = 0; r < rows_; ++r)
            for (int c = 1; c < cols_; ++c)
                if (sheet_.at(c - 1, r) != sheet_.at(c, r)) vcut_[vIndex(c, r)] = 1;
        for (int j = 1; j < rows_; ++j)
            for (int c = 0; c < cols_; ++c)
                if (sheet_.at(c, j - 1) != sheet_.at(c, j) && !hfold_[hIndex(c, j)]) hcut_[hIndex(c, j)] = 1;
    }

    int cols() const { return cols_; }
    int rows() const { return rows_; }
    int frontRows() const { return frontRows_; }
    std::size_t vIndex(int i, int r) const { return static_cast<std::size_t>(r * (cols_ + 1) + i); }
    std::size_t hIndex(int c, int j) const { return static_cast<std::size_t>(j * cols_ + c); }
    int vertexId(int i, int j) const { return j * (cols_ + 1) + i; }

    /// Cut edges at vertex (i, j) as neighbour directions: 0 right, 1 down, 2 left, 3 up.
    std::array<bool, 4> cutDirs(int i, int j) const
    {
        return {i < cols_ && hcut_[hIndex(i, j)] != 0, j < rows_ && vcut_[vIndex(i, j)] != 0,
                i > 0 && hcut_[hIndex(i - 1, j)] != 0, j > 0 && vcut_[vIndex(i, j - 1)] != 0};
    }
    bool touchesFold(int i, int j) const
    {
        return (i < cols_ && hfold_[hIndex(i, j)]) || (i > 0 && hfold_[hIndex(i - 1, j)]);
    }
    int distinctAround(int i, int j) const
    {
        std::set<int> values;
        for (int dj = -1; dj <= 0; ++dj)
            for (int di = -1; di <= 0; ++di)
                if (sheet_.contains(i + di, j + dj)) values.insert(sheet_.at(i + di, j + dj));
        return static_cast<int>(values.size());
    }
    bool isEnd(int i, int j) const
    {
        const auto d = cutDirs(i, j);
        const int degree = d[0] + d[1] + d[2] + d[3];
        if (degree == 0) return false;
        return degree != 2 || touchesFold(i, j) || distinctAround(i, j) >= 3;
    }
    // Edge identity for the visited set: vertical edges first, then horizontal.
    std::size_t edgeKey(int i, int j, int dir) const
    {
        switch (dir) {
        case 0: return vcut_.size() + hIndex(i, j);
        case 1: return vIndex(i, j);
        case 2: return vcut_.size() + hIndex(i - 1, j);
        default: return vIndex(i, j - 1);
        }
    }
    std::size_t edgeCount() const { return vcut_.size() + hcut_.size(); }

    /// The label of pixel (c, r); kOutside beyond the sheet.
    static constexpr int kOutside = std::numeric_limits<int>::min();
    int label(int c, int r) const { return sheet_.contains(c, r) ? sheet_.at(c, r) : kOutside; }
    /// Labels of the two pixels beside the edge that leaves (i, j) in direction dir.
    std::array<int, 2> edgeSides(int i, int j, int dir) const
    {
        switch (dir) {
        case 0: return {label(i, j - 1), label(i, j)};
        case 1: return {label(i - 1, j), label(i, j)};
        case 2: return {label(i - 1, j - 1), label(i - 1, j)};
        default: return {label(i - 1, j - 1), label(i, j - 1)};
        }
    }
    bool hcut(int c, int j) const { return j > 0 && j < rows_ && hcut_[hIndex(c, j)] != 0; }
    bool vcut(int i, int r) const { return i > 0 && i < cols_ && vcut_[vIndex(i, r)] != 0; }

private:
    const LabelMap& sheet_;
    int cols_, rows_;
    int frontRows_ = 0;
    std::vector<std::uint8_t> vcut_, hcut_, hfold_;
};

constexpr double kMinDiagonalStraightPx = 8;  // shorter slanted collinear spans belong to a curve
constexpr double kMinAxisStraightPx = 8;      // ... and so do short flat steps between curved spans
constexpr std::size_t kTangentReach = 4;      // lattice points (two pixels) for an end's tangent
constexpr int kReparameterizations = 4;       // Newton passes before a longer curve is given up
constexpr double kReparameterizeWithin = 4;   // ... when the error is within this many tolerances
constexpr int kDi[4] = {1, 0, -1, 0};
constexpr int kDj[4] = {0, 1, 0, -1};

struct Chain {
    std::vector<std::array<int, 2>> vertices;  // lattice vertices; closed chains do not repeat the first
    bool closed = false;
    std::array<int, 2> sides{};  // labels beside it: the same along the whole chain, which ends where they change
};

std::vector<Chain> traceChains(const Lattice& lat)
{
    std::vector<Chain> chains;
    std::vector<std::uint8_t> used(lat.edgeCount(), 0);
    auto walk = [&](int i0, int j0, int dir0, bool stopAtStart) {
        Chain ch;
        ch.vertices.push_back({i0, j0});
        ch.sides = lat.edgeSides(i0, j0, dir0);
        int i = i0, j = j0, dir = dir0;
        for (;;) {
            used[lat.edgeKey(i, j, dir)] = 1;
            i += kDi[dir];
            j += kDj[dir];
            if (stopAtStart && i == i0 && j == j0) {
                ch.closed = true;
                break;
            }
            ch.vertices.push_back({i, j});
            if (lat.isEnd(i, j)) break;
            const auto d = lat.cutDirs(i, j);
            int next = -1;
            for (int k = 0; k < 4; ++k)
                if (d[k] && !used[lat.edgeKey(i, j, k)]) next = k;
            if (next < 0) break;
            dir = next;
        }
        return ch;
    };
    // Open chains from every end vertex first; what remains are closed loops.
    for (int pass = 0; pass < 2; ++pass)
        for (int j = 0; j <= lat.rows(); ++j)
            for (int i = 0; i <= lat.cols(); ++i) {
                if ((pass == 0) != lat.isEnd(i, j)) continue;
                const auto d = lat.cutDirs(i, j);
                for (int k = 0; k < 4; ++k)
                    if (d[k] && !used[lat.edgeKey(i, j, k)]) chains.push_back(walk(i, j, k, pass == 1));
            }
    return chains;
}

/// Curve fitting of one chain in lattice units.
class ChainFitter {
public:
    ChainFitter(const Chain& chain, double tolPx) : tol_(tolPx), closed_(chain.closed)
    {
        const auto& vs = chain.vertices;
        const std::size_t n = vs.size();
        const std::size_t edges = closed_ ? n : n - 1;
        auto vtx = [&](std::size_t k) { return P2{double(vs[k % n][0]), double(vs[k % n][1])}; };
        // A turn between two straight runs of at least two edges is a real corner, kept sharp;
        // one-pixel jogs are staircase noise and get smoothed through the edge midpoints.
        std::vector<int> runLen(edges, 0);
        auto dirOf = [&](std::size_t e) { return unit(vtx(e + 1) - vtx(e)); };
        auto sameDir = [&](std::size_t a, std::size_t b) {
            const P2 da = dirOf(a), db = dirOf(b);
            return da.x == db.x && da.y == db.y;
        };
        for (std::size_t e = 0; e < edges;) {
            std::size_t f = e;
            while (f + 1 < edges && sameDir(f, f + 1)) ++f;
            for (std::size_t k = e; k <= f; ++k) runLen[k] = static_cast<int>(f - e + 1);
            e = f + 1;
        }
        if (closed_ && edges > 1 && sameDir(edges - 1, 0) && runLen[0] != static_cast<int>(edges)) {
            const int merged = runLen[0] + runLen[edges - 1];
            for (std::size_t k = 0; k < edges && sameDir(k, 0); ++k) runLen[k] = merged;
            for (std::size_t k = edges; k-- > 0 && sameDir(k, 0);) runLen[k] = merged;
        }
        std::vector<bool> corner(n, false);
        for (std::size_t k = 0; k < n; ++k) {
            if (!closed_ && (k == 0 || k == n - 1)) continue;
            const std::size_t before = (k + edges - 1) % edges, after = k % edges;
            if (!sameDir(before, after) && runLen[before] >= 2 && runLen[after] >= 2) corner[k] = true;
        }
        // Near an open chain's ends (fold ends, on horizontal fold lines) the staircase is kept as
        // it is until the chain leaves the rows the fit's tolerance reaches: a cut meeting a fold at
        // a grazing angle would otherwise cross the fold line and join the faces the fold parts.
        if (!closed_) {
            const double band = std::ceil(tolPx) + 1;
            const auto pinEnd = [&](std::size_t end, int step) {
                std::vector<std::size_t> near;
                double reach = 0;  // how far sideways the chain runs within the band
                for (auto k = static_cast<std::ptrdiff_t>(end); k >= 0 && k < static_cast<std::ptrdiff_t>(n); k += step) {
                    if (std::abs(vtx(static_cast<std::size_t>(k)).y - vtx(end).y) > band) break;
                    near.push_back(static_cast<std::size_t>(k));
                    reach = std::max(reach, std::abs(vtx(static_cast<std::size_t>(k)).x - vtx(end).x));
                }
                if (reach > 1)  // a steep cut leaves the fold within a pixel: nothing to keep
                    for (std::size_t k : near) corner[k] = true;
            };
            pinEnd(0, 1);
            pinEnd(n - 1, -1);
        }
        // Start a closed chain at a corner when it has one, so every piece has fixed ends.
        std::size_t start = 0;
        if (closed_)
            for (std::size_t k = 0; k < n; ++k)
                if (corner[k]) {
                    start = k;
                    break;
                }
        cyclic_ = closed_ && !corner[start];
        for (std::size_t e = 0; e < edges; ++e) {
            const std::size_t k = (start + e) % n;
            pts_.push_back({vtx(k), corner[k] || (!closed_ && e == 0), false});
            pts_.push_back({(vtx(k) + vtx(k + 1)) * 0.5, false, true});
        }
        pts_.push_back({vtx(closed_ ? start : n - 1), true, false});
        if (cyclic_) pts_.front().fixed = pts_.back().fixed = true;
    }

    std::vector<std::array<P2, 4>> fit()
    {
        // Pieces between fixed points, each simplified then fitted.
        std::vector<std::size_t> knots;
        std::size_t a = 0;
        for (std::size_t k = 1; k < pts_.size(); ++k)
            if (pts_[k].fixed) {
                simplify(a, k, knots);
                a = k;
            }
        knots.push_back(pts_.size() - 1);
        knots_ = knots;
        // Straight spans stay lines. Curved spans are merged greedily: from each knot, one cubic is
        // fitted over as many following curved spans as the tolerance allows (least squares with the
        // knots' own tangents, so neighbouring pieces stay G1); never more pieces than spans.
        std::vector<std::array<P2, 4>> out;
        for (std::size_t s = 0; s + 1 < knots_.size();) {
            std::array<P2, 4> piece = fitSpan(s);
            std::size_t e = s + 1;
            if (!straightSpan(s))
                for (std::array<P2, 4> longer; e + 1 < knots_.size() && !straightSpan(e) && tangentAt(e).first
                                               && fitOne(s, e + 1, longer);)
                    piece = longer, ++e;
            out.push_back(piece);
            s = e;
        }
        return out;
    }

private:
    struct Pt {
        P2 p;
        bool fixed = false;     // chain end or sharp corner
        bool midpoint = false;  // edge midpoint: preferred place for a knot
    };

    /// Douglas–Peucker on [a, b]: every lattice point in between within tol of the chord.
    /// Appends a and the knots inside (not b).
    void simplify(std::size_t a, std::size_t b, std::vector<std::size_t>& knots) const
    {
        std::vector<std::pair<std::size_t, std::size_t>> stack{{a, b}};
        std::vector<std::size_t> found{a};
        while (!stack.empty()) {
            auto [i, j] = stack.back();
            stack.pop_back();
            if (j <= i + 1) continue;
            double worst = -1, worstCand = -1;
            std::size_t at = i + 1, atCand = 0;
            for (std::size_t k = i + 1; k < j; ++k) {
                const double d = chordDistance(k, i, j);
                if (d > worst) worst = d, at = k;
                if (pts_[k].midpoint && d > worstCand) worstCand = d, atCand = k;
            }
            if (worst <= tol_) continue;
            const std::size_t split = worstCand >= 0 ? atCand : at;
            found.push_back(split);
            stack.push_back({i, split});
            stack.push_back({split, j});
        }
        std::sort(found.begin(), found.end());
        knots.insert(knots.end(), found.begin(), found.end());
    }

    double chordDistance(std::size_t k, std::size_t i, std::size_t j) const
    {
        return distToSegment(pts_[k].p, pts_[i].p, pts_[j].p);
    }

    /// A span along a pixel row or column, or a long slanted line, stays straight; short slanted
    /// collinear bits of a curve's staircase do not, or the curve would show facets.
    bool straightSpan(std::size_t s) const
    {
        const std::size_t i = knots_[s], j = knots_[s + 1];
        const P2 d = pts_[j].p - pts_[i].p;
        const bool axis = d.x == 0 || d.y == 0;
        if (knots_.size() > 2 && norm(d) < (axis ? kMinAxisStraightPx : kMinDiagonalStraightPx)) return false;
        for (std::size_t k = i + 1; k < j; ++k)
            if (chordDistance(k, i, j) > 1e-9) return false;
        return true;
    }

    /// Unit tangent at knot s (Catmull-Rom direction), or none at a corner.
    std::pair<bool, P2> tangentAt(std::size_t s) const
    {
        const std::size_t last = knots_.size() - 1;
        const bool wraps = cyclic_ && (s == 0 || s == last);
        if (!wraps && pts_[knots_[s]].fixed) return {false, {}};
        const std::size_t prevSpan = s == 0 ? last - 1 : s - 1, nextSpan = s == last ? 0 : s;
        // Beside a straight span the curve leaves along it, so the straight run stays G1.
        if (straightSpan(nextSpan) && !straightSpan(prevSpan))
            return {true, unit(pts_[knots_[nextSpan + 1]].p - pts_[knots_[nextSpan]].p)};
        if (straightSpan(prevSpan) && !straightSpan(nextSpan))
            return {true, unit(pts_[knots_[prevSpan + 1]].p - pts_[knots_[prevSpan]].p)};
        const P2 prev = pts_[knots_[prevSpan]].p, here = pts_[knots_[s]].p, next = pts_[knots_[nextSpan + 1]].p;
        const P2 din = unit(here - prev), dout = unit(next - here);
        // Turns sharper than ~60° are corners of the shape, not something to round off.
        if (din.x * dout.x + din.y * dout.y < 0.5) return {false, {}};
        return {true, unit(next - prev)};
    }

    std::array<P2, 4> fitSpan(std::size_t s) const
    {
        const std::size_t i = knots_[s], j = knots_[s + 1];
        const P2 a = pts_[i].p, b = pts_[j].p;
        const std::array<P2, 4> straight{a, a + (b - a) * (1.0 / 3), a + (b - a) * (2.0 / 3), b};
        if (straightSpan(s)) return straight;
        const double len = norm(b - a);
        const P2 chordDir = unit(b - a);
        auto [hasT0, t0] = tangentAt(s);
        auto [hasT1, t1] = tangentAt(s + 1);
        if (!hasT0) t0 = chordDir;
        if (!hasT1) t1 = chordDir;
        const std::array<P2, 4> curve{a, a + t0 * (len / 3), b - t1 * (len / 3), b};
        // Keep the curve only if it stays within the tolerance of the staircase; the chord always does.
        return deviation(curve, i, j) <= tol_ ? curve : straight;
    }

    /// Direction of the data leaving pts_[i] (atStart) or arriving at pts_[j], over a few points, for
    /// an end without a tangent of its own (a chain end or a corner).
    P2 dataDirection(std::size_t i, std::size_t j, bool atStart) const
    {
        const std::size_t m = std::min<std::size_t>(kTangentReach, j - i);
        return atStart ? unit(pts_[i + m].p - pts_[i].p) : unit(pts_[j].p - pts_[j - m].p);
    }

    /// One cubic from knot s to knot e in the manner of Schneider (Graphics Gems I, "An algorithm for
    /// automatically fitting digitized curves"): least squares over chord-length parameters with the
    /// knots' tangents, refined by a few Newton reparameterizations; kept only within tol_ both ways.
    bool fitOne(std::size_t s, std::size_t e, std::array<P2, 4>& out) const
    {
        const std::size_t i = knots_[s], j = knots_[e];
        auto [hasT0, t0] = tangentAt(s);
        auto [hasT1, t1] = tangentAt(e);
        if (!hasT0) t0 = dataDirection(i, j, true);
        if (!hasT1) t1 = dataDirection(i, j, false);
        std::vector<double> u{0};
        for (std::size_t k = i + 1; k <= j; ++k) u.push_back(u.back() + norm(pts_[k].p - pts_[k - 1].p));
        for (double& x : u) x /= u.back();
        for (int attempt = 0; attempt < kReparameterizations; ++attempt) {
            const std::array<P2, 4> c = leastSquares(i, j, u, t0, t1);
            double err = 0;
            for (std::size_t k = i + 1; k < j; ++k) err = std::max(err, norm(bezierAt(c[0], c[1], c[2], c[3], u[k - i]) - pts_[k].p));
            // The error at the parameters bounds the distance from above; the sampled check both ways
            // also catches a curve that bulges between data points.
            if (err <= tol_ && deviation(c, i, j) <= tol_) {
                out = c;
                return true;
            }
            if (err > kReparameterizeWithin * tol_) return false;
            for (std::size_t k = i + 1; k < j; ++k) u[k - i] = newtonStep(c, pts_[k].p, u[k - i]);
        }
        return false;
    }

    std::array<P2, 4> leastSquares(std::size_t i, std::size_t j, const std::vector<double>& u, P2 t0, P2 t1) const
    {
        const P2 a = pts_[i].p, b = pts_[j].p;
        auto dot = [](P2 p, P2 q) { return p.x * q.x + p.y * q.y; };
        double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
        for (std::size_t k = i; k <= j; ++k) {
            const double t = u[k - i], s = 1 - t;
            const double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
            const P2 A0 = t0 * b1, A1 = t1 * (-b2);
            const P2 rest = pts_[k].p - (a * (b0 + b1) + b * (b2 + b3));
            c00 += dot(A0, A0);
            c01 += dot(A0, A1);
            c11 += dot(A1, A1);
            x0 += dot(A0, rest);
            x1 += dot(A1, rest);
        }
        const double det = c00 * c11 - c01 * c01;
        const double len = norm(b - a);
        double alpha0 = std::abs(det) > 1e-12 ? (x0 * c11 - x1 * c01) / det : 0;
        double alpha1 = std::abs(det) > 1e-12 ? (c00 * x1 - c01 * x0) / det : 0;
        // Degenerate or backwards handles: Schneider's fallback, a third of the chord each.
        if (alpha0 < 1e-6 * len || alpha1 < 1e-6 * len) alpha0 = alpha1 = len / 3;
        return {a, a + t0 * alpha0, b - t1 * alpha1, b};
    }

    static double newtonStep(const std::array<P2, 4>& c, P2 d, double t)
    {
        const double s = 1 - t;
        const P2 q = bezierAt(c[0], c[1], c[2], c[3], t) - d;
        const P2 q1 = (c[1] - c[0]) * (3 * s * s) + (c[2] - c[1]) * (6 * s * t) + (c[3] - c[2]) * (3 * t * t);
        const P2 q2 = (c[2] - c[1] * 2 + c[0]) * (6 * s) + (c[3] - c[2] * 2 + c[1]) * (6 * t);
        const double num = q.x * q1.x + q.y * q1.y, den = q1.x * q1.x + q1.y * q1.y + q.x * q2.x + q.y * q2.y;
        return den != 0 ? std::clamp(t - num / den, 0.0, 1.0) : t;
    }

    /// Largest distance between the Bézier and the lattice polyline pts_[i..j], both ways (sampled).
    double deviation(const std::array<P2, 4>& c, std::size_t i, std::size_t j) const
    {
        const int kSamples = std::max(48, static_cast<int>(2 * (j - i)));
        std::vector<P2> samples;
        for (int k = 0; k <= kSamples; ++k) samples.push_back(bezierAt(c[0], c[1], c[2], c[3], double(k) / kSamples));
        double worst = 0;
        for (const P2& q : samples) {
            double best = std::numeric_limits<double>::max();
            for (std::size_t k = i; k < j; ++k) best = std::min(best, distToSegment(q, pts_[k].p, pts_[k + 1].p));
            worst = std::max(worst, best);
        }
        for (std::size_t k = i; k <= j; ++k) {
            double best = std::numeric_limits<double>::max();
            for (std::size_t m = 0; m + 1 < samples.size(); ++m)
                best = std::min(best, distToSegment(pts_[k].p, samples[m], samples[m + 1]));
            worst = std::max(worst, best);
        }
        return worst;
    }

    double tol_;
    bool closed_;
    bool cyclic_ = false;
    std::vector<Pt> pts_;
    std::vector<std::size_t> knots_;
};

/// A piece of one patch's boundary between two lattice vertices: a whole cut, or one straight
/// lattice edge along a fold or the sheet border.
struct BoundaryPiece {
    int from = 0, to = 0;            // lattice vertex ids
    const CutPath* cut = nullptr;    // null: the straight edge a → b
    SheetPoint a, b;
};

CubicSegment straightSegment(SheetPoint a, SheetPoint b)
{
    const double dx = b.x - a.x, dv = b.v - a.v;
    return {a, {a.x + dx / 3, a.v + dv / 3}, {a.x + 2 * dx / 3, a.v + 2 * dv / 3}, b};
}

/// Consecutive straight pieces along one pixel row or column (a cut's straight end and the fold
/// edges beyond it) become one line; curves are kept as they are.
std::vector<CubicSegment> mergeStraightRuns(const std::vector<CubicSegment>& loop)
{
    auto axis = [](const CubicSegment& s) {  // 0 vertical, 1 horizontal, -1 neither
        if (s.p0.x == s.p1.x && s.c0.x == s.p0.x && s.c1.x == s.p0.x) return 0;
        if (s.p0.v == s.p1.v && s.c0.v == s.p0.v && s.c1.v == s.p0.v) return 1;
        return -1;
    };
    auto sameWay = [](const CubicSegment& a, const CubicSegment& b) {
        return (a.p1.x - a.p0.x) * (b.p1.x - b.p0.x) + (a.p1.v - a.p0.v) * (b.p1.v - b.p0.v) > 0;
    };
    std::vector<CubicSegment> out;
    for (const CubicSegment& s : loop) {
        const int a = axis(s);
        if (!out.empty() && a >= 0 && axis(out.back()) == a && sameWay(out.back(), s))
            out.back() = straightSegment(out.back().p0, s.p1);
        else
            out.push_back(s);
    }
    return out;
}

/// Joins the pieces of one patch's boundary into closed loops. Every lattice vertex has an even
/// number of boundary edges of a pixel region, so walking from piece to piece always comes back;
/// which piece is taken at a vertex where four meet does not matter under the even-odd rule.
std::vector<std::vector<CubicSegment>> joinLoops(const std::vector<BoundaryPiece>& pieces)
{
    std::unordered_map<int, std::vector<std::size_t>> at;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        at[pieces[k].from].push_back(k);
        at[pieces[k].to].push_back(k);
    }
    std::vector<std::uint8_t> used(pieces.size(), 0);
    std::vector<std::vector<CubicSegment>> loops;
    for (std::size_t first = 0; first < pieces.size(); ++first) {
        if (used[first]) continue;
        std::vector<CubicSegment> loop;
        const int start = pieces[first].from;
        std::size_t k = first;
        bool forward = true;
        for (;;) {
            used[k] = 1;
            const BoundaryPiece& piece = pieces[k];
            if (piece.cut) {
                const auto& segs = piece.cut->segments;
                if (forward) loop.insert(loop.end(), segs.begin(), segs.end());
                else
                    for (auto it = segs.rbegin(); it != segs.rend(); ++it) loop.push_back({it->p1, it->c1, it->c0, it->p0});
            } else
                loop.push_back(forward ? straightSegment(piece.a, piece.b) : straightSegment(piece.b, piece.a));
            const int here = forward ? piece.to : piece.from;
            if (here == start) break;
            std::size_t next = pieces.size();
            for (std::size_t candidate : at[here])
                if (!used[candidate]) {
                    next = candidate;
                    break;
                }
            if (next == pieces.size()) break;  // cannot happen for a pixel region; keep what was walked
            k = next;
            forward = pieces[k].from == here;
        }
        if (loop.empty()) continue;
        loop.back().p1 = loop.front().p0;
        loops.push_back(mergeStraightRuns(loop));
    }
    return loops;
}

} // namespace

CardOutline outlineOf(const SheetLayout& layout, double toleranceMm)
{
    CardOutline out;
    out.widthMm = layout.card.widthMm;
    out.heightMm = layout.card.heightMm;
    for (const Fold& f : layout.folds) {
        FoldLine line;
        line.a = {f.x0Mm, f.vMm};
        line.b = {f.x1Mm, f.vMm};
        line.kind = f.kind;
        line.verticalPatch = f.verticalPatch;
        line.horizontalPatch = f.horizontalPatch;
        out.folds.push_back(line);
    }
    if (layout.sheet.empty()) return out;

    const Lattice lat(layout);
    const double p = layout.card.pxPerMm;
    const double halfW = layout.card.widthMm / 2;
    const int frontRows = lat.frontRows();
    // Same expressions as Fold::x0Mm and Fold::vMm, so shared lattice points compare equal.
    auto toSheet = [&](P2 q) -> SheetPoint {
        const bool onLatticeX = q.x == std::floor(q.x), onLatticeY = q.y == std::floor(q.y);
        const double x = onLatticeX ? static_cast<int>(q.x) / p - halfW : q.x / p - halfW;
        const double v = onLatticeY ? (frontRows - static_cast<int>(q.y)) / p : (frontRows - q.y) / p;
        return {x, v};
    };
    const double tolPx = std::max(1e-6, toleranceMm * p);
    std::vector<std::pair<int, int>> cutEnds;  // lattice vertex ids of each cut's ends
    for (const Chain& chain : traceChains(lat)) {
        if (chain.vertices.size() < 2) continue;
        ChainFitter fitter(chain, tolPx);
        CutPath path;
        path.closed = chain.closed;
        path.sides[0] = chain.sides[0] == Lattice::kOutside ? -1 : chain.sides[0];
        path.sides[1] = chain.sides[1] == Lattice::kOutside ? -1 : chain.sides[1];
        for (const auto& c : fitter.fit()) path.segments.push_back({toSheet(c[0]), toSheet(c[1]), toSheet(c[2]), toSheet(c[3])});
        // Exactly shared end points between consecutive pieces (and around a loop).
        for (std::size_t k = 0; k + 1 < path.segments.size(); ++k) path.segments[k + 1].p0 = path.segments[k].p1;
        if (path.closed && !path.segments.empty()) path.segments.back().p1 = path.segments.front().p0;
        if (path.segments.empty()) continue;
        const auto& first = chain.vertices.front();
        const auto& last = chain.vertices.back();
        cutEnds.push_back({lat.vertexId(first[0], first[1]), chain.closed ? lat.vertexId(first[0], first[1])
                                                                          : lat.vertexId(last[0], last[1])});
        out.cuts.push_back(std::move(path));
    }

    // Patch regions: each patch's cuts whole, plus its straight lattice edges along folds and the border.
    std::map<int, std::vector<BoundaryPiece>> pieces;
    for (std::size_t k = 0; k < out.cuts.size(); ++k)
        for (int side : out.cuts[k].sides)
            if (side >= 0) pieces[side].push_back({cutEnds[k].first, cutEnds[k].second, &out.cuts[k], {}, {}});
    auto addStraight = [&](int i0, int j0, int dir, std::array<int, 2> sides) {
        const int i1 = i0 + kDi[dir], j1 = j0 + kDj[dir];
        const BoundaryPiece piece{lat.vertexId(i0, j0), lat.vertexId(i1, j1), nullptr,
                                  toSheet({double(i0), double(j0)}), toSheet({double(i1), double(j1)})};
        for (int side : sides)
            if (side >= 0) pieces[side].push_back(piece);
    };
    for (int j = 0; j <= lat.rows(); ++j)
        for (int c = 0; c < lat.cols(); ++c) {
            const auto sides = lat.edgeSides(c, j, 0);
            if (sides[0] != sides[1] && !lat.hcut(c, j)) addStraight(c, j, 0, sides);
        }
    for (int r = 0; r < lat.rows(); ++r)
        for (int i = 0; i <= lat.cols(); ++i) {
            const auto sides = lat.edgeSides(i, r, 1);
            if (sides[0] != sides[1] && !lat.vcut(i, r)) addStraight(i, r, 1, sides);
        }
    for (const auto& [patch, list] : pieces) out.regions.push_back({patch, joinLoops(list)});
    return out;
}

} // namespace origamic
