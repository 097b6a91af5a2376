// Segments → layers (thesis §4.2): initialization (eq. 4.3), refinement by merging parentless
// layers (§4.2.2), user edits by card point, and depth quantization (eqs. 4.4/4.5, paper eq. 4).

#include "layers/Layers.h"

#include "common/Error.h"
#include "common/InteriorDistance.h"


#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace origamic {

const char* depthModeName(DepthMode mode)
{
    return mode == DepthMode::Rank ? "rank" : mode == DepthMode::Measured ? "measured" : "longest-path";
}

void LayerParams::validate() const
{
    if (!std::isfinite(kappaMm) || kappaMm < 0.5 || kappaMm > 100) {
        std::ostringstream msg;
        msg << "the depth step must be a number of millimetres in [0.5, 100], got " << kappaMm;
        throw ParameterError("--kappa", msg.str());
    }
}

namespace {

std::string mm(double v)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << v;
    return s.str();
}

std::string at(const Vec2& p) { return "(" + mm(p.x) + ", " + mm(p.y) + ") mm"; }

void note(LayerSet& set, std::string message) { set.notes.push_back({std::move(message)}); }

Layer& layer(LayerSet& set, int id) { return set.layers[static_cast<std::size_t>(id - 1)]; }

struct Box {
    int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
    void grow(int x, int y)
    {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    void grow(const Box& b)
    {
        if (b.x1 < 0) return;
        grow(b.x0, b.y0);
        grow(b.x1, b.y1);
    }
};

// Anchors of `ids` (an empty list: every layer): each layer's most interior point, where the distance
// to the nearest pixel without all four neighbours in the layer peaks; edits later look it up. A
// margin of two pixels around the layers' box keeps their rims inside it.
void findAnchors(LayerSet& set, const std::vector<Box>& boxes, const std::vector<int>& ids)
{
    const LabelMap& L = set.labels;
    Box box;
    if (ids.empty())
        for (std::size_t id = 1; id < boxes.size(); ++id) box.grow(boxes[id]);
    for (int id : ids) box.grow(boxes[static_cast<std::size_t>(id)]);
    if (box.x1 < 0) return;
    std::vector<char> wanted(set.layers.size() + 1, ids.empty() ? 1 : 0);
    wanted[0] = 0;
    for (int id : ids) wanted[static_cast<std::size_t>(id)] = 1;
    constexpr int kMargin = 2;
    const InteriorDistance dist = interiorDistance(L, box.x0 - kMargin, box.y0 - kMargin, box.x1 + kMargin,
                                                   box.y1 + kMargin, Neighbourhood::Four, wanted);
    std::vector<float> best(set.layers.size() + 1, -1.0f);
    for (int y = dist.y0; y < dist.y0 + dist.dist.height; ++y) {
        const float* d = dist.dist.data() + dist.dist.index(0, y - dist.y0) - dist.x0;
        const std::int32_t* row = L.data() + L.index(0, y);
        for (int x = dist.x0; x < dist.x0 + dist.dist.width; ++x) {
            const auto l = static_cast<std::size_t>(row[x]);
            if (!wanted[l] || d[x] <= best[l]) continue;
            best[l] = d[x];
            set.layers[l - 1].anchorMm = set.card.pixelToCard(x, y);
        }
    }
}

// Drops layers left without pixels, relabels the rest 1..N in their old order, and recomputes
// pixel count, ground contact and anchors from the label map (meanDepth and segments are kept).
// With `from` > 0, the pixels of `from` first join `into` in the same pass, and only the anchor of
// `into` is found again: a layer's anchor depends on its own pixels alone.
void normalize(LayerSet& set, int from = 0, int into = 0)
{
    LabelMap& L = set.labels;
    const int n = static_cast<int>(set.layers.size());
    std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
    std::vector<Box> boxes(static_cast<std::size_t>(n) + 1);
    // One pass by runs of one label: the merge, the pixel counts and each label's box.
    for (int y = 0; y < L.height; ++y) {
        std::int32_t* row = L.data() + L.index(0, y);
        for (int x = 0; x < L.width;) {
            std::int32_t l = row[x];
            const int e = runEnd(row, x, L.width);
            if (l < 0 || l > n) throw std::logic_error("layer map holds a label without a layer");
            if (l != 0) {
                if (l == from) std::fill(row + x, row + e, l = into);
                count[static_cast<std::size_t>(l)] += e - x;
                boxes[static_cast<std::size_t>(l)].grow(x, y);
                boxes[static_cast<std::size_t>(l)].grow(e - 1, y);
            }
            x = e;
        }
    }
    std::vector<std::int32_t> newId(static_cast<std::size_t>(n) + 1, 0);
    std::vector<Layer> kept;
    std::vector<Box> keptBoxes(1);
    bool renumbered = false;
    for (int id = 1; id <= n; ++id) {
        if (count[static_cast<std::size_t>(id)] == 0) {
            renumbered = true;
            continue;
        }
        Layer l = set.layers[static_cast<std::size_t>(id - 1)];
        l.id = static_cast<int>(kept.size()) + 1;
        l.pixelCount = count[static_cast<std::size_t>(id)];
        l.touchesGround = false;
        newId[static_cast<std::size_t>(id)] = l.id;
        kept.push_back(std::move(l));
        keptBoxes.push_back(boxes[static_cast<std::size_t>(id)]);
    }
    if (renumbered)
        for (std::int32_t& l : L.pixels) l = newId[static_cast<std::size_t>(l)];
    set.layers = std::move(kept);
    if (set.layers.empty()) return;
    for (int x = 0; x < L.width; ++x)
        if (L.at(x, L.height - 1) > 0) layer(set, L.at(x, L.height - 1)).touchesGround = true;  // Last row stands on y = 0.
    std::vector<int> changed;
    if (from > 0 && into > 0 && into <= n && newId[static_cast<std::size_t>(into)] > 0)
        changed.push_back(newId[static_cast<std::size_t>(into)]);
    else if (from > 0)
        return;  // nothing of `into` is left, so no anchor moved
    findAnchors(set, keptBoxes, changed);
}

// Pixels of `from` join `into`: pixel-weighted mean depth (eq. 4.3 over the union), both segment
// lists; `into` keeps its own rank override. Ids are renumbered afterwards.
void absorb(LayerSet& set, int from, int into)
{
    Layer& f = layer(set, from);
    Layer& t = layer(set, into);
    const double total = static_cast<double>(f.pixelCount) + t.pixelCount;
    if (total > 0) {
        t.meanDepth = (f.meanDepth * f.pixelCount + t.meanDepth * t.pixelCount) / total;
        t.measuredMm = (f.measuredMm * f.pixelCount + t.measuredMm * t.pixelCount) / total;
    }
    t.segments.insert(t.segments.end(), f.segments.begin(), f.segments.end());
    std::sort(t.segments.begin(), t.segments.end());
    t.segments.erase(std::unique(t.segments.begin(), t.segments.end()), t.segments.end());
    normalize(set, from, into);
}

// Layer neighbours of `a` (ground and backdrop excluded).
std::vector<int> neighbours(const LayerGraph& g, int a)
{
    std::vector<int> out;
    for (int b = 1; b <= g.layerCount(); ++b)
        if (b != a && g.sharedBorder(a, b) > 0) out.push_back(b);
    return out;
}

// §4.2.2: a layer with no shallower parent (no ground contact, every neighbour deeper) cannot be
// supported, so it joins the neighbour nearest in depth; repeat on the new graph until none is left.
void refine(LayerSet& set)
{
    for (;;) {
        const LayerGraph g(set, LayerGraph::Order::MeanDepth);
        int orphan = 0;
        std::vector<int> around;
        for (int a = 1; a <= g.layerCount() && orphan == 0; ++a) {
            // A layer the user chose a hold for is theirs to keep: the refinement builds the choice.
            if (!g.parents(a).empty() || layer(set, a).hold.kind != HoldRequest::Kind::None) continue;
            around = neighbours(g, a);
            if (!around.empty()) orphan = a;
        }
        if (orphan == 0) break;
        const Layer& o = layer(set, orphan);
        int into = 0;
        double bestGap = std::numeric_limits<double>::infinity();
        int bestBorder = 0;
        for (int b : around) {
            const double gap = std::abs(layer(set, b).meanDepth - o.meanDepth);
            const int border = g.sharedBorder(orphan, b);
            // Nearest in depth; a longer shared border and then the smaller id settle ties.
            if (gap < bestGap || (gap == bestGap && border > bestBorder)) {
                bestGap = gap;
                bestBorder = border;
                into = b;
            }
        }
        note(set, "layer at " + at(o.anchorMm) + " merged into its neighbour at " + at(layer(set, into).anchorMm) +
                      ": it touches no ground and no shallower neighbour holds it (thesis §4.2.2)");
        absorb(set, orphan, into);
    }
    // Islands of the silhouette that touch neither the ground nor another layer have nothing to
    // merge into; they stay, and the stability refinement reports them.
    const LayerGraph g(set, LayerGraph::Order::MeanDepth);
    for (int a = 1; a <= g.layerCount(); ++a)
        if (g.parents(a).empty())
            note(set, "layer at " + at(layer(set, a).anchorMm) +
                          " floats: it touches neither the ground nor another layer, so nothing can hold it up");
}

// Layers that §4.2.2 would merge are kept for the refinement, which repairs before it merges; the
// notes name them so a learner sees where the thesis' rule and the repairs part.
// Per layer (index id − 1), its measured depth in whole steps of κ behind the nearest layer.
std::vector<long> measuredSteps(const LayerSet& set, double kappaMm)
{
    double nearest = -std::numeric_limits<double>::infinity();
    for (const Layer& l : set.layers) nearest = std::max(nearest, l.measuredMm);
    std::vector<long> steps;
    for (const Layer& l : set.layers) steps.push_back(std::lround((nearest - l.measuredMm) / kappaMm));
    return steps;
}

// Neighbours whose measured depths round to the same step of κ would stand in one plane: one layer.
void fuseCoplanar(LayerSet& set, double kappaMm)
{
    for (;;) {
        const std::vector<long> steps = measuredSteps(set, kappaMm);
        const auto step = [&](const Layer& l) { return steps[static_cast<std::size_t>(l.id - 1)]; };
        const LayerGraph g(set, LayerGraph::Order::MeanDepth);
        int bestFrom = 0, bestInto = 0, bestBorder = 0;
        for (int a = 1; a <= g.layerCount(); ++a)
            for (int b = a + 1; b <= g.layerCount(); ++b) {
                const int border = g.sharedBorder(a, b);
                if (border <= bestBorder || step(layer(set, a)) != step(layer(set, b))) continue;
                const bool aSmaller = layer(set, a).pixelCount < layer(set, b).pixelCount;
                bestFrom = aSmaller ? a : b;
                bestInto = aSmaller ? b : a;
                bestBorder = border;
            }
        if (bestBorder == 0) return;
        absorb(set, bestFrom, bestInto);
    }
}

void noteOrphans(LayerSet& set)
{
    const LayerGraph g(set, LayerGraph::Order::MeanDepth);
    for (int a = 1; a <= g.layerCount(); ++a)
        if (g.parents(a).empty())
            note(set, "layer at " + at(layer(set, a).anchorMm)
                          + (neighbours(g, a).empty() ? " floats: it touches neither the ground nor another layer"
                                                      : " touches no ground and no shallower neighbour holds it: thesis §4.2.2 "
                                                        "would merge it; the refinement tries to hold it first"));
}

// Neighbour of `a` sharing its rank, or 0.
int rankClash(const LayerSet& set, int a)
{
    const LayerGraph g(set);
    for (int b : neighbours(g, a))
        if (set.layers[static_cast<std::size_t>(b - 1)].rank == set.layers[static_cast<std::size_t>(a - 1)].rank)
            return b;
    return 0;
}

const char* kindName(GraphEdit::Kind k)
{
    switch (k) {
    case GraphEdit::Kind::MoveToRank: return "move to rank";
    case GraphEdit::Kind::Delete: return "delete";
    case GraphEdit::Kind::Merge: return "merge";
    case GraphEdit::Kind::HoldShelf: return "hold on a shelf";
    case GraphEdit::Kind::HoldStrip: return "hold by a strip";
    case GraphEdit::Kind::HoldAuto: return "hold left to the program";
    }
    return "edit";
}

void applyEdit(LayerSet& set, const GraphEdit& e, std::size_t index, const LayerParams& params)
{
    const std::string what = "edit " + std::to_string(index + 1) + " (" + kindName(e.kind) + ")";
    const int a = layerAt(set, e.anchorMm);
    if (a == 0) {
        note(set, what + ": the point " + at(e.anchorMm) + " hits no layer; skipped");
        return;
    }
    const Vec2 where = layer(set, a).anchorMm;
    switch (e.kind) {
    case GraphEdit::Kind::MoveToRank: {
        if (e.rank < 0 || e.rank >= set.rankCount) {
            note(set, what + " refused: rank " + std::to_string(e.rank) + " is outside 0.." +
                          std::to_string(set.rankCount - 1) + " for the layer at " + at(where));
            return;
        }
        const int before = layer(set, a).rankOverride;
        layer(set, a).rankOverride = e.rank;
        quantizeDepths(set, params);
        if (const int b = rankClash(set, a); b != 0) {
            // Two neighbours at one distance would be one flat sheet with a cut between them.
            note(set, what + " refused: the layer at " + at(where) + " would share rank " + std::to_string(e.rank) +
                          " with its neighbour at " + at(layer(set, b).anchorMm));
            layer(set, a).rankOverride = before;
            quantizeDepths(set, params);
        }
        return;
    }
    case GraphEdit::Kind::Delete: {
        if (e.removeFromCard) {
            for (std::int32_t& l : set.labels.pixels)
                if (l == a) l = 0;
            normalize(set);
            quantizeDepths(set, params);
            return;
        }
        const LayerGraph g(set);
        int into = 0, bestBorder = 0;
        for (int b : neighbours(g, a))
            if (g.sharedBorder(a, b) > bestBorder) {
                bestBorder = g.sharedBorder(a, b);
                into = b;
            }
        if (into == 0) {
            note(set, what + " refused: the layer at " + at(where) +
                          " has no neighbour to join; delete it from the card instead");
            return;
        }
        mergeLayers(set, a, into, params);
        return;
    }
    case GraphEdit::Kind::Merge: {
        const int b = layerAt(set, e.otherMm);
        if (b == 0) {
            note(set, what + ": the point " + at(e.otherMm) + " hits no layer; skipped");
            return;
        }
        if (b == a) {
            note(set, what + " skipped: both points lie in the layer at " + at(where));
            return;
        }
        if (LayerGraph(set).sharedBorder(a, b) == 0) {
            note(set, what + " refused: the layers at " + at(where) + " and " + at(layer(set, b).anchorMm) +
                          " are not neighbours");
            return;
        }
        mergeLayers(set, a, b, params);
        return;
    }
    case GraphEdit::Kind::HoldShelf: {
        const int b = layerAt(set, e.otherMm);
        if (b == 0 || b == a) {
            note(set, what + " refused: the point " + at(e.otherMm) + (b == a ? " lies in the layer itself" : " hits no layer"));
            return;
        }
        if (LayerGraph(set).sharedBorder(a, b) == 0) {
            note(set, what + " refused: the layer at " + at(where) + " does not touch the layer at "
                          + at(layer(set, b).anchorMm) + ", so it cannot stand on its shelf");
            return;
        }
        layer(set, a).hold = {HoldRequest::Kind::Shelf, layer(set, b).anchorMm, 0};
        return;
    }
    case GraphEdit::Kind::HoldStrip:
        layer(set, a).hold = {HoldRequest::Kind::Strip, {}, e.otherMm.x};
        return;
    case GraphEdit::Kind::HoldAuto:
        layer(set, a).hold = {};
        if (layer(set, a).rankOverride >= 0) {
            layer(set, a).rankOverride = -1;
            quantizeDepths(set, params);
        }
        return;
    }
}

} // namespace

int layerAt(const LayerSet& set, const Vec2& pointMm, double snapMm)
{
    const LabelMap& L = set.labels;
    const Vec2 p = set.card.cardToPixel(pointMm.x, pointMm.y);
    const double reach = std::max(0.0, snapMm) * set.card.pxPerMm + 1;  // farther off the raster: no layer
    if (!(p.x >= -reach && p.x <= L.width + reach && p.y >= -reach && p.y <= L.height + reach)) return 0;
    const long cx = std::lround(p.x), cy = std::lround(p.y);
    if (cx >= 0 && cy >= 0 && cx < L.width && cy < L.height && L.at(static_cast<int>(cx), static_cast<int>(cy)) > 0)
        return L.at(static_cast<int>(cx), static_cast<int>(cy));
    // Snap: the nearest labelled pixel centre within snapMm, so a point just off an edge still counts.
    const double r = std::max(0.0, snapMm) * set.card.pxPerMm;
    double bestD2 = r * r;
    int found = 0;
    const int x0 = std::max(0, static_cast<int>(std::floor(p.x - r))),
              x1 = std::min(L.width - 1, static_cast<int>(std::ceil(p.x + r)));
    const int y0 = std::max(0, static_cast<int>(std::floor(p.y - r))),
              y1 = std::min(L.height - 1, static_cast<int>(std::ceil(p.y + r)));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            if (L.at(x, y) == 0) continue;
            const double d2 = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
            if (d2 <= bestD2 && (found == 0 || d2 < bestD2)) {
                bestD2 = d2;
                found = L.at(x, y);
            }
        }
    return found;
}

void quantizeDepths(LayerSet& set, const LayerParams& params)
{
    params.validate();
    set.mode = params.mode;
    const int n = static_cast<int>(set.layers.size());
    std::vector<int> rank(static_cast<std::size_t>(n) + 1, 0);
    int count = 0;
    if (params.mode == DepthMode::Rank) {
        // Eq. 4.4: sort by eq. 4.3 mean depth (ties by id); the i-th shallowest gets rank i.
        std::vector<int> ids(static_cast<std::size_t>(n));
        std::iota(ids.begin(), ids.end(), 1);
        std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
            return layer(set, a).meanDepth < layer(set, b).meanDepth;
        });
        for (int i = 0; i < n; ++i) rank[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])] = i;
        count = n;
    } else if (params.mode == DepthMode::Measured) {
        // Steps of κ behind the nearest layer's measured depth; along the DAG from the ground a layer
        // stands at least one step behind each shallower neighbour, as a longest path would put it.
        // Steps no layer stands at are dropped: only the order of depths reads in a pop-up, and
        // every step between neighbours is sheet a front layer takes from the one behind it.
        const std::vector<long> stepOfLayer = measuredSteps(set, params.kappaMm);
        const std::set<long> steps(stepOfLayer.begin(), stepOfLayer.end());
        const auto stepOf = [&](const Layer& l) { return stepOfLayer[static_cast<std::size_t>(l.id - 1)]; };
        const LayerGraph g(set, LayerGraph::Order::MeanDepth);
        for (int v : g.topologicalOrder()) {
            if (v < 1 || v > n) continue;
            int r = static_cast<int>(std::distance(steps.begin(), steps.find(stepOf(layer(set, v)))));
            for (int u : g.parents(v))
                if (u >= 1 && u <= n) r = std::max(r, rank[static_cast<std::size_t>(u)] + 1);
            rank[static_cast<std::size_t>(v)] = r;
            count = std::max(count, r + 1);
        }
    } else {
        // Paper eq. 4: k = place on the longest path from the ground (1..N), on the mean-depth DAG.
        const LayerGraph g(set, LayerGraph::Order::MeanDepth);
        const std::vector<int> k = g.longestPathIndex();
        count = k[static_cast<std::size_t>(g.backdrop())];
        for (int id = 1; id <= n; ++id) rank[static_cast<std::size_t>(id)] = k[static_cast<std::size_t>(id)] - 1;
    }
    for (const Layer& l : set.layers)
        if (l.rankOverride >= 0) rank[static_cast<std::size_t>(l.id)] = std::min(l.rankOverride, count - 1);

    setDepthRanks(set, rank, count, params);
}

void setDepthRanks(LayerSet& set, const std::vector<int>& rank, int count, const LayerParams& params)
{
    set.mode = params.mode;
    // Distances are whole pixels so every raster stage downstream sees exact steps: the step itself
    // is rounded (at least one pixel), which keeps steps equal and distinct ranks distinct.
    const double ppm = set.card.pxPerMm;
    long stepPx = std::max(1L, std::lround(params.kappaMm * ppm));
    const long groundPx = static_cast<long>(std::floor(set.card.backdropHeightMm() * ppm + 1e-9));
    if (count > 0 && stepPx * count > groundPx) {
        // The frontmost layer stands κ·count in front of the backdrop, on a ground only H/2 deep.
        const long fit = std::max(1L, groundPx / count);
        std::string msg = "κ = " + mm(params.kappaMm) + " mm × " + std::to_string(count) + " ranks = " +
                          mm(static_cast<double>(stepPx * count) / ppm) + " mm is deeper than the " +
                          mm(set.card.backdropHeightMm()) + " mm ground; ";
        msg += fit * count <= groundPx ? "κ shrunk to " + mm(static_cast<double>(fit) / ppm) + " mm for this card"
                                       : "even one pixel per rank does not fit, so the front layers overhang";
        stepPx = fit;
        const bool known = std::any_of(set.notes.begin(), set.notes.end(),
                                       [&](const LayerNote& nt) { return nt.message == msg; });
        if (!known) note(set, msg);
    }
    set.kappaMm = static_cast<double>(stepPx) / ppm;
    set.rankCount = count;
    // d = D_B − D' = κ·(count − rank): eq. 4.5 puts the backdrop (d = 0) one step behind the deepest
    // rank. For the longest path this is Δd·(N + 1 − k), not the paper's D_B = D_G + NΔd, which
    // would put the deepest layer on the backdrop where it cannot pop up.
    for (Layer& l : set.layers) {
        l.rank = rank[static_cast<std::size_t>(l.id)];
        l.distanceMm = static_cast<double>(stepPx * (count - l.rank)) / ppm;
    }
}

std::vector<std::pair<int, int>> layerNeighbours(const LayerSet& set, int id)
{
    const LayerGraph g(set, LayerGraph::Order::MeanDepth);
    std::vector<std::pair<int, int>> out;
    for (int b : neighbours(g, id)) out.emplace_back(b, g.sharedBorder(id, b));
    return out;
}

void mergeOrphans(LayerSet& set, const LayerParams& params)
{
    refine(set);
    quantizeDepths(set, params);
}

void clearPixels(LayerSet& set, const std::vector<std::size_t>& indices, const LayerParams& params)
{
    for (std::size_t i : indices)
        if (i < set.labels.pixels.size()) set.labels.pixels[i] = 0;
    normalize(set);
    quantizeDepths(set, params);
}

int splitLayer(LayerSet& set, int id, const std::vector<std::size_t>& indices, const Layer& like, const LayerParams& params)
{
    const int n = static_cast<int>(set.layers.size());
    if (id < 1 || id > n) throw std::invalid_argument("splitLayer: layer id must be in 1.." + std::to_string(n));
    const auto newId = static_cast<std::int32_t>(n + 1);
    int moved = 0;
    for (std::size_t i : indices)
        if (i < set.labels.pixels.size() && set.labels.pixels[i] == id) {
            set.labels.pixels[i] = newId;
            ++moved;
        }
    Layer& from = layer(set, id);
    if (moved == 0 || moved >= from.pixelCount) {  // nothing to split off, or all of it: leave the set as it was
        for (std::int32_t& l : set.labels.pixels)
            if (l == newId) l = id;
        return 0;
    }
    // Eq. 4.3 over what is left: the union's pixel-weighted mean less the part split off.
    const double left = static_cast<double>(from.pixelCount - moved);
    from.meanDepth = (from.meanDepth * from.pixelCount - like.meanDepth * moved) / left;
    from.measuredMm = (from.measuredMm * from.pixelCount - like.measuredMm * moved) / left;
    std::vector<int> rest;
    std::set_difference(from.segments.begin(), from.segments.end(), like.segments.begin(), like.segments.end(),
                        std::back_inserter(rest));
    from.segments = rest;
    Layer part;
    part.id = newId;
    part.meanDepth = like.meanDepth;
    part.measuredMm = like.measuredMm;
    part.segments = like.segments;
    set.layers.push_back(std::move(part));
    normalize(set);
    quantizeDepths(set, params);
    return moved;
}

void removeLayer(LayerSet& set, int id, const LayerParams& params)
{
    for (std::int32_t& l : set.labels.pixels)
        if (l == id) l = 0;
    normalize(set);
    quantizeDepths(set, params);
}

void mergeLayers(LayerSet& set, int from, int into, const LayerParams& params)
{
    const int n = static_cast<int>(set.layers.size());
    if (from < 1 || from > n || into < 1 || into > n || from == into)
        throw std::invalid_argument("mergeLayers: layer ids must be two different ids in 1.." + std::to_string(n));
    absorb(set, from, into);
    quantizeDepths(set, params);
}

LayerSet buildLayers(const ShapeResult& shape, const CardSpec& card, const LayerParams& params,
                     const std::vector<GraphEdit>& edits)
{
    params.validate();
    LayerSet set;
    set.card = card;
    set.mode = params.mode;
    set.kappaMm = params.kappaMm;
    if (shape.segments.empty()) {
        set.labels = LabelMap(card.viewWidthPx(), card.viewHeightPx(), 0);
    } else {
        if (shape.segments.width != card.viewWidthPx() || shape.segments.height != card.viewHeightPx())
            throw std::invalid_argument("buildLayers: the segment map is not the card's front view size");
        set.labels = shape.segments;
    }

    // §4.2.1: one layer per segment, with the segment's eq. 4.3 mean depth.
    std::int32_t maxLabel = 0;
    for (std::int32_t l : set.labels.pixels) {
        if (l < 0) throw std::invalid_argument("buildLayers: negative segment label");
        maxLabel = std::max(maxLabel, l);
    }
    std::map<int, double> depthOf;
    for (const Segment& s : shape.segmentInfo) depthOf[s.label] = s.meanDepth;
    for (int label = 1; label <= maxLabel; ++label) {
        const auto it = depthOf.find(label);
        if (it == depthOf.end())
            throw std::invalid_argument("buildLayers: segment " + std::to_string(label) + " has no segmentInfo");
        Layer l;
        l.id = label;
        l.meanDepth = it->second;
        l.segments = {label};
        set.layers.push_back(std::move(l));
    }
    // Measured distance of each layer: the model's surface in front of the backdrop, from C_d.
    std::vector<double> sum(set.layers.size() + 1, 0.0);
    std::vector<long> count(set.layers.size() + 1, 0);
    if (shape.depth.width == set.labels.width && shape.depth.height == set.labels.height)
        for (std::size_t i = 0; i < set.labels.pixels.size(); ++i) {
            const auto l = static_cast<std::size_t>(set.labels.pixels[i]);
            if (l == 0) continue;
            sum[l] += shape.farthestMm + shape.depth.pixels[i] * (double(shape.nearestMm) - shape.farthestMm);
            ++count[l];
        }
    for (Layer& l : set.layers)
        if (count[static_cast<std::size_t>(l.id)] > 0) l.measuredMm = sum[static_cast<std::size_t>(l.id)] / count[static_cast<std::size_t>(l.id)];
    normalize(set);
    if (params.mode == DepthMode::Measured) fuseCoplanar(set, params.kappaMm);
    if (params.orphans == OrphanRule::Merge) refine(set);
    else noteOrphans(set);
    quantizeDepths(set, params);

    for (std::size_t i = 0; i < edits.size(); ++i) applyEdit(set, edits[i], i, params);

    // Later deletes and merges can bring a moved layer next to one of its rank; drop that override.
    for (Layer& l : set.layers) {
        if (l.rankOverride < 0) continue;
        if (const int b = rankClash(set, l.id); b != 0) {
            note(set, "move to rank " + std::to_string(l.rankOverride) + " dropped: after the other edits the layer at " +
                          at(l.anchorMm) + " shares it with its neighbour at " + at(layer(set, b).anchorMm));
            l.rankOverride = -1;
            quantizeDepths(set, params);  // Fresh ranks before the next override is checked.
        }
    }
    // Every edit that moves pixels normalized the map itself, so ids and anchors are current.
    quantizeDepths(set, params);
    return set;
}

} // namespace origamic
