// Layout generation (thesis ch. 5): parameters, the pipeline of §5.1–§5.4, and the rigidity-driven
// reinforcement that replaces the thesis' merge-until-stable loop where the sheet has room.
#include "layout/LayoutDetail.h"

#include "common/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace origamic {

using namespace layout_detail;

void LayoutParams::validate() const
{
    auto finite = [](double v) { return std::isfinite(v); };
    if (!finite(delta11) || !finite(delta21) || delta11 < 0 || delta21 < 0)
        throw ParameterError("--delta", "δ11 and δ21 (eqs. 5.1, 5.2) must be finite and ≥ 0");
    if (!finite(delta12) || !finite(delta22) || delta12 <= 0 || delta22 <= 0)
        throw ParameterError("--delta", "δ12 and δ22 (eqs. 5.1, 5.2) must be finite and > 0");
    if (!finite(epsilon) || epsilon < 0) throw ParameterError("--epsilon", "ε (eq. 5.5) must be finite and ≥ 0");
    if (!finite(minConnectionMm) || minConnectionMm <= 0)
        throw ParameterError("--min-connection", "the narrowest connection width must be > 0 mm");
    if (!finite(verticalWidthMm) || verticalWidthMm <= 0)
        throw ParameterError("--vertical-width", "W_C (eq. 5.6) must be > 0 mm");
    if (!finite(nu) || nu <= 0) throw ParameterError("--nu", "ν (eq. 5.7) must be finite and > 0");
}

namespace {

/// An axis-aligned piece of a layer's top: columns [c0, c1), the top rows within [minRow, maxRow].
struct Window {
    int c0 = 0, c1 = 0, minRow = 0, maxRow = 0;
    int width() const { return c1 - c0; }
};

/// Per run of consecutive columns, the widest window whose bounding box is ≤ band rows high
/// (§5.2: sub-segment S_i with B height ≤ 2κ/3); widest first, then left to right.
std::vector<Window> windowsOf(const std::map<int, int>& topRow, int band)
{
    std::vector<std::pair<int, int>> tops(topRow.begin(), topRow.end());
    std::vector<Window> out;
    for (std::size_t s = 0; s < tops.size();) {
        std::size_t e = s + 1;
        while (e < tops.size() && tops[e].first == tops[e - 1].first + 1) ++e;
        // Two pointers with monotone deques of the running min and max row.
        std::deque<std::size_t> mn, mx;
        Window best{tops[s].first, tops[s].first, 0, 0};
        std::size_t lo = s;
        for (std::size_t hi = s; hi < e; ++hi) {
            while (!mn.empty() && tops[mn.back()].second >= tops[hi].second) mn.pop_back();
            mn.push_back(hi);
            while (!mx.empty() && tops[mx.back()].second <= tops[hi].second) mx.pop_back();
            mx.push_back(hi);
            while (tops[mx.front()].second - tops[mn.front()].second + 1 > band) {
                ++lo;
                while (mn.front() < lo) mn.pop_front();
                while (mx.front() < lo) mx.pop_front();
            }
            const int w = static_cast<int>(hi - lo + 1);
            if (w > best.width())
                best = {tops[lo].first, tops[hi].first + 1, tops[mn.front()].second, tops[mx.front()].second};
        }
        out.push_back(best);
        s = e;
    }
    std::stable_sort(out.begin(), out.end(), [](const Window& a, const Window& b) { return a.width() > b.width(); });
    return out;
}

/// A connection to try (§5.4): what it was generated from, so it is regenerated on the current front.
struct Seed {
    ConnectionKind kind = ConnectionKind::Horizontal;
    int source = 0, target = 0;
    double score = 0;
    Window window;                               // horizontal
    std::uint8_t side = 0;                       // vertical
    std::vector<std::pair<int, int>> border;     // vertical: (row, source column at the border)
};

Candidate candidateOf(const Context& ctx, const Seed& s, Refusal& why)
{
    if (s.kind == ConnectionKind::Horizontal)
        return horizontalCandidate(ctx, s.source, s.target, s.window.c0, s.window.c1, s.window.minRow,
                                   s.window.maxRow, why);
    return verticalCandidate(ctx, s.source, s.target, s.side, s.border, why);
}

/// The candidate's leftmost column: its window's, or its vertical border's top row's.
int leftColumn(const Seed& s)
{
    return s.kind == ConnectionKind::Horizontal ? s.window.c0 : (s.border.empty() ? 0 : s.border.front().second);
}

std::string describe(const Context& ctx, const Seed& s)
{
    const int c0 = leftColumn(s);
    return std::string(s.kind == ConnectionKind::Horizontal ? "horizontal" : "vertical") + " connection from "
        + layerName(s.source) + " to " + layerName(s.target) + " near x = "
        + std::to_string(static_cast<int>(std::lround(ctx.layout->xOfColumnLeft(c0)))) + " mm";
}

/// Keeps a refused candidate with its reason, for the learner.
void remember(const Context& ctx, SheetLayout& out, const Seed& s, bool generated, Refusal why)
{
    out.refused.push_back({s.kind, s.source, s.target, ctx.layout->xOfColumnLeft(leftColumn(s)), generated, std::move(why)});
}

/// A refused candidate told twice: in the report's English notes, and with its reason for the learner.
void refuse(const Context& ctx, SheetLayout& out, const Seed& s, bool generated, Refusal why)
{
    out.notes.push_back(describe(ctx, s) + (generated ? ": abandoned, " : ": not generated, ") + why.text);
    remember(ctx, out, s, generated, std::move(why));
}

/// True when an already placed connection of the same source covers the candidate (a neighbouring
/// segment's base was extended over it, §5.2).
bool alreadyCovered(const Context& ctx, const Candidate& cand)
{
    const double half = ctx.layout->card.widthMm / 2;
    for (const Connection& con : ctx.layout->connections) {
        if (con.source != cand.con.source || con.kind != cand.con.kind) continue;
        const int c0 = ctx.toPx(con.x0Mm + half), c1 = ctx.toPx(con.x1Mm + half);
        const bool overlaps = cand.c0 < c1 && c0 < cand.c1;
        if (cand.con.kind == ConnectionKind::Vertical ? overlaps && con.target == cand.con.target
                                                        : overlaps && std::abs(ctx.toPx(con.heightMm) - cand.hPx) <= ctx.bandPx)
            return true;
    }
    return false;
}

/// Top rows per column of `source` pixels whose upper neighbour satisfies `above` (the topmost one).
template <typename Pred>
std::map<int, int> topsOf(const LabelMap& f, int source, Pred above)
{
    std::vector<int> top(static_cast<std::size_t>(f.width), 0);  // 0: none yet (row 0 is never a top)
    for (int y = 1; y < f.height; ++y) {
        const std::int32_t* row = f.data() + f.index(0, y);
        const std::int32_t* up = row - f.width;
        for (int x = 0; x < f.width; ++x)
            if (row[x] == source && up[x] != source && !top[static_cast<std::size_t>(x)] && above(up[x]))
                top[static_cast<std::size_t>(x)] = y;
    }
    std::map<int, int> tops;
    for (int x = 0; x < f.width; ++x)
        if (top[static_cast<std::size_t>(x)]) tops.emplace_hint(tops.end(), x, top[static_cast<std::size_t>(x)]);
    return tops;
}

/// Adds a reinforcing horizontal strip from `source` on the widest window of `tops` that takes one
/// (§5.2), first within ε and then, when none does, at any erosion: a strip that eats into its
/// source is better than a card that falls. The new connection's index, or −1. `firstWhy` is why
/// the attempt within ε failed (empty when it passed); `lastWhy`, if given, why the last failed.
template <typename TargetOf>
int addStrip(SheetLayout& layout, const LayoutParams& params, int source, const std::map<int, int>& tops,
             TargetOf targetOf, std::string& firstWhy, std::string* lastWhy = nullptr)
{
    LayoutParams relaxed = params;
    relaxed.epsilon = std::numeric_limits<double>::max();
    firstWhy.clear();
    Refusal why;
    for (const LayoutParams* attempt : std::array<const LayoutParams*, 2>{&params, &relaxed}) {
        Context ctx = makeContext(layout, *attempt);
        for (const Window& w : windowsOf(tops, ctx.bandPx)) {
            if (w.width() < ctx.minPx) break;
            why.clear();
            Candidate cand = horizontalCandidate(ctx, source, targetOf(w), w.c0, w.c1, w.minRow, w.maxRow, why);
            if (!why.empty()) continue;
            cand.con.reinforcement = true;
            if (place(ctx, cand, true, why)) {
                if (lastWhy) lastWhy->clear();
                return static_cast<int>(layout.connections.size()) - 1;
            }
        }
        if (attempt == &params) firstWhy = why.text;
    }
    if (lastWhy) *lastWhy = why.text;
    return -1;
}

/// The end of a note on a strip laid beyond ε: its own erosion, then why none within ε would do.
std::string beyondEpsilon(const Connection& strip, const LayoutParams& params, const std::string& whyNotWithin)
{
    char text[96];
    std::snprintf(text, sizeof text, " (its erosion Δ = %.2f, ε = %.2f, eq. 5.5); within ε, ", strip.erosion, params.epsilon);
    return text + whyNotWithin;
}

void finish(SheetLayout& layout)
{
    rebuild(layout);
    const std::vector<double> widths = sheetWidthsMm(layout);
    for (std::size_t i = 0; i < widths.size(); ++i) layout.connections[i].widthMm = widths[i];
}

} // namespace

SheetLayout layoutCard(const LayerSet& layers, const LayoutParams& params)
{
    params.validate();
    SheetLayout out;
    out.card = layers.card;
    out.layers = layers;
    out.front = layers.labels.empty() ? LabelMap(layers.card.viewWidthPx(), layers.card.viewHeightPx(), 0)
                                      : layers.labels;
    for (int v : out.front.pixels)
        if (v < 0 || static_cast<std::size_t>(v) > layers.layers.size())
            throw std::invalid_argument("layoutCard: label " + std::to_string(v) + " names no layer");
    Context ctx = makeContext(out, params);

    // §5.1: contours, scores (eqs. 5.1, 5.2), connecting segments (eqs. 5.3, 5.4).
    const std::vector<ContourSample> samples = scoreContours(out.front, params);
    out.contour.reserve(samples.size());
    for (const ContourSample& s : samples) out.contour.push_back(s.point);
    const std::vector<ContourSegment> segments = growSegments(samples, out.front.width, out.front.height);

    std::vector<Seed> seeds;
    for (const ContourSegment& seg : segments) {
        // Only from the top of the front layer to the bottom of a deeper one (or the backdrop), §5.1.
        if (ctx.distance(seg.neighbour) >= ctx.distance(seg.layer)) continue;
        Seed seed;
        seed.kind = seg.kind;
        seed.source = seg.layer;
        seed.target = seg.neighbour;
        if (seg.kind == ConnectionKind::Horizontal) {
            std::map<int, int> tops;
            for (int i : seg.points) {
                const ContourSample& s = samples[static_cast<std::size_t>(i)];
                if (!(s.sides & Up)) continue;
                auto [it, fresh] = tops.emplace(s.point.x, s.point.y);
                if (!fresh) it->second = std::min(it->second, s.point.y);
            }
            if (tops.empty()) continue;
            seed.window = windowsOf(tops, ctx.bandPx).front();
            seed.score = ctx.toMm(seed.window.width()) * params.nu;  // eq. 5.7, ℓ·ν
        } else {
            // Vertical connections join two layers; the backdrop is reached from a layer's top.
            if (seg.neighbour == 0) continue;
            int left = 0, right = 0;
            for (int i : seg.points) {
                const std::uint8_t sd = samples[static_cast<std::size_t>(i)].sides;
                left += (sd & Left) ? 1 : 0;
                right += (sd & Right) ? 1 : 0;
            }
            if (left == 0 && right == 0) continue;
            seed.side = right >= left ? Right : Left;
            std::map<int, int> border;
            for (int i : seg.points) {
                const ContourSample& s = samples[static_cast<std::size_t>(i)];
                if (!(s.sides & seed.side)) continue;
                auto [it, fresh] = border.emplace(s.point.y, s.point.x);
                if (!fresh) it->second = seed.side == Right ? std::max(it->second, s.point.x) : std::min(it->second, s.point.x);
            }
            // The longest run of consecutive rows: the segment as one straight-ish border.
            std::vector<std::pair<int, int>> rows(border.begin(), border.end()), best, run;
            for (const auto& r : rows) {
                if (!run.empty() && r.first != run.back().first + 1) run.clear();
                run.push_back(r);
                if (run.size() > best.size()) best = run;
            }
            seed.border = best;
            Refusal why;
            const Candidate probe = verticalCandidate(ctx, seed.source, seed.target, seed.side, seed.border, why);
            if (!why.empty()) {  // e.g. too short for ensuring + connecting + eroding parts (§5.3)
                refuse(ctx, out, seed, false, std::move(why));
                continue;
            }
            seed.score = probe.con.score;  // eq. 5.7, H
        }
        seeds.push_back(std::move(seed));
    }

    // §5.4: best score first; ties by source, target and position for a deterministic layout.
    std::stable_sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) {
        if (a.score != b.score) return a.score > b.score;
        if (a.source != b.source) return a.source < b.source;
        if (a.target != b.target) return a.target < b.target;
        return a.window.c0 < b.window.c0;
    });
    std::map<int, int> tooNarrow;
    for (const Seed& seed : seeds) {
        Refusal why;
        Candidate cand = candidateOf(ctx, seed, why);
        if (why.empty() && alreadyCovered(ctx, cand)) continue;
        if (why.empty() && cand.c1 - cand.c0 < ctx.minPx) {
            ++tooNarrow[seed.source];  // one note per layer below; the learner sees each
            remember(ctx, out, seed, true,
                     {Refusal::Reason::TooNarrow, ctx.toMm(cand.c1 - cand.c0), params.minConnectionMm, 0,
                      "narrower than --min-connection (§5.4)"});
            continue;
        }
        if (why.empty()) place(ctx, cand, seed.kind == ConnectionKind::Horizontal, why);
        if (!why.empty()) refuse(ctx, out, seed, true, std::move(why));
    }
    for (const auto& [layer, count] : tooNarrow)
        out.notes.push_back(layerName(layer) + ": " + std::to_string(count)
                            + " connecting segment(s) narrower than --min-connection skipped (§5.4)");
    for (const Layer& l : out.layers.layers) {
        const bool has = std::any_of(out.connections.begin(), out.connections.end(),
                                     [&](const Connection& c) { return c.source == l.id; });
        if (!has && l.pixelCount != 0)
            out.notes.push_back(layerName(l.id)
                                + ": no connection from its top to a deeper layer or the backdrop; it needs "
                                  "reinforcement or a merge");
    }
    finish(out);
    return out;
}

bool reinforceLayer(SheetLayout& layout, int layer, const LayoutParams& params)
{
    params.validate();
    if (layer < 1 || static_cast<std::size_t>(layer) > layout.layers.layers.size()) return false;
    if (layout.sheet.empty()) rebuild(layout);
    Context ctx = makeContext(layout, params);
    const int dL = ctx.distance(layer);
    std::string why;
    bool changed = false;

    // What holds the layer now, read from the folds (GEOMETRY.md): a ground fold, and a
    // connection of its own that folds into something deeper.
    bool onGround = false, toDeeper = false;
    for (const Fold& f : layout.folds) {
        const Patch& v = layout.patches[static_cast<std::size_t>(f.verticalPatch)];
        const Patch& h = layout.patches[static_cast<std::size_t>(f.horizontalPatch)];
        if (v.kind == PatchKind::Layer && v.layer == layer && h.kind == PatchKind::Ground) onGround = true;
        if (h.kind == PatchKind::Connection && layout.connections[static_cast<std::size_t>(h.connection)].source == layer
            && ctx.toPx(v.distanceMm) < dL)
            toDeeper = true;
    }

    // (c) Widen its connections that are narrower than --min-connection (§5.4 rule 1).
    const std::vector<double> widths = sheetWidthsMm(layout);
    for (std::size_t i = 0; i < widths.size(); ++i) {
        const Connection& con = layout.connections[i];
        if ((con.source != layer && con.target != layer) || widths[i] >= params.minConnectionMm) continue;
        for (int dir : {-1, 1}) changed = extendConnection(ctx, static_cast<int>(i), dir, false, why) || changed;
    }

    // (a) No connection back to a deeper patch: add one on its widest free top stretch. When no
    // stretch passes ε (eq. 5.5), physics wins: the least eroding one is better than a falling card.
    if (!toDeeper) {
        const auto tops = topsOf(layout.front, layer, [&](int above) { return ctx.distance(above) < dL; });
        std::string firstWhy;
        const int added = addStrip(layout, params, layer, tops, [&](const Window& w) {
            std::map<int, int> votes;
            for (int c = w.c0; c < w.c1; ++c) ++votes[layout.front.at(c, tops.at(c) - 1)];
            return std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
        }, firstWhy);
        changed = added >= 0 || changed;
        ctx = makeContext(layout, params);
        if (added < 0 && !firstWhy.empty())
            layout.notes.push_back(layerName(layer) + ": no connection to a deeper patch could be added, " + firstWhy);
        else if (added >= 0 && !firstWhy.empty())
            layout.notes.push_back(layerName(layer) + ": reinforced with a connection to "
                                   + layerName(layout.connections[static_cast<std::size_t>(added)].target) + " beyond ε"
                                   + beyondEpsilon(layout.connections[static_cast<std::size_t>(added)], params, firstWhy));
        why.clear();
    }

    // (b) Floating: a strip from the front layer below, at their boundary, that also folds into the
    // backdrop beside the layer: pinned to two rigid verticals it is rigid, and holds the layer.
    if (!onGround) {
        int best = -1;
        double bestWidth = -1;
        for (std::size_t i = 0; i < layout.connections.size(); ++i) {
            const Connection& con = layout.connections[i];
            if (con.target == layer && con.kind == ConnectionKind::Horizontal && ctx.distance(con.source) > dL
                && con.x1Mm - con.x0Mm > bestWidth) {
                best = static_cast<int>(i);
                bestWidth = con.x1Mm - con.x0Mm;
            }
        }
        if (best < 0) {
            // The front neighbour below: most of the layer's bottom pixels rest on it.
            const LabelMap& f = layout.front;
            std::map<int, int> below;
            for (int y = 0; y + 1 < f.height; ++y) {
                const std::int32_t* row = f.data() + f.index(0, y);
                const std::int32_t* down = row + f.width;
                for (int x = 0; x < f.width; ++x)
                    if (row[x] == layer && down[x] > 0 && ctx.distance(down[x]) > dL) ++below[down[x]];
            }
            int front = 0, count = 0;
            for (const auto& [id, n] : below)
                if (n > count) {
                    front = id;
                    count = n;
                }
            if (front > 0) {
                // The strip is what holds the layer up: beyond ε (eq. 5.5) if it must, as in (a).
                const auto tops = topsOf(f, front, [&](int above) { return above == layer; });
                std::string firstWhy;
                best = addStrip(layout, params, front, tops, [&](const Window&) { return layer; }, firstWhy, &why);
                changed = best >= 0 || changed;
                ctx = makeContext(layout, params);
                if (best >= 0 && !firstWhy.empty())
                    layout.notes.push_back(layerName(layer) + ": held up by a strip from " + layerName(front) + " beyond ε"
                                           + beyondEpsilon(layout.connections[static_cast<std::size_t>(best)], params, firstWhy));
            } else
                why = "no front layer below it";
        }
        bool reached = false;
        std::string sideWhy;
        if (best >= 0)
            for (int dir : {-1, 1}) reached = extendConnection(ctx, best, dir, true, sideWhy) || reached;
        changed = changed || reached;
        const std::string& reason = best < 0 ? why : sideWhy;
        if (!reached)
            layout.notes.push_back(layerName(layer) + ": floats, and no strip to the backdrop could be added beside it"
                                   + (reason.empty() ? std::string() : ", " + reason));
    }

    if (changed) finish(layout);
    return changed;
}

namespace {

/// A strip is --min-connection wide (§5.4 rule 1), in whole pixels.
int stripWidthPx(const SheetLayout& layout, const LayoutParams& params)
{
    return std::max(1, static_cast<int>(std::ceil(params.minConnectionMm * layout.card.pxPerMm - 1e-9)));
}

/// Per column, the rows a strip from `layer`'s lowest pixel down to the ground needs (−1: none can
/// pass there) and the pixels of deeper layers it would hide (0 through empty front view). A layer
/// in front of the strip or the strip's own layer lower down blocks the column.
void stripColumns(const SheetLayout& layout, int layer, bool mayHide, std::vector<int>& need, std::vector<int>& hidden,
                  const LayerBoxes* boxes)
{
    const LabelMap& f = layout.front;
    const auto& layers = layout.layers.layers;
    const double dL = layers[static_cast<std::size_t>(layer - 1)].distanceMm;
    need.assign(static_cast<std::size_t>(f.width), -1);
    hidden.assign(static_cast<std::size_t>(f.width), 0);
    // Only the layer's own columns, up to its top row, can be settled at one of its pixels.
    const std::array<int, 4> box = (boxes ? *boxes : labelBoxes(f, layers.size()))[static_cast<std::size_t>(layer)];
    const int x0 = box[0], y0 = box[1], x1 = box[2];
    // Row by row from the ground up (a column walk would miss the cache on every pixel): a column
    // is settled at its lowest pixel of the layer, or blocked by what may not lie under a strip.
    std::vector<char> settled(static_cast<std::size_t>(f.width), 0);
    std::vector<int> behind(static_cast<std::size_t>(f.width), 0);
    int open = x1 - x0 + 1;
    for (int y = f.height - 1; y >= y0 && open > 0; --y) {
        const std::int32_t* row = f.data() + f.index(0, y);
        for (int x = x0; x <= x1; ++x) {
            if (row[x] == 0) {  // empty view settles nothing: skip its run at once
                x = runEnd(row, x, x1 + 1) - 1;
                continue;
            }
            const auto ux = static_cast<std::size_t>(x);
            if (settled[ux]) continue;
            if (row[x] != layer && mayHide && layers[static_cast<std::size_t>(row[x] - 1)].distanceMm < dL) {
                ++behind[ux];  // a deeper layer: the strip passes in front of it
                continue;
            }
            settled[ux] = 1;
            --open;
            if (row[x] == layer && y != f.height - 1) {
                need[ux] = f.height - 1 - y;
                hidden[ux] = behind[ux];
            }
        }
    }
}

/// Where a strip goes: the first of minConnection columns, or −1. Through empty front view the
/// shortest window wins (the least paper added); in front of deeper layers the one hiding least,
/// and only where the strip leaves every layer it crosses in one piece.
int stripColumn(const SheetLayout& layout, int layer, const LayoutParams& params, bool mayHide,
                std::vector<int>& need, int* hiddenPx = nullptr, int splitIndex = -1, int preferX = -1,
                const LayerBoxes* boxes = nullptr)
{
    if (layer < 1 || static_cast<std::size_t>(layer) > layout.layers.layers.size()) return -1;
    const LabelMap& f = layout.front;
    const int w = stripWidthPx(layout, params);
    std::vector<int> hidden;
    stripColumns(layout, layer, mayHide, need, hidden, boxes);
    struct Option {
        long cost;
        int x0;
    };
    std::vector<Option> options;
    for (int x0 = 0; x0 + w <= f.width; ++x0) {
        int tallest = 0, covered = 0;
        for (int x = x0; x < x0 + w && tallest >= 0; ++x) {
            tallest = need[static_cast<std::size_t>(x)] < 0 ? -1 : std::max(tallest, need[static_cast<std::size_t>(x)]);
            covered += hidden[static_cast<std::size_t>(x)];
        }
        if (tallest <= 0 || (!mayHide && covered > 0)) continue;
        options.push_back({static_cast<long>(covered) * f.height + tallest, x0});
    }
    std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.cost < b.cost; });
    if (preferX >= 0) {  // the user's column: nearest first, and the linkage alone judges a split
        if (options.empty()) return -1;
        const auto off = [&](const Option& o) { return std::abs(o.x0 + w / 2 - preferX); };
        const Option& o = *std::min_element(options.begin(), options.end(),
                                            [&](const Option& a, const Option& b) { return off(a) < off(b); });
        if (hiddenPx) {
            *hiddenPx = 0;
            for (int x = o.x0; x < o.x0 + w; ++x) *hiddenPx += hidden[static_cast<std::size_t>(x)];
        }
        return o.x0;
    }
    // Rule 2 (§5.4) for strips: a strip that leaves every layer it crosses in one piece comes first;
    // with `splitIndex` ≥ 0 the caller takes the splitIndex-th strip that splits one (the linkage
    // then judges whether every piece is still held).
    int splits = 0, tests = 0;
    // breaksALayer paints the edits and restores every pixel before it returns; one context keeps
    // the layers' boxes it finds.
    Context ctx = makeContext(const_cast<SheetLayout&>(layout), params);
    if (boxes) ctx.boxes = *boxes;
    for (std::size_t i = 0; i < options.size() && tests < 24; ++i) {
        const int x0 = options[i].x0;
        int covered = 0;
        for (int x = x0; x < x0 + w; ++x) covered += hidden[static_cast<std::size_t>(x)];
        bool breaks = false;
        if (covered > 0) {
            std::vector<PixelEdit> edits;
            for (int x = x0; x < x0 + w; ++x)
                for (int y = f.height - need[static_cast<std::size_t>(x)]; y < f.height; ++y)
                    if (f.at(x, y) != layer) edits.push_back({x, y, layer, f.at(x, y)});
            breaks = breaksALayer(ctx, edits);
            ++tests;
        }
        if (breaks != (splitIndex >= 0)) continue;
        if (breaks && splits++ < splitIndex) continue;
        if (hiddenPx) *hiddenPx = covered;
        return x0;
    }
    return -1;
}

/// Paints the strip found by stripColumn (columns from x0, `need` rows up from the ground) into
/// the front view as `layer` and rebuilds the sheet; connection widths are the caller's.
void paintStrip(SheetLayout& layout, int layer, int x0, const std::vector<int>& need, const LayoutParams& params,
                const BeforeStrip& beforeChange)
{
    LabelMap& f = layout.front;
    const int w = stripWidthPx(layout, params);
    if (beforeChange) beforeChange({x0, x0 + w, &need});
    for (int x = x0; x < x0 + w; ++x)
        for (int y = f.height - need[static_cast<std::size_t>(x)]; y < f.height; ++y) f.at(x, y) = layer;
    rebuild(layout);
}

} // namespace

void updateConnectionWidths(SheetLayout& layout)
{
    const std::vector<double> widths = sheetWidthsMm(layout);
    for (std::size_t i = 0; i < widths.size(); ++i) layout.connections[i].widthMm = widths[i];
}

bool groundStripFits(const SheetLayout& layout, int layer, const LayoutParams& params)
{
    std::vector<int> need;
    return stripColumn(layout, layer, params, false, need) >= 0;
}

LayerBoxes frontBoxes(const SheetLayout& layout) { return labelBoxes(layout.front, layout.layers.layers.size()); }

bool addGroundStrip(SheetLayout& layout, int layer, const LayoutParams& params, const BeforeStrip& beforeChange,
                    const LayerBoxes* boxes)
{
    params.validate();
    std::vector<int> need;
    const int best = stripColumn(layout, layer, params, false, need, nullptr, -1, -1, boxes);
    if (best < 0) {
        layout.notes.push_back(layerName(layer) + ": no empty column " + std::to_string(params.minConnectionMm)
                               + " mm wide below it down to the ground for a supporting strip");
        return false;
    }
    paintStrip(layout, layer, best, need, params, beforeChange);
    return true;
}

int addSupportStrip(SheetLayout& layout, int layer, const LayoutParams& params, std::string& why, int splitIndex,
                    const BeforeStrip& beforeChange, const LayerBoxes* boxes)
{
    params.validate();
    std::vector<int> need;
    int hidden = 0;
    const int best = stripColumn(layout, layer, params, true, need, &hidden, splitIndex, -1, boxes);
    if (best < 0) {
        char width[32];
        std::snprintf(width, sizeof width, "%.1f", params.minConnectionMm);
        why = std::string("no column ") + width + " mm wide runs from it to the ground without passing behind a layer in front of it or splitting one";
        return -1;
    }
    paintStrip(layout, layer, best, need, params, beforeChange);
    why.clear();
    return hidden;
}

int addStripAt(SheetLayout& layout, int layer, const LayoutParams& params, double xMm, std::string& why,
               const BeforeStrip& beforeChange)
{
    params.validate();
    std::vector<int> need;
    int hidden = 0;
    const int preferX = std::max(0, static_cast<int>(std::lround(layout.card.cardToPixel(xMm, 0).x)));
    const int best = stripColumn(layout, layer, params, true, need, &hidden, -1, preferX);
    if (best < 0) {
        why = "no column runs from it down to the ground without passing behind a layer in front of it";
        return -1;
    }
    paintStrip(layout, layer, best, need, params, beforeChange);
    why.clear();
    return hidden;
}

} // namespace origamic
