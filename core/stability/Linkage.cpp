// First-order rigidity of the side-view hinge linkage (GEOMETRY.md, "Stability is rigidity").
#include "stability/Stability.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace origamic {

namespace {

constexpr double kSamePointMm = 1e-9;       // two folds of one pair closer than this are one hinge
constexpr double kRankTolerance = 1e-9;     // singular values below this · σ_max count as zero
constexpr double kMovingTolerance = 1e-7;   // a unit-norm mode component above this is a motion
constexpr double kClearlyFullRank = 1e-6;   // pivoted-QR pivots this far above zero need no SVD

struct NullSpace {
    int rank = 0;
    Eigen::MatrixXd basis;  // orthonormal columns spanning the kernel
};

/// Rank and kernel of `a`. Tall matrices go through QR first: R has the same singular values and
/// right singular vectors as `a`, and the SVD then works on a square matrix only.
NullSpace nullSpaceOf(const Eigen::MatrixXd& a)
{
    const Eigen::Index n = a.cols();
    NullSpace out;
    if (a.rows() == 0 || n == 0) {
        out.basis = Eigen::MatrixXd::Identity(n, n);
        return out;
    }
    Eigen::MatrixXd m;
    if (a.rows() >= n) {
        // Pivoted QR: when every pivot is far above the SVD's threshold the block is certainly of
        // full rank and the SVD is skipped; otherwise the SVD decides on R, which has a's singular values.
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
        const Eigen::VectorXd pivots = qr.matrixQR().diagonal().cwiseAbs();
        if (pivots.minCoeff() > kClearlyFullRank * pivots.maxCoeff()) {
            out.rank = static_cast<int>(n);
            out.basis = Eigen::MatrixXd(n, 0);
            return out;
        }
        m = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    } else {
        m = a;
    }
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double threshold = kRankTolerance * (s.size() > 0 ? s(0) : 0.0);
    for (Eigen::Index i = 0; i < s.size(); ++i)
        if (s(i) > threshold && s(i) > 0) ++out.rank;
    out.basis = svd.matrixV().rightCols(n - out.rank);
    return out;
}

/// Union-find over patch ids; the root names a rigid cluster.
class Clusters {
public:
    explicit Clusters(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int i)
    {
        while (parent_[static_cast<std::size_t>(i)] != i) {
            parent_[static_cast<std::size_t>(i)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(i)])];
            i = parent_[static_cast<std::size_t>(i)];
        }
        return i;
    }
    bool unite(int a, int b)
    {
        a = find(a);
        b = find(b);
        if (a == b) return false;
        parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        return true;
    }

private:
    std::vector<int> parent_;
};

constexpr double kClearlyApart = 1e-6;  // scaled units: merges need a margin the SVD threshold would also see

/// Grows rigid clusters by two exact first-order facts, so the SVD only sees what is left:
/// two bodies pinned at two distinct points are one rigid body, and three bodies pinned pairwise
/// at three non-collinear points (a triangle) are one rigid body. Near-degenerate cases are left to
/// the SVD. Points are in scaled units.
void growRigidClusters(Clusters& clusters, const std::vector<Hinge>& pins)
{
    using Point = std::pair<double, double>;
    for (bool changed = true; changed;) {
        changed = false;
        // Distinct pin points between every two clusters.
        std::map<int, std::map<int, std::vector<Point>>> around;
        for (const Hinge& h : pins) {
            const int a = clusters.find(h.a), b = clusters.find(h.b);
            if (a == b) continue;
            for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
                std::vector<Point>& pts = around[x][y];
                const bool known = std::any_of(pts.begin(), pts.end(), [&](const Point& q) {
                    return std::hypot(q.first - h.z, q.second - h.y) <= kClearlyApart;
                });
                if (!known) pts.push_back({h.z, h.y});
            }
        }
        for (const auto& [a, next] : around)
            for (const auto& [b, ab] : next) {
                if (b <= a) continue;
                if (ab.size() >= 2) {
                    changed = clusters.unite(a, b) || changed;
                    continue;
                }
                // A triangle a–b–c: the pins a–c and b–c off the line through the pin a–b.
                for (const auto& [c, ac] : next) {
                    if (c == b) continue;
                    const auto bc = around[b].find(c);
                    if (bc == around[b].end()) continue;
                    const Point p = ab[0], q = ac[0], r = bc->second[0];
                    const double cross = (q.first - p.first) * (r.second - p.second) - (q.second - p.second) * (r.first - p.first);
                    if (std::abs(cross) <= kClearlyApart) continue;
                    const bool merged = clusters.unite(a, b);
                    changed = clusters.unite(a, c) || merged || changed;
                    break;
                }
            }
    }
}

} // namespace

std::vector<Hinge> distinctHinges(const std::vector<Hinge>& hinges)
{
    std::vector<Hinge> out;
    std::map<std::pair<int, int>, std::vector<std::size_t>> byPair;  // unordered pair → indices into out
    for (const Hinge& h : hinges) {
        std::vector<std::size_t>& seen = byPair[{std::min(h.a, h.b), std::max(h.a, h.b)}];
        const bool duplicate = std::any_of(seen.begin(), seen.end(), [&](std::size_t i) {
            return std::abs(out[i].z - h.z) <= kSamePointMm && std::abs(out[i].y - h.y) <= kSamePointMm;
        });
        if (duplicate) continue;
        seen.push_back(out.size());
        out.push_back(h);
    }
    return out;
}

LinkageResult analyseLinkage(int patchCount, const std::vector<int>& fixed, const std::vector<Hinge>& hinges)
{
    if (patchCount < 0) throw std::invalid_argument("analyseLinkage: negative patch count");
    const auto n = static_cast<std::size_t>(patchCount);
    auto inRange = [&](int p) { return p >= 0 && p < patchCount; };
    std::vector<char> isFixed(n, 0);
    for (int f : fixed) {
        if (!inRange(f)) throw std::invalid_argument("analyseLinkage: fixed patch " + std::to_string(f) + " out of range");
        isFixed[static_cast<std::size_t>(f)] = 1;
    }
    for (const Hinge& h : hinges)
        if (!inRange(h.a) || !inRange(h.b))
            throw std::invalid_argument("analyseLinkage: hinge between patches " + std::to_string(h.a) + " and "
                                        + std::to_string(h.b) + " out of range");

    // Hinges of a bar to itself or between two held patches constrain nothing: they add no rows.
    std::vector<Hinge> active;
    double scale = 0;
    for (const Hinge& h : distinctHinges(hinges)) {
        if (h.a == h.b || (isFixed[static_cast<std::size_t>(h.a)] && isFixed[static_cast<std::size_t>(h.b)])) continue;
        active.push_back(h);
        scale = std::max({scale, std::abs(h.z), std::abs(h.y)});
    }
    if (!(scale > 0)) scale = 1;

    LinkageResult result;
    result.lengthScaleMm = scale;
    result.constraintRows = 2 * static_cast<int>(active.size());

    // Rigid clusters first: the held patches are one cluster, and exact merges shrink the matrix.
    std::vector<Hinge> scaled = active;
    for (Hinge& h : scaled) {
        h.z /= scale;
        h.y /= scale;
    }
    Clusters clusters(n);
    for (int f : fixed) clusters.unite(f, fixed.front());
    growRigidClusters(clusters, scaled);
    const int held = fixed.empty() ? -1 : clusters.find(fixed.front());

    // Bodies of the reduced linkage: one per cluster that is not held. Bodies joined by hinges
    // form independent blocks: one small SVD each instead of one big one.
    std::vector<int> bodyOfRoot(n, -1);
    std::vector<std::vector<int>> patchesOfBody;
    for (std::size_t p = 0; p < n; ++p) {
        if (isFixed[p]) continue;
        ++result.freePatches;
        const int root = clusters.find(static_cast<int>(p));
        if (root == held) continue;
        if (bodyOfRoot[static_cast<std::size_t>(root)] < 0) {
            bodyOfRoot[static_cast<std::size_t>(root)] = static_cast<int>(patchesOfBody.size());
            patchesOfBody.emplace_back();
        }
        patchesOfBody[static_cast<std::size_t>(bodyOfRoot[static_cast<std::size_t>(root)])].push_back(static_cast<int>(p));
    }
    auto bodyOf = [&](int patch) { return bodyOfRoot[static_cast<std::size_t>(clusters.find(patch))]; };  // −1 = held
    std::vector<Hinge> reduced;  // hinges between bodies (−1 = held), one per body pair and point
    {
        std::vector<Hinge> between;
        for (const Hinge& h : scaled) {
            const int a = bodyOf(h.a), b = bodyOf(h.b);
            if (a != b) between.push_back({a, b, h.z, h.y});
        }
        reduced = distinctHinges(between);
    }
    Clusters blocksOfBodies(patchesOfBody.size());
    for (const Hinge& h : reduced)
        if (h.a >= 0 && h.b >= 0) blocksOfBodies.unite(h.a, h.b);
    std::vector<int> blockOfRoot(patchesOfBody.size(), -1), column(patchesOfBody.size(), 0);
    std::vector<std::vector<int>> blocks;  // bodies per block
    for (std::size_t b = 0; b < patchesOfBody.size(); ++b) {
        const auto root = static_cast<std::size_t>(blocksOfBodies.find(static_cast<int>(b)));
        if (blockOfRoot[root] < 0) {
            blockOfRoot[root] = static_cast<int>(blocks.size());
            blocks.emplace_back();
        }
        std::vector<int>& block = blocks[static_cast<std::size_t>(blockOfRoot[root])];
        column[b] = 3 * static_cast<int>(block.size());
        block.push_back(static_cast<int>(b));
    }
    auto blockOf = [&](int body) { return blockOfRoot[static_cast<std::size_t>(blocksOfBodies.find(body))]; };
    std::vector<std::vector<const Hinge*>> hingesOfBlock(blocks.size());
    for (const Hinge& h : reduced) hingesOfBlock[static_cast<std::size_t>(blockOf(h.a >= 0 ? h.a : h.b))].push_back(&h);

    std::vector<char> moves(n, 0);
    int reducedRank = 0;
    for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
        const std::vector<int>& bodies = blocks[bi];
        const auto cols = static_cast<Eigen::Index>(3 * bodies.size());
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * hingesOfBlock[bi].size()), cols);
        Eigen::Index row = 0;
        for (const Hinge* h : hingesOfBlock[bi]) {
            // Velocity of (z, y) on a bar is (u − ω·y, w + ω·z); bar a's minus bar b's must vanish.
            auto add = [&](int body, double sign) {
                if (body < 0) return;
                const Eigen::Index c = column[static_cast<std::size_t>(body)];
                a(row, c) += sign;
                a(row, c + 2) -= sign * h->y;
                a(row + 1, c + 1) += sign;
                a(row + 1, c + 2) += sign * h->z;
            };
            add(h->a, 1);
            add(h->b, -1);
            row += 2;
        }
        const NullSpace ns = nullSpaceOf(a);
        reducedRank += ns.rank;
        if (ns.basis.cols() == 0) continue;
        // Every patch of a cluster moves with its cluster: expand, then make the modes orthonormal again.
        std::vector<std::pair<int, Eigen::Index>> patchColumn;  // patch, column of its body
        for (int body : bodies)
            for (int p : patchesOfBody[static_cast<std::size_t>(body)]) patchColumn.push_back({p, column[static_cast<std::size_t>(body)]});
        Eigen::MatrixXd expanded(static_cast<Eigen::Index>(3 * patchColumn.size()), ns.basis.cols());
        for (std::size_t i = 0; i < patchColumn.size(); ++i)
            expanded.middleRows(static_cast<Eigen::Index>(3 * i), 3) = ns.basis.middleRows(patchColumn[i].second, 3);
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(expanded);
        const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(expanded.rows(), expanded.cols());
        for (Eigen::Index k = 0; k < basis.cols(); ++k) {
            std::vector<std::array<double, 3>> mode(n, {0.0, 0.0, 0.0});
            for (std::size_t i = 0; i < patchColumn.size(); ++i) {
                const auto p = static_cast<std::size_t>(patchColumn[i].first);
                const auto c = static_cast<Eigen::Index>(3 * i);
                const double dz = basis(c, k), dy = basis(c + 1, k), dt = basis(c + 2, k);
                mode[p] = {dz, dy, dt / scale};
                if (std::max({std::abs(dz), std::abs(dy), std::abs(dt)}) > kMovingTolerance) moves[p] = 1;
            }
            result.modes.push_back(std::move(mode));
        }
    }
    // Merges remove exactly the freedoms they prove absent, so the full matrix has this rank.
    result.rank = 3 * result.freePatches - (3 * static_cast<int>(patchesOfBody.size()) - reducedRank);
    result.degreesOfFreedom = 3 * result.freePatches - result.rank;
    for (std::size_t p = 0; p < n; ++p)
        if (moves[p]) result.moving.push_back(static_cast<int>(p));
    return result;
}

} // namespace origamic
