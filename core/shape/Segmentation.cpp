// From edge maps to segments (thesis §4.1): pieces, erosion of insignificant pieces, growth of the
// survivors over the silhouette, user merges, and per-segment depth (eq. 4.3).

#include "shape/Shape.h"

#include "common/InteriorDistance.h"
#include "shape/ShapeDetail.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

namespace origamic {
namespace detail {

int relabelRasterOrder(LabelMap& labels)
{
    std::int32_t maxLabel = 0;
    for (std::int32_t l : labels.pixels) maxLabel = std::max(maxLabel, l);
    std::vector<std::int32_t> map(static_cast<std::size_t>(maxLabel) + 1, 0);
    std::int32_t next = 0;
    for (std::int32_t& l : labels.pixels) {
        if (l <= 0) {
            l = 0;
            continue;
        }
        std::int32_t& m = map[static_cast<std::size_t>(l)];
        if (m == 0) m = ++next;
        l = m;
    }
    return next;
}

} // namespace detail

namespace {

cv::Mat wrap(const Mask& m) { return cv::Mat(m.height, m.width, CV_8U, const_cast<std::uint8_t*>(m.data())); }

// Distance of each labelled pixel to its label's outline (pixels with another label, or the image
// edge, among their 8 neighbours), over the bounding box of the labels only.
InteriorDistance labelInteriorDistance(const LabelMap& labels)
{
    int minX = labels.width, minY = labels.height, maxX = -1, maxY = -1;
    for (int y = 0; y < labels.height; ++y) {
        const std::int32_t* row = labels.data() + labels.index(0, y);
        for (int x = 0; x < labels.width; ++x)
            if (row[x]) {
                minX = std::min(minX, x);
                maxX = std::max(maxX, x);
                minY = std::min(minY, y);
                maxY = std::max(maxY, y);
            }
    }
    return interiorDistance(labels, minX, minY, maxX, maxY, Neighbourhood::Eight);
}

} // namespace

int splitPieces(const Mask& coverage, const Mask& edgesA, const Mask& edgesB, LabelMap& pieces)
{
    Mask free(coverage.width, coverage.height, 0);
    for (std::size_t i = 0; i < coverage.pixels.size(); ++i)
        free.pixels[i] = coverage.pixels[i] && !edgesA.pixels[i] && !edgesB.pixels[i];
    pieces = LabelMap(coverage.width, coverage.height, 0);
    if (coverage.empty()) return 0;
    cv::Mat labels(coverage.height, coverage.width, CV_32S, pieces.data());
    cv::connectedComponents(wrap(free), labels, 4, CV_32S);
    // OpenCV's label order depends on the algorithm it picks; raster order keeps results stable.
    return detail::relabelRasterOrder(pieces);
}

int erodeAndGrow(const LabelMap& pieces, const Mask& coverage, int radiusPx, LabelMap& segments, int* survivors)
{
    const int W = coverage.width, H = coverage.height;
    segments = LabelMap(W, H, 0);
    if (survivors) *survivors = 0;
    if (coverage.empty()) return 0;

    std::int32_t pieceCount = 0;
    for (std::int32_t l : pieces.pixels) pieceCount = std::max(pieceCount, l);
    std::vector<int> size(static_cast<std::size_t>(pieceCount) + 1, 0);
    for (std::int32_t l : pieces.pixels)
        if (l > 0) ++size[static_cast<std::size_t>(l)];

    // A piece survives an erosion with a disc of radius r (as cv::erode with a (2r+1) disc) iff some
    // pixel lies at least r from its outline, i.e. at least r + 1 from any other pixel.
    std::vector<char> survives(static_cast<std::size_t>(pieceCount) + 1, radiusPx <= 0 ? 1 : 0);
    survives[0] = 0;
    if (radiusPx > 0) {
        const InteriorDistance dist = labelInteriorDistance(pieces);
        for (int y = 0; y < dist.dist.height; ++y) {
            const float* d = dist.dist.data() + dist.dist.index(0, y);
            const std::int32_t* l = pieces.data() + pieces.index(dist.x0, dist.y0 + y);
            for (int x = 0; x < dist.dist.width; ++x)
                if (l[x] > 0 && d[x] >= float(radiusPx) - 1e-3f) survives[static_cast<std::size_t>(l[x])] = 1;
        }
    }
    int surviving = 0;
    for (std::size_t l = 1; l < survives.size(); ++l) surviving += survives[l];
    if (survivors) *survivors = surviving;

    // Every silhouette component needs a seed: without survivors it keeps its largest piece.
    LabelMap components(W, H, 0);
    cv::Mat compMat(H, W, CV_32S, components.data());
    cv::connectedComponents(wrap(coverage), compMat, 8, CV_32S);
    const int componentCount = detail::relabelRasterOrder(components);
    std::vector<char> componentSeeded(static_cast<std::size_t>(componentCount) + 1, 0);
    std::vector<std::int32_t> bestPiece(static_cast<std::size_t>(componentCount) + 1, 0);
    std::vector<std::int32_t> firstPixel(static_cast<std::size_t>(componentCount) + 1, -1);
    for (std::size_t i = 0; i < pieces.pixels.size(); ++i) {
        const std::int32_t c = components.pixels[i];
        if (c == 0) continue;
        const auto ci = static_cast<std::size_t>(c);
        if (firstPixel[ci] < 0) firstPixel[ci] = static_cast<std::int32_t>(i);
        const std::int32_t p = pieces.pixels[i];
        if (p <= 0) continue;
        if (survives[static_cast<std::size_t>(p)]) componentSeeded[ci] = 1;
        const std::int32_t b = bestPiece[ci];
        if (b == 0 || size[static_cast<std::size_t>(p)] > size[static_cast<std::size_t>(b)] ||
            (size[static_cast<std::size_t>(p)] == size[static_cast<std::size_t>(b)] && p < b))
            bestPiece[ci] = p;
    }
    std::vector<std::int32_t> extraSeedPixel;  // Components made only of edge pixels.
    for (int c = 1; c <= componentCount; ++c) {
        const auto ci = static_cast<std::size_t>(c);
        if (componentSeeded[ci]) continue;
        if (bestPiece[ci] > 0) survives[static_cast<std::size_t>(bestPiece[ci])] = 1;
        else extraSeedPixel.push_back(firstPixel[ci]);
    }

    // Seeds: surviving pieces keep all their pixels.
    constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max();
    std::vector<std::int32_t> dist(pieces.pixels.size(), kInf);
    for (std::size_t i = 0; i < pieces.pixels.size(); ++i) {
        const std::int32_t p = pieces.pixels[i];
        if (p > 0 && coverage.pixels[i] && survives[static_cast<std::size_t>(p)]) {
            segments.pixels[i] = p;
            dist[i] = 0;
        }
    }
    std::int32_t nextLabel = pieceCount;
    for (std::int32_t i : extraSeedPixel) {
        segments.pixels[static_cast<std::size_t>(i)] = ++nextLabel;
        dist[static_cast<std::size_t>(i)] = 0;
    }

    // Geodesic growth inside the silhouette: Dijkstra with chamfer weights 5 (side) and 7
    // (diagonal) over a ring of buckets (Dial), so fronts advance round and ties break in a fixed order.
    constexpr int kSide = 5, kDiag = 7, kRing = kDiag + 1;
    const int offX[8] = {1, -1, 0, 0, 1, -1, 1, -1};
    const int offY[8] = {0, 0, 1, -1, 1, 1, -1, -1};
    const int cost[8] = {kSide, kSide, kSide, kSide, kDiag, kDiag, kDiag, kDiag};
    std::vector<std::vector<std::int32_t>> ring(kRing);
    std::size_t pending = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::size_t i = coverage.index(x, y);
            if (dist[i] != 0) continue;
            bool frontier = false;  // Only seed pixels next to unlabelled silhouette pixels can spread.
            for (int k = 0; k < 8 && !frontier; ++k) {
                const int nx = x + offX[k], ny = y + offY[k];
                if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
                const std::size_t j = coverage.index(nx, ny);
                frontier = coverage.pixels[j] && dist[j] == kInf;
            }
            if (frontier) {
                ring[0].push_back(static_cast<std::int32_t>(i));
                ++pending;
            }
        }
    for (std::int32_t d = 0; pending > 0; ++d) {
        auto& bucket = ring[static_cast<std::size_t>(d % kRing)];
        for (std::size_t b = 0; b < bucket.size(); ++b) {
            const std::int32_t i = bucket[b];
            if (dist[static_cast<std::size_t>(i)] != d) continue;  // A stale entry: reached cheaper later.
            const int x = i % W, y = i / W;
            for (int k = 0; k < 8; ++k) {
                const int nx = x + offX[k], ny = y + offY[k];
                if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
                const std::size_t j = coverage.index(nx, ny);
                if (!coverage.pixels[j]) continue;
                const std::int32_t nd = d + cost[k];
                if (nd < dist[j]) {
                    dist[j] = nd;
                    segments.pixels[j] = segments.pixels[static_cast<std::size_t>(i)];
                    ring[static_cast<std::size_t>(nd % kRing)].push_back(static_cast<std::int32_t>(j));
                    ++pending;
                }
            }
        }
        pending -= bucket.size();
        bucket.clear();
    }
    return detail::relabelRasterOrder(segments);
}

int splitByDepthBands(const LabelMap& segments, const FloatMap& distanceMm, float farthestMm, double bandMm,
                      double pxPerMm, LabelMap& pieces)
{
    const int W = segments.width, H = segments.height;
    pieces = LabelMap(W, H, 0);
    if (bandMm <= 0) {
        pieces = segments;
        return detail::relabelRasterOrder(pieces);
    }
    std::int32_t count = 0;
    for (std::int32_t l : segments.pixels) count = std::max(count, l);
    // A segment is banded only when its depths span more than a band between the 5th and 95th
    // percentiles: a few rim pixels turning away must not split a flat part.
    std::vector<std::vector<float>> depths(static_cast<std::size_t>(count) + 1);
    for (std::size_t i = 0; i < segments.pixels.size(); ++i)
        if (segments.pixels[i] > 0) depths[static_cast<std::size_t>(segments.pixels[i])].push_back(distanceMm.pixels[i]);
    std::vector<char> banded(depths.size(), 0);
    for (std::size_t l = 1; l < depths.size(); ++l) {
        auto& d = depths[l];
        if (d.size() < 2) continue;
        const auto at = [&](double q) {
            auto it = d.begin() + static_cast<std::ptrdiff_t>(q * double(d.size() - 1));
            std::nth_element(d.begin(), it, d.end());
            return *it;
        };
        banded[l] = at(0.95) - at(0.05) > bandMm;
        d = {};
    }
    // Bands are counted from the farthest point, so neighbouring segments share their boundaries.
    const auto key = [&](std::size_t i) -> std::int64_t {
        const std::int32_t l = segments.pixels[i];
        if (!banded[static_cast<std::size_t>(l)]) return std::int64_t(l) << 20;
        return (std::int64_t(l) << 20) + 1 + static_cast<std::int64_t>(std::floor((distanceMm.pixels[i] - farthestMm) / bandMm));
    };
    std::int32_t next = 0;
    std::vector<std::int32_t> stack;
    std::vector<std::int64_t> bandOf(1, 0);  // per piece, its key: the band it was cut from
    for (std::size_t start = 0; start < segments.pixels.size(); ++start) {
        if (segments.pixels[start] <= 0 || pieces.pixels[start] != 0) continue;
        const std::int64_t k = key(start);
        pieces.pixels[start] = ++next;
        bandOf.push_back(k);
        stack.assign(1, static_cast<std::int32_t>(start));
        while (!stack.empty()) {
            const std::int32_t i = stack.back();
            stack.pop_back();
            const int x = i % W, y = i / W;
            const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
            for (int n = 0; n < 4; ++n) {
                if (nx[n] < 0 || ny[n] < 0 || nx[n] >= W || ny[n] >= H) continue;
                const std::size_t j = segments.index(nx[n], ny[n]);
                if (segments.pixels[j] <= 0 || pieces.pixels[j] != 0 || key(j) != k) continue;
                pieces.pixels[j] = next;
                stack.push_back(static_cast<std::int32_t>(j));
            }
        }
    }
    // A band piece too small to be a layer of its own (1 % of the silhouette), thinner than a band
    // (a rim where the surface turns more than 45° from the view), or a ring around a neighbouring
    // band, rejoins the neighbouring band with the longest shared border: bands are to keep parts at
    // their depths (a head behind a body, a snout in front of a face), not to add slivers or contour
    // rings that need strips.
    std::vector<float> radius(static_cast<std::size_t>(next) + 1, 0.0f);
    {
        const InteriorDistance dist = labelInteriorDistance(pieces);
        for (int y = 0; y < dist.dist.height; ++y)
            for (int x = 0; x < dist.dist.width; ++x) {
                const std::int32_t l = pieces.at(dist.x0 + x, dist.y0 + y);
                if (l > 0) radius[static_cast<std::size_t>(l)] = std::max(radius[static_cast<std::size_t>(l)], dist.dist.at(x, y));
            }
    }
    const float minRadius = static_cast<float>(0.5 * bandMm * pxPerMm);
    std::vector<long> size(static_cast<std::size_t>(next) + 1, 0);
    long silhouette = 0;
    for (std::size_t i = 0; i < pieces.pixels.size(); ++i)
        if (pieces.pixels[i] > 0) {
            ++size[static_cast<std::size_t>(pieces.pixels[i])];
            ++silhouette;
        }
    std::map<std::pair<std::int32_t, std::int32_t>, long> border;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::int32_t a = pieces.at(x, y);
            if (a <= 0) continue;
            for (const auto& [u, v] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
                if (u >= W || v >= H) continue;
                const std::int32_t b = pieces.at(u, v);
                if (b > 0 && b != a && segments.at(x, y) == segments.at(u, v)) ++border[{std::min(a, b), std::max(a, b)}];
            }
        }
    // Each piece's outline length, in pixel edges: a band whose border with one neighbour is most
    // of its outline is a ring around that neighbour, not a part of its own.
    std::vector<long> perimeter(static_cast<std::size_t>(next) + 1, 0);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::int32_t a = pieces.at(x, y);
            if (a <= 0) continue;
            for (const auto& [u, v] : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1}, std::pair{x, y - 1}})
                if (u < 0 || v < 0 || u >= W || v >= H || pieces.at(u, v) != a) ++perimeter[static_cast<std::size_t>(a)];
        }
    constexpr double maxShare = 0.45;  // more than this of its outline on one neighbour: a ring
    std::vector<std::int32_t> root(static_cast<std::size_t>(next) + 1);
    std::iota(root.begin(), root.end(), 0);
    const auto find = [&](std::int32_t a) {
        while (root[static_cast<std::size_t>(a)] != a) {
            root[static_cast<std::size_t>(a)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(a)])];
            a = root[static_cast<std::size_t>(a)];
        }
        return a;
    };
    // Per piece, its border with each neighbouring piece, kept up as pieces rejoin: the borders are
    // read once, not once per piece (bands thinner than a pixel make a piece of every pixel).
    std::vector<std::map<std::int32_t, long>> adjacent(static_cast<std::size_t>(next) + 1);
    for (const auto& [pair, n] : border) {
        adjacent[static_cast<std::size_t>(pair.first)][pair.second] += n;
        adjacent[static_cast<std::size_t>(pair.second)][pair.first] += n;
    }
    const long minPiece = std::max(1L, silhouette / 100);
    const long minCap = std::max(1L, silhouette / 20);
    std::vector<std::int32_t> order(static_cast<std::size_t>(next));
    std::iota(order.begin(), order.end(), 1);
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        return size[static_cast<std::size_t>(a)] < size[static_cast<std::size_t>(b)];
    });
    for (std::int32_t p : order) {
        const std::int32_t r = find(p);
        if (r != p) continue;
        std::map<std::int32_t, long>& around = adjacent[static_cast<std::size_t>(r)];
        std::int32_t best = 0;
        long shared = 0;
        for (const auto& [q, n] : around)
            if (best == 0 || n > shared) {
                best = q;
                shared = n;
            }
        if (best == 0) continue;
        // A cap, in front of every band around it and big enough to read as a part (a snout, a
        // cheek), is a part of its own, not a ring: a strip can hold it once its neighbours stand.
        bool cap = size[static_cast<std::size_t>(r)] >= minCap;
        for (const auto& [q, n] : around) cap = cap && bandOf[static_cast<std::size_t>(q)] < bandOf[static_cast<std::size_t>(r)];
        const bool ring = !cap && shared > maxShare * perimeter[static_cast<std::size_t>(r)];
        if (!ring && size[static_cast<std::size_t>(r)] >= minPiece && radius[static_cast<std::size_t>(r)] >= minRadius) continue;
        perimeter[static_cast<std::size_t>(best)] += perimeter[static_cast<std::size_t>(r)] - 2 * shared;
        root[static_cast<std::size_t>(r)] = best;
        size[static_cast<std::size_t>(best)] += size[static_cast<std::size_t>(r)];
        radius[static_cast<std::size_t>(best)] = std::max(radius[static_cast<std::size_t>(best)], radius[static_cast<std::size_t>(r)]);
        std::map<std::int32_t, long>& into = adjacent[static_cast<std::size_t>(best)];
        into.erase(r);
        for (const auto& [q, n] : around) {
            if (q == best) continue;
            into[q] += n;
            std::map<std::int32_t, long>& other = adjacent[static_cast<std::size_t>(q)];
            other.erase(r);
            other[best] += n;
        }
        around.clear();
    }
    for (std::int32_t& l : pieces.pixels)
        if (l > 0) l = find(l);
    return detail::relabelRasterOrder(pieces);
}

namespace {

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int a)
    {
        while (parent[static_cast<std::size_t>(a)] != a) {
            parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
            a = parent[static_cast<std::size_t>(a)];
        }
        return a;
    }
    void unite(int a, int b)
    {
        a = find(a);
        b = find(b);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
};

std::string describePoint(std::size_t index, const Vec2& p)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "point %zu (%.1f, %.1f mm)", index + 1, p.x, p.y);
    return buf;
}

} // namespace

int applyMerges(const LabelMap& segments, const std::vector<MergeGroup>& groups, const CardSpec& card,
                LabelMap& merged, std::vector<MergeNote>& notes)
{
    const int W = segments.width, H = segments.height;
    merged = segments;
    std::int32_t maxLabel = 0;
    for (std::int32_t l : segments.pixels) maxLabel = std::max(maxLabel, l);
    if (groups.empty()) return detail::relabelRasterOrder(merged);

    // Pairs of segments with 8-adjacent pixels (each pair once, smaller label first).
    std::set<std::pair<int, int>> adjacent;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int l = segments.at(x, y);
            if (l == 0) continue;
            const int nx[4] = {x + 1, x - 1, x, x + 1}, ny[4] = {y, y + 1, y + 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (!segments.contains(nx[k], ny[k])) continue;
                const int m = segments.at(nx[k], ny[k]);
                if (m != 0 && m != l) adjacent.insert({std::min(l, m), std::max(l, m)});
            }
        }

    // The segment under a card point; outside the silhouette, the nearest segment pixel within 2 mm.
    const int snapPx = static_cast<int>(std::ceil(2.0 * card.pxPerMm));
    auto labelAt = [&](const Vec2& p) -> int {
        const Vec2 f = card.cardToPixel(p.x, p.y);
        // Farther off the raster than the snap reaches (or not a number): no segment, and no
        // pixel arithmetic on a coordinate that would overflow.
        const auto off = [&](double v, int size) { return !(v >= -snapPx - 1.0 && v <= size + snapPx + 1.0); };
        if (off(f.x, W) || off(f.y, H)) return 0;
        const long cx = std::lround(f.x), cy = std::lround(f.y);
        if (cx >= 0 && cy >= 0 && cx < W && cy < H && segments.at(int(cx), int(cy)) != 0)
            return segments.at(int(cx), int(cy));
        double best = std::numeric_limits<double>::infinity();
        int label = 0;
        const double limit = 2.0 * card.pxPerMm;
        for (long y = std::max(0L, cy - snapPx); y <= std::min<long>(H - 1, cy + snapPx); ++y)
            for (long x = std::max(0L, cx - snapPx); x <= std::min<long>(W - 1, cx + snapPx); ++x) {
                const int l = segments.at(int(x), int(y));
                if (l == 0) continue;
                const double d2 = double(x - cx) * double(x - cx) + double(y - cy) * double(y - cy);
                if (d2 <= limit * limit && d2 < best) {
                    best = d2;
                    label = l;
                }
            }
        return label;
    };

    UnionFind uf(maxLabel + 1);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const MergeGroup& group = groups[g];
        std::vector<int> pointRoot(group.size(), 0);
        for (std::size_t i = 0; i < group.size(); ++i) {
            const int l = labelAt(group[i]);
            if (l == 0) {
                notes.push_back({static_cast<int>(g), describePoint(i, group[i]) +
                                                          " lies outside the silhouette (more than 2 mm away); ignored"});
                continue;
            }
            pointRoot[i] = uf.find(l);
        }
        // Connected parts of the group's (already merged) segments under adjacency.
        std::vector<int> roots;
        for (int r : pointRoot)
            if (r != 0 && std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
        if (roots.size() < 2) continue;
        UnionFind part(maxLabel + 1);
        for (const auto& [a, b] : adjacent) {
            const int ra = uf.find(a), rb = uf.find(b);
            if (ra != rb && std::find(roots.begin(), roots.end(), ra) != roots.end() &&
                std::find(roots.begin(), roots.end(), rb) != roots.end())
                part.unite(ra, rb);
        }
        const int firstPart = part.find(roots.front());
        for (std::size_t i = 0; i < group.size(); ++i)
            if (pointRoot[i] != 0 && part.find(pointRoot[i]) != firstPart)
                notes.push_back({static_cast<int>(g), describePoint(i, group[i]) +
                                                          " is in a segment that is not a neighbour of the group's "
                                                          "first segment; its connected part was merged on its own"});
        // Unite every root with its part's representative (part.find gives the smallest root in the part).
        for (int r : roots) uf.unite(r, part.find(r));
    }
    for (std::int32_t& l : merged.pixels)
        if (l > 0) l = uf.find(l);
    return detail::relabelRasterOrder(merged);
}

std::vector<Segment> describeSegments(const LabelMap& segments, const FloatMap& remappedDepth, const CardSpec& card)
{
    std::int32_t n = 0;
    for (std::int32_t l : segments.pixels) n = std::max(n, l);
    std::vector<Segment> info(static_cast<std::size_t>(n));
    if (n == 0) return info;
    std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
    std::vector<float> bestDist(static_cast<std::size_t>(n), -1.0f);
    std::vector<std::pair<int, int>> bestPixel(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < info.size(); ++i) {
        info[i].label = static_cast<int>(i) + 1;
        info[i].bboxX0 = segments.width;
        info[i].bboxY0 = segments.height;
        info[i].bboxX1 = -1;
        info[i].bboxY1 = -1;
    }
    const InteriorDistance dist = labelInteriorDistance(segments);
    for (int y = dist.y0; y < dist.y0 + dist.dist.height; ++y) {
        const float* d = dist.dist.data() + dist.dist.index(0, y - dist.y0);
        for (int x = dist.x0; x < dist.x0 + dist.dist.width; ++x) {
            const std::size_t idx = segments.index(x, y);
            const std::int32_t l = segments.pixels[idx];
            if (l <= 0) continue;
            const auto s = static_cast<std::size_t>(l - 1);
            Segment& seg = info[s];
            ++seg.pixelCount;
            sum[s] += remappedDepth.pixels[idx];  // Eq. 4.3 numerator: sum of C'_d over the segment.
            seg.bboxX0 = std::min(seg.bboxX0, x);
            seg.bboxY0 = std::min(seg.bboxY0, y);
            seg.bboxX1 = std::max(seg.bboxX1, x);
            seg.bboxY1 = std::max(seg.bboxY1, y);
            if (d[x - dist.x0] > bestDist[s]) {
                bestDist[s] = d[x - dist.x0];
                bestPixel[s] = {x, y};
            }
        }
    }
    for (std::size_t s = 0; s < info.size(); ++s) {
        if (info[s].pixelCount > 0) info[s].meanDepth = sum[s] / info[s].pixelCount;  // Eq. 4.3.
        info[s].anchorMm = card.pixelToCard(bestPixel[s].first, bestPixel[s].second);
    }
    return info;
}

} // namespace origamic
