// Repair before merge (GEOMETRY.md): slivers, re-ranking for support, the repairs of the layout,
// and the merge that comes last.
#include "refinement/Refinement.h"

#include "common/Error.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <future>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <semaphore>
#include <set>
#include <thread>
#include <unordered_map>

namespace origamic {

void RefinementParams::validate() const
{
    if (!std::isfinite(minLayerAreaMm2) || minLayerAreaMm2 < 0 || minLayerAreaMm2 > 10000)
        throw ParameterError("--min-layer-area", "must be 0..10000 mm²");
    if (!std::isfinite(reRankSteps) || reRankSteps < 0 || reRankSteps > 100)
        throw ParameterError("--rerank-steps", "must be 0..100 depth steps");
    if (maxLayers < 0) throw ParameterError("--max-layers", "must not be negative (0 = no limit)");
    if (maxRounds < 0) throw ParameterError("--max-refinements", "must not be negative");
}

namespace {

std::string fmt(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string describeLayer(const LayerSet& set, int id)
{
    const Vec2 a = set.layers[static_cast<std::size_t>(id - 1)].anchorMm;
    return "layer " + std::to_string(id) + " (at " + fmt(a.x) + ", " + fmt(a.y) + " mm)";
}

double areaMm2(const LayerSet& set, int id)
{
    return set.layers[static_cast<std::size_t>(id - 1)].pixelCount / (set.card.pxPerMm * set.card.pxPerMm);
}

/// Per layer id, the layer under most of its bottom edge (0: none, or it touches the ground) and
/// the number of pixels it rests on there.
std::vector<std::pair<int, int>> restingOn(const LayerSet& set)
{
    const LabelMap& L = set.labels;
    const std::size_t n = set.layers.size();
    std::vector<std::map<int, int>> under(n + 1);
    for (int y = 0; y + 1 < L.height; ++y) {
        const std::int32_t* row = L.data() + L.index(0, y);
        const std::int32_t* below = L.data() + L.index(0, y + 1);
        for (int x = 0; x < L.width; ++x)
            if (row[x] > 0 && below[x] > 0 && below[x] != row[x]) ++under[static_cast<std::size_t>(row[x])][below[x]];
    }
    std::vector<std::pair<int, int>> out(n + 1, {0, 0});
    for (const Layer& l : set.layers) {
        if (l.touchesGround) continue;
        for (const auto& [s, count] : under[static_cast<std::size_t>(l.id)])
            if (count > out[static_cast<std::size_t>(l.id)].second) out[static_cast<std::size_t>(l.id)] = {s, count};
    }
    return out;
}

/// Eq. 4.4's order: by mean depth, ties by id.
std::vector<int> measuredOrder(const LayerSet& set)
{
    std::vector<int> ids(set.layers.size());
    std::iota(ids.begin(), ids.end(), 1);
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
        return set.layers[static_cast<std::size_t>(a - 1)].meanDepth < set.layers[static_cast<std::size_t>(b - 1)].meanDepth;
    });
    return ids;
}

bool reaches(const std::vector<std::vector<int>>& out, int from, int to)
{
    std::vector<char> seen(out.size(), 0);
    std::vector<int> stack{from};
    while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        if (v == to) return true;
        if (seen[static_cast<std::size_t>(v)]) continue;
        seen[static_cast<std::size_t>(v)] = 1;
        for (int w : out[static_cast<std::size_t>(v)]) stack.push_back(w);
    }
    return false;
}

int rigidCount(const StabilityReport& report)
{
    return static_cast<int>(std::count_if(report.layers.begin(), report.layers.end(), [](const LayerStability& s) { return s.rigid; }));
}

/// Per sheet patch of `layout`, whether the linkage of `report` lets it move.
std::vector<char> movingPatches(const SheetLayout& layout, const StabilityReport& report)
{
    std::vector<char> moves(layout.patches.size(), 0);
    for (int id : report.linkage.moving) moves[static_cast<std::size_t>(id)] = 1;
    return moves;
}

/// Sheet pixels of layer patches that do not move: a repair that stands the larger piece of a layer
/// is progress even while a smaller piece still hangs (repair 5 cuts that piece off next).
long heldPixels(const SheetLayout& layout, const StabilityReport& report)
{
    const std::vector<char> moves = movingPatches(layout, report);
    long held = 0;
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer && !moves[static_cast<std::size_t>(p.id)]) held += p.pixelCount;
    return held;
}

/// Whether `after` holds more of the card than `before`: more rigid layers, or as many and more
/// layer area standing.
bool holdsMore(const SheetLayout& layout, const StabilityReport& after, const StabilityReport& before, long heldBefore)
{
    const int a = rigidCount(after), b = rigidCount(before);
    return a > b || (a == b && heldPixels(layout, after) > heldBefore);
}

int connectionCount(const SheetLayout& layout, int layer)
{
    int n = 0;
    for (const Connection& c : layout.connections) n += (c.source == layer || c.target == layer) ? 1 : 0;
    return n;
}

/// §5.4: first a layer with no connection, then one with a single connection, then any other;
/// within a priority the smallest layer, so the big layers of the relief are kept longest.
int pickUnstableLayer(const SheetLayout& layout, const StabilityReport& report)
{
    int best = 0, bestPriority = std::numeric_limits<int>::max(), bestPixels = 0;
    for (const LayerStability& s : report.layers) {
        if (s.rigid) continue;
        const int n = connectionCount(layout, s.layer);
        const int priority = n == 0 ? 0 : n == 1 ? 1 : 2;
        const int pixels = layout.layers.layers[static_cast<std::size_t>(s.layer - 1)].pixelCount;
        if (priority < bestPriority || (priority == bestPriority && pixels < bestPixels)) {
            bestPriority = priority;
            bestPixels = pixels;
            best = s.layer;
        }
    }
    return best;
}

/// The layer `layer` joins when nothing holds it: the one it rests on, so the pile still stands
/// where it stood; else the neighbour nearest in depth (§5.4, §4.2.2). 0 when it has no neighbour.
int mergeTarget(const LayerSet& set, int layer)
{
    const auto around = layerNeighbours(set, layer);
    if (around.empty()) return 0;
    const int under = restingOn(set)[static_cast<std::size_t>(layer)].first;
    for (const auto& [b, border] : around)
        if (b == under) return b;
    const double depth = set.layers[static_cast<std::size_t>(layer - 1)].meanDepth;
    int best = 0, bestBorder = 0;
    double bestGap = std::numeric_limits<double>::max();
    for (const auto& [b, border] : around) {
        const double gap = std::abs(set.layers[static_cast<std::size_t>(b - 1)].meanDepth - depth);
        if (gap < bestGap || (gap == bestGap && border > bestBorder)) {
            bestGap = gap;
            bestBorder = border;
            best = b;
        }
    }
    return best;
}

/// The model's distance ranked once over the silhouette (ties share their mean rank), so that the
/// depth agreement of a layer set is a sum over its layers: Spearman's ρ is Pearson's r of the
/// ranks, and a layer is one value of the card. The ranks of the whole silhouette stand in for
/// those of the pixels a card keeps (they differ by the few pixels strips and cuts change).
class DepthRanks {
public:
    struct Sums {
        double n = 0, a = 0, aa = 0;  // pixels, Σ rank, Σ rank²
    };

    explicit DepthRanks(const ModelDepth& model)
    {
        const FloatMap& d = *model.distanceMm;
        const Mask& seen = *model.coverage;
        rank_.assign(d.pixels.size(), -1.0f);
        if (seen.width != d.width || seen.height != d.height) return;
        std::vector<std::size_t> idx;
        for (std::size_t i = 0; i < d.pixels.size(); ++i)
            if (seen.pixels[i]) idx.push_back(i);
        std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return d.pixels[a] < d.pixels[b]; });
        for (std::size_t i = 0; i < idx.size();) {
            std::size_t j = i;
            while (j < idx.size() && d.pixels[idx[j]] == d.pixels[idx[i]]) ++j;
            const float mean = static_cast<float>((static_cast<double>(i) + static_cast<double>(j - 1)) / 2);
            for (std::size_t k = i; k < j; ++k) rank_[idx[k]] = mean;
            i = j;
        }
        width_ = d.width;
        height_ = d.height;
    }

    /// Per layer id ([0] unused), its pixels' count and sums of model ranks.
    std::vector<Sums> sumsOf(const LayerSet& set) const
    {
        std::vector<Sums> sums(set.layers.size() + 1);
        const LabelMap& L = set.labels;
        if (L.width != width_ || L.height != height_) return sums;
        for (std::size_t i = 0; i < L.pixels.size(); ++i) {
            const std::int32_t id = L.pixels[i];
            if (id > 0 && static_cast<std::size_t>(id) < sums.size()) add(sums[static_cast<std::size_t>(id)], i);
        }
        return sums;
    }

    /// The count and sums of model ranks over the front-view pixels at `indices`.
    Sums sumsOver(const std::vector<std::size_t>& indices) const
    {
        Sums s;
        for (std::size_t i : indices)
            if (i < rank_.size()) add(s, i);
        return s;
    }

    /// ρ of the layers' pixels with each layer at `value[id]` (ties share their mean rank).
    static double agreement(const std::vector<Sums>& sums, const std::vector<double>& value)
    {
        std::vector<std::size_t> ids;
        for (std::size_t id = 1; id < sums.size(); ++id)
            if (sums[id].n > 0) ids.push_back(id);
        std::stable_sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) { return value[a] < value[b]; });
        double N = 0, Sa = 0, Saa = 0, Sb = 0, Sbb = 0, Sab = 0, before = 0;
        for (std::size_t i = 0; i < ids.size();) {
            std::size_t j = i;
            double group = 0;
            while (j < ids.size() && value[ids[j]] == value[ids[i]]) group += sums[ids[j++]].n;
            const double b = before + (group - 1) / 2;  // the tie group's mean rank
            for (std::size_t k = i; k < j; ++k) {
                const Sums& s = sums[ids[k]];
                N += s.n;
                Sa += s.a;
                Saa += s.aa;
                Sb += s.n * b;
                Sbb += s.n * b * b;
                Sab += s.a * b;
            }
            before += group;
            i = j;
        }
        if (N < 2) return 0;
        const double cov = Sab - Sa * Sb / N, va = Saa - Sa * Sa / N, vb = Sbb - Sb * Sb / N;
        return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : 0;
    }

private:
    void add(Sums& s, std::size_t i) const  // pixel i into s, where the model is seen
    {
        if (rank_[i] < 0) return;
        s.n += 1;
        s.a += rank_[i];
        s.aa += static_cast<double>(rank_[i]) * rank_[i];
    }
    std::vector<float> rank_;
    int width_ = 0, height_ = 0;
};

/// mergeTarget for a card judged by its depths: of `layer`'s neighbours, the one whose distance,
/// given to `layer`'s pixels, keeps the card's depth agreement highest (ties: the longer border).
int faithfulMergeTarget(const LayerSet& set, int layer, const DepthRanks& ranks)
{
    const auto around = layerNeighbours(set, layer);
    if (around.empty()) return 0;
    const std::vector<DepthRanks::Sums> sums = ranks.sumsOf(set);
    std::vector<double> value(set.layers.size() + 1, 0);
    for (const Layer& l : set.layers) value[static_cast<std::size_t>(l.id)] = l.distanceMm;
    int best = 0, bestBorder = 0;
    double bestRho = -2;
    for (const auto& [b, border] : around) {
        std::vector<DepthRanks::Sums> merged = sums;
        DepthRanks::Sums& into = merged[static_cast<std::size_t>(b)];
        DepthRanks::Sums& from = merged[static_cast<std::size_t>(layer)];
        into.n += from.n;
        into.a += from.a;
        into.aa += from.aa;
        from = {};
        const double rho = DepthRanks::agreement(merged, value);
        if (rho > bestRho + 1e-12 || (std::abs(rho - bestRho) <= 1e-12 && border > bestBorder)) {
            bestRho = rho;
            bestBorder = border;
            best = b;
        }
    }
    return best;
}

/// Per-layer record of the refinement, indexed like the current layer set (id − 1).
struct Record {
    std::vector<std::string> repairs;
    int measuredRank = 0;
    HoldKind strip = HoldKind::Unheld;  // GroundStrip or SupportStrip when this round gave it one
    double hiddenMm2 = 0;
    std::string chosen;      // the user's hold choice, as the report says it
    bool lifted = false;     // re-ranked to stand behind the layer it rests on
    bool liftTried = false;  // a lift was tried (and kept or undone)
};

void mergeRecords(std::vector<Record>& records, int from, int into, const std::string& line)
{
    records[static_cast<std::size_t>(into - 1)].repairs.push_back(line);
    records.erase(records.begin() + (from - 1));
}

/// Notes of the layout that name `layer` ("layer N: …"): why a repair for it failed.
std::vector<std::string> notesOf(const SheetLayout& layout, int layer)
{
    const std::string key = "layer " + std::to_string(layer) + ": ";
    std::vector<std::string> out;
    for (const std::string& n : layout.notes)
        if (n.rfind(key, 0) == 0 && std::find(out.begin(), out.end(), n.substr(key.size())) == out.end())
            out.push_back(n.substr(key.size()));
    return out;
}

/// What a strip changes of a layout (its layer set stays), to undo a strip the linkage refused
/// without copying the front view or the layers' label map each time.
struct Snapshot {
    std::vector<std::int32_t> strip;  // the front pixels the strip painted, as they were, column by column
    int x0 = 0, x1 = 0;
    std::vector<int> need;            // per column of [x0, x1): the bottom rows painted
    LabelMap sheet;
    std::vector<Patch> patches;
    std::vector<Fold> folds;
    std::vector<Connection> connections;
    std::vector<std::string> notes;
};

/// Keeps what a strip is about to change: the pixels of `area` and the sheet's patches. The sheet is
/// swapped, not copied: rebuildSheet paints every pixel of it, so the strip's sheet is drawn into the
/// snapshot's old buffer.
void keepBeforeStrip(Snapshot& kept, SheetLayout& layout, const StripArea& area)
{
    const LabelMap& f = layout.front;
    kept.x0 = area.x0;
    kept.x1 = area.x1;
    kept.need.assign(area.need->begin() + area.x0, area.need->begin() + area.x1);
    kept.strip.clear();
    for (int x = area.x0; x < area.x1; ++x)
        for (int y = f.height - kept.need[static_cast<std::size_t>(x - area.x0)]; y < f.height; ++y) kept.strip.push_back(f.at(x, y));
    std::swap(kept.sheet, layout.sheet);
    kept.patches = layout.patches;
    kept.folds = layout.folds;
    kept.connections = layout.connections;
    kept.notes = layout.notes;
}

/// Undoes a refused strip: `layout` gets back what keepBeforeStrip kept.
void undoStrip(SheetLayout& layout, Snapshot& kept)
{
    LabelMap& f = layout.front;
    std::size_t i = 0;
    for (int x = kept.x0; x < kept.x1; ++x)
        for (int y = f.height - kept.need[static_cast<std::size_t>(x - kept.x0)]; y < f.height; ++y) f.at(x, y) = kept.strip[i++];
    std::swap(kept.sheet, layout.sheet);
    layout.patches = kept.patches;
    layout.folds = kept.folds;
    layout.connections = kept.connections;
    layout.notes = kept.notes;
}

/// The strips the user chose (HoldRequest::Strip), painted before any other repair and kept
/// whatever the linkage says: the user decides the picture, the linkage whether it stands.
void buildChosenStrips(RefinementResult& result, std::vector<Record>& records, const LayoutParams& params)
{
    SheetLayout& layout = result.layout;
    bool changed = false;
    for (const Layer& l : layout.layers.layers) {
        if (l.hold.kind != HoldRequest::Kind::Strip) continue;
        Record& r = records[static_cast<std::size_t>(l.id - 1)];
        std::string why;
        const int hidden = addStripAt(layout, l.id, params, l.hold.stripXmm, why);
        if (hidden < 0) {
            r.chosen = "the strip you chose at x = " + fmt(l.hold.stripXmm) + " mm could not be built: " + why;
            layout.notes.push_back("layer " + std::to_string(l.id) + ": chosen strip: " + why);
            continue;
        }
        r.chosen = "a strip you chose, at x = " + fmt(l.hold.stripXmm) + " mm";
        r.strip = hidden > 0 ? HoldKind::SupportStrip : HoldKind::GroundStrip;
        r.hiddenMm2 = hidden / (layout.card.pxPerMm * layout.card.pxPerMm);
        changed = true;
    }
    if (changed) result.stability = assessStability(layout);
}

/// The repairs of one layout, cheapest for the picture first: connections and shelves (they keep
/// the layer's shape), then strips to the ground through empty view, then support strips in front
/// of deeper layers, first those that split no layer. A strip is kept only when the linkage then
/// holds more layers than before (GEOMETRY.md decides, not the picture); `eager` also keeps one
/// that loses nothing, for layers that only stand once their neighbours have strips too.
void repairLayout(RefinementResult& result, std::vector<Record>& records, const LayoutParams& params, bool eager = false)
{
    SheetLayout& layout = result.layout;
    bool changed = false;
    for (const LayerStability& s : result.stability.layers)
        if (!s.rigid && reinforceLayer(layout, s.layer, params)) changed = true;
    if (changed) result.stability = assessStability(layout);
    enum class Strip { Empty, Hiding, Splitting };
    thread_local Snapshot before;  // what a refused strip is undone from; its buffers serve every call
    long heldBefore = heldPixels(layout, result.stability);
    LayerBoxes boxes = frontBoxes(layout);  // the front view changes only when a strip is kept
    for (Strip kind : {Strip::Empty, Strip::Hiding, Strip::Splitting}) {
        for (std::size_t i = 0; i < result.stability.layers.size() && !result.stability.rigid; ++i) {
            const LayerStability s = result.stability.layers[i];  // the report is replaced below
            if (s.rigid) continue;
            const std::string name = "layer " + std::to_string(s.layer) + ": ";
            for (int attempt = 0; attempt < 1; ++attempt) {
                const auto keep = [&](const StripArea& area) { keepBeforeStrip(before, layout, area); };  // only when a strip is about to be painted
                std::string why;
                const int hidden = kind == Strip::Empty
                                       ? (addGroundStrip(layout, s.layer, params, keep, &boxes) ? 0 : -1)
                                       : addSupportStrip(layout, s.layer, params, why, kind == Strip::Splitting ? attempt : -1, keep, &boxes);
                if (hidden < 0) {
                    if (kind == Strip::Hiding) layout.notes.push_back(name + "support strip: " + why);
                    break;
                }
                StabilityReport after = assessStability(layout);
                if (holdsMore(layout, after, result.stability, heldBefore)
                    || (eager && rigidCount(after) >= rigidCount(result.stability) && heldPixels(layout, after) >= heldBefore)) {
                    heldBefore = heldPixels(layout, after);
                    result.stability = std::move(after);
                    Record& r = records[static_cast<std::size_t>(s.layer - 1)];
                    r.strip = hidden > 0 ? HoldKind::SupportStrip : HoldKind::GroundStrip;
                    r.hiddenMm2 = hidden / (layout.card.pxPerMm * layout.card.pxPerMm);
                    boxes = frontBoxes(layout);
                    break;
                }
                undoStrip(layout, before);  // the front view as it was, so `boxes` still holds
                layout.notes.push_back(name + (kind == Strip::Empty ? "ground strip" : "support strip")
                                       + (kind == Strip::Splitting ? " (one that splits a layer)" : "")
                                       + ": the linkage held no more layers with it");
            }
        }
    }
    updateConnectionWidths(layout);
}

/// Every layer rigid, yet connections move (with loose pieces of ground or backdrop hanging on
/// them): such a connection holds no layer, so it is taken off the card when the card is rigid
/// without it. True when the card is rigid afterwards (`result` then holds the new layout).
bool dropFlappingConnections(RefinementResult& result)
{
    const std::vector<char> moves = movingPatches(result.layout, result.stability);
    std::set<int> flapping;
    for (const Patch& p : result.layout.patches)
        if (p.kind == PatchKind::Connection && moves[static_cast<std::size_t>(p.id)]) flapping.insert(p.connection);
    if (flapping.empty()) return false;
    SheetLayout layout = result.layout;
    std::vector<Connection> kept;
    for (std::size_t i = 0; i < layout.connections.size(); ++i)
        if (!flapping.count(static_cast<int>(i))) kept.push_back(layout.connections[i]);
    layout.connections = std::move(kept);
    rebuildSheet(layout);
    updateConnectionWidths(layout);
    StabilityReport stability = assessStability(layout);
    if (!stability.rigid) return false;
    for (int c : flapping)
        result.log.push_back("took connection " + std::to_string(c) + " off the card: it held no layer and flapped on the sheet");
    result.layout = std::move(layout);
    result.stability = std::move(stability);
    return true;
}

/// Repair 5, every piece held: where some of moving `layer`'s sheet pieces are rigid and the rest
/// hold at most 5 % of its sheet area (or, with `mustHold`, nothing else could hold it), the
/// unheld pieces are cut off the card. Their front-view pixels leave `layers`; true when any did.
bool cutUnheldPieces(const RefinementResult& result, LayerSet& layers, const LayerParams& layerParams, int layer,
                     bool mustHold, std::vector<std::string>& log)
{
    const SheetLayout& layout = result.layout;
    const std::vector<char> moves = movingPatches(layout, result.stability);
    std::vector<std::size_t> cut;
    for (const LayerStability& s : result.stability.layers) {
        if (s.rigid || s.layer != layer) continue;
        long held = 0, loose = 0;
        for (const Patch& p : layout.patches)
            if (p.kind == PatchKind::Layer && p.layer == s.layer) (moves[static_cast<std::size_t>(p.id)] ? loose : held) += p.pixelCount;
        if (held == 0 || loose == 0 || (loose * 20 > held + loose && !mustHold)) continue;
        // A front pixel belongs to the sheet piece its v = y − d falls on.
        const int d = static_cast<int>(std::lround(layout.layers.layers[static_cast<std::size_t>(s.layer - 1)].distanceMm * layout.card.pxPerMm));
        const std::size_t before = cut.size();
        for (int y = 0; y < layout.front.height; ++y)
            for (int x = 0; x < layout.front.width; ++x) {
                if (layout.front.at(x, y) != s.layer || layers.labels.at(x, y) != s.layer || y + d >= layout.sheet.height) continue;
                const int piece = layout.sheet.at(x, y + d);
                if (piece >= 0 && moves[static_cast<std::size_t>(piece)]) cut.push_back(layers.labels.index(x, y));
            }
        if (cut.size() > before)
            log.push_back("cut off " + std::to_string(cut.size() - before) + " px of " + describeLayer(layers, s.layer)
                          + ": pieces of its sheet area that no fold holds (" + fmt(100.0 * loose / (held + loose)) + " % of it)");
    }
    if (cut.empty()) return false;
    clearPixels(layers, cut, layerParams);
    return true;
}

} // namespace

/// The last repair of a layer nothing else can hold: the pieces of its sheet area that no fold holds
/// but that its own pixels could not cut (cutUnheldPieces), made by a connection's or strip's edit of
/// the front view, are cut from the card as it is. True, with `result` rigid, when that holds it.
bool cutUnheldEdits(RefinementResult& result, int layer, std::vector<std::string>& log)
{
    SheetLayout layout = result.layout;
    const std::vector<char> moves = movingPatches(layout, result.stability);
    const int d = static_cast<int>(std::lround(layout.layers.layers[static_cast<std::size_t>(layer - 1)].distanceMm * layout.card.pxPerMm));
    int cut = 0;
    for (int y = 0; y < layout.front.height && y + d < layout.sheet.height; ++y)
        for (int x = 0; x < layout.front.width; ++x) {
            if (layout.front.at(x, y) != layer) continue;
            const int piece = layout.sheet.at(x, y + d);  // v = y − d (GEOMETRY.md)
            if (piece < 0 || !moves[static_cast<std::size_t>(piece)]) continue;
            layout.front.at(x, y) = 0;
            ++cut;
        }
    if (cut == 0) return false;
    rebuildSheet(layout);
    updateConnectionWidths(layout);
    StabilityReport stability = assessStability(layout);
    if (!stability.rigid) return false;
    log.push_back("cut off " + std::to_string(cut) + " px of " + describeLayer(layout.layers, layer)
                  + " that a connection or strip left with no fold holding them");
    result.layout = std::move(layout);
    result.stability = std::move(stability);
    return true;
}

double depthAgreementOf(const SheetLayout& layout, const FloatMap& distanceMm, const Mask& coverage)
{
    const LabelMap& f = layout.front;
    if (f.empty() || distanceMm.width != f.width || distanceMm.height != f.height) return 0;
    std::vector<double> model, card;
    // Every pixel up to 1024² views; beyond, a regular subsample of about a million keeps it cheap.
    const int stride = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(f.pixels.size()) / 1.0e6)));
    for (int y = 0; y < f.height; y += stride)
        for (int x = 0; x < f.width; x += stride) {
            const int id = f.at(x, y);
            if (id <= 0 || !coverage.at(x, y)) continue;
            model.push_back(distanceMm.at(x, y));
            card.push_back(layout.layers.layers[static_cast<std::size_t>(id - 1)].distanceMm);
        }
    const auto ranks = [](const std::vector<double>& v) {
        std::vector<std::size_t> idx(v.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
        std::vector<double> r(v.size());
        for (std::size_t i = 0; i < idx.size();) {
            std::size_t j = i;
            while (j < idx.size() && v[idx[j]] == v[idx[i]]) ++j;
            const double mean = (static_cast<double>(i) + static_cast<double>(j - 1)) / 2;  // ties share their mean rank
            for (std::size_t k = i; k < j; ++k) r[idx[k]] = mean;
            i = j;
        }
        return r;
    };
    const std::vector<double> a = ranks(model), b = ranks(card);
    const double n = static_cast<double>(a.size());
    if (n < 2) return 0;
    const double mean = (n - 1) / 2;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - mean) * (b[i] - mean);
        saa += (a[i] - mean) * (a[i] - mean);
        sbb += (b[i] - mean) * (b[i] - mean);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

void absorbSlivers(LayerSet& set, const LayerParams& layerParams, const RefinementParams& params,
                   std::vector<std::string>& log)
{
    for (;;) {
        int smallest = 0;
        for (const Layer& l : set.layers)
            if (areaMm2(set, l.id) < params.minLayerAreaMm2
                && (smallest == 0 || l.pixelCount < set.layers[static_cast<std::size_t>(smallest - 1)].pixelCount))
                smallest = l.id;
        if (smallest == 0 || set.layers.size() <= 1) return;
        const auto around = layerNeighbours(set, smallest);
        const std::string what = describeLayer(set, smallest) + ", " + fmt(areaMm2(set, smallest)) + " mm²";
        if (around.empty()) {
            log.push_back("cut away " + what + ": smaller than --min-layer-area and touching no other layer");
            removeLayer(set, smallest, layerParams);
            continue;
        }
        const auto into = std::max_element(around.begin(), around.end(), [](const auto& a, const auto& b) {
            return a.second < b.second || (a.second == b.second && a.first > b.first);
        })->first;
        log.push_back("absorbed " + what + " into " + describeLayer(set, into) + ": smaller than --min-layer-area");
        mergeLayers(set, smallest, into, layerParams);
    }
}

int restingLayer(const LayerSet& set, int id)
{
    if (id < 1 || static_cast<std::size_t>(id) > set.layers.size()) return 0;
    return restingOn(set)[static_cast<std::size_t>(id)].first;
}

bool mayLift(const LayerSet& set, int id, const LayerParams& layerParams, const RefinementParams& params)
{
    const int under = restingLayer(set, id);
    if (under == 0) return false;
    const Layer& l = set.layers[static_cast<std::size_t>(id - 1)];
    const Layer& s = set.layers[static_cast<std::size_t>(under - 1)];
    return l.measuredMm - s.measuredMm <= params.reRankSteps * layerParams.kappaMm + 1e-9;
}

std::vector<int> rankForSupport(LayerSet& set, const LayerParams& layerParams, const RefinementParams& params,
                                const std::vector<char>& lift, std::vector<int>* measuredRank)
{
    const int n = static_cast<int>(set.layers.size());
    quantizeDepths(set, layerParams);  // eq. 4.4 / paper eq. 4, and the user's moves
    std::vector<int> rank(static_cast<std::size_t>(n) + 1, 0);
    for (const Layer& l : set.layers) rank[static_cast<std::size_t>(l.id)] = l.rank;
    if (measuredRank) *measuredRank = rank;
    // A user's move to another rank is a decision the refinement does not overrule.
    const bool userRanks = std::any_of(set.layers.begin(), set.layers.end(), [](const Layer& l) { return l.rankOverride >= 0; });
    if (n < 2 || userRanks) return rank;

    const std::vector<int> order = measuredOrder(set);
    std::vector<int> place(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) place[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    // Constraints "under is in front of over" from each layer's rest; those already true first,
    // then the reorders the measured depths allow, each kept unless it closes a cycle.
    struct Edge {
        int under, over, contact;
        bool holds;
    };
    std::vector<Edge> edges;
    const auto rests = restingOn(set);
    const double slackMm = params.reRankSteps * layerParams.kappaMm;
    for (const Layer& l : set.layers) {
        const auto [under, contact] = rests[static_cast<std::size_t>(l.id)];
        if (under == 0 || static_cast<std::size_t>(l.id) >= lift.size() || !lift[static_cast<std::size_t>(l.id)]) continue;
        const bool holds = place[static_cast<std::size_t>(under)] < place[static_cast<std::size_t>(l.id)];
        const double gap = l.measuredMm - set.layers[static_cast<std::size_t>(under - 1)].measuredMm;
        if (holds || gap <= slackMm + 1e-9) edges.push_back({under, l.id, contact, holds});
    }
    // The user's shelves come first, whatever the measured depths say: a choice, not a guess.
    for (const Layer& l : set.layers) {
        if (l.hold.kind != HoldRequest::Kind::Shelf) continue;
        const int under = layerAt(set, l.hold.onMm);
        if (under == 0 || under == l.id) continue;
        edges.erase(std::remove_if(edges.begin(), edges.end(), [&](const Edge& e) { return e.over == l.id; }), edges.end());
        edges.push_back({under, l.id, std::numeric_limits<int>::max(), true});
    }
    std::stable_sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
        return a.holds != b.holds ? a.holds : a.contact > b.contact;
    });
    std::vector<std::vector<int>> out(static_cast<std::size_t>(n) + 1);
    std::vector<int> indegree(static_cast<std::size_t>(n) + 1, 0);
    for (const Edge& e : edges) {
        if (reaches(out, e.over, e.under)) continue;
        out[static_cast<std::size_t>(e.under)].push_back(e.over);
        ++indegree[static_cast<std::size_t>(e.over)];
    }
    // Kahn's order, always taking the free layer earliest in the measured order: the fewest moves.
    std::set<std::pair<int, int>> free;
    for (int id = 1; id <= n; ++id)
        if (indegree[static_cast<std::size_t>(id)] == 0) free.insert({place[static_cast<std::size_t>(id)], id});
    std::vector<int> sequence;
    while (!free.empty()) {
        const int id = free.begin()->second;
        free.erase(free.begin());
        sequence.push_back(id);
        for (int w : out[static_cast<std::size_t>(id)])
            if (--indegree[static_cast<std::size_t>(w)] == 0) free.insert({place[static_cast<std::size_t>(w)], w});
    }
    int count = set.rankCount;
    if (layerParams.mode == DepthMode::Rank) {
        for (int i = 0; i < n; ++i) rank[static_cast<std::size_t>(sequence[static_cast<std::size_t>(i)])] = i;
        count = n;
    } else {
        // Longest path (paper eq. 4): push a layer one step behind what it rests on, never forward.
        for (int id : sequence)
            for (int w : out[static_cast<std::size_t>(id)])
                rank[static_cast<std::size_t>(w)] = std::max(rank[static_cast<std::size_t>(w)], rank[static_cast<std::size_t>(id)] + 1);
        for (int id = 1; id <= n; ++id) count = std::max(count, rank[static_cast<std::size_t>(id)] + 1);
    }
    setDepthRanks(set, rank, count, layerParams);
    return rank;
}

namespace {

/// How a run of the loop starts: which layers stand behind what they rest on from the start.
enum class Start {
    Measured,   ///< The measured order; a layer is lifted only when it is about to be merged.
    Lifted,     ///< Every layer that may be lifted stands behind what it rests on.
    PaperMerge, ///< Thesis §4.2.2 first: layers no ground and no shallower neighbour holds are merged.
    Strips,     ///< The measured order, every strip kept that loses nothing (held together, not one by one).
    Faithful,   ///< As Lifted, but a layer nothing holds joins the neighbour that keeps the card's depths truest
                ///< to the model's (only with the model's depth, ModelDepth).
};

const char* startName(Start s)
{
    switch (s) {
    case Start::Measured: return "the measured depth order";
    case Start::Lifted: return "every layer behind what it rests on";
    case Start::PaperMerge: return "the thesis' §4.2.2 merges";
    case Start::Strips: return "strips for every floating layer";
    case Start::Faithful: return "every layer behind what it rests on, merged to keep the model's depths";
    }
    return "";
}

// True when this start can no longer beat a rigid card another start or cut kept with `toBeat`
// layers of at least 1 %. Merges and cuts never add a layer, but two layers under 1 % merged can
// reach it, so every layer left counts: the bound holds whichever start finishes first, and the card
// chosen does not depend on the threads' timing. A user's chosen hold outranks layers (CardMerit).
bool cannotWin(const LayerSet& set, const std::atomic<int>& toBeat)
{
    const bool holdChosen = std::any_of(set.layers.begin(), set.layers.end(),
                                        [](const Layer& l) { return l.hold.kind != HoldRequest::Kind::None; });
    return !holdChosen && static_cast<int>(set.layers.size()) < toBeat.load();
}

/// The starts often lay out the very layers another start already laid out (10 % of the bunny's
/// repair time, 21 % of the cow's, 25 % of the dino's were such rounds again): a round's layout and
/// repairs are a function of its layers, so one refinement keeps its rounds by those layers and its
/// starts share them; a start wanting a round another is making waits for it. Rasters are kept as
/// runs, and the memo stops growing past kMemoBytes.
class RoundMemo {
public:
    explicit RoundMemo(bool enabled) : enabled_(enabled) {}

    /// What a round reads of its layers: the front view, each layer's distance, size and chosen
    /// hold, and κ (layoutCard, the repairs and the linkage read no other field; the others, which
    /// merges in another order can leave different, are the current set's on recall).
    struct LayerKey {
        double distanceMm = 0;
        int pixelCount = 0;
        HoldRequest hold;
        bool operator==(const LayerKey&) const = default;
    };
    struct Key {
        CardSpec card;
        int width = 0, height = 0;
        std::vector<std::pair<std::int32_t, std::int32_t>> labels;  // runs: label, length
        std::vector<LayerKey> layers;
        double kappaMm = 0;
        bool eager = false;  // Start::Strips keeps strips that lose nothing
        bool operator==(const Key&) const = default;
    };

    static Key keyOf(const LayerSet& set, bool eager)
    {
        Key key{set.card, set.labels.width, set.labels.height, packRuns(set.labels), {}, set.kappaMm, eager};
        for (const Layer& l : set.layers) key.layers.push_back({l.distanceMm, l.pixelCount, l.hold});
        return key;
    }

    /// True, with the round's outcome filled in, when a round of these layers was kept. False: the
    /// caller makes the round and must keep() it, or release() it if it gives up.
    /// A start that holds one of `slot`'s places gives it up while it waits.
    bool recall(const Key& key, const LayerSet& set, RefinementResult& result, std::vector<Record>& records,
                StabilityReport& laidOut, std::counting_semaphore<>* slot)
    {
        if (!enabled_) return false;
        const std::uint64_t hash = hashOf(key);
        std::unique_lock lock(mutex_);
        std::shared_ptr<const Round> found;
        for (;;) {
            found = find(hash, key);
            if (found || !making(hash, key)) break;
            if (slot) slot->release();
            made_.wait(lock);
            if (slot) {  // the memo's lock is not held while a place is awaited: its holders may need it
                lock.unlock();
                slot->acquire();
                lock.lock();
            }
        }
        if (!found) {
            making_.emplace(hash, key);
            return false;
        }
        ++shared_;
        lock.unlock();
        const Round& round = *found;
        result.layout = round.layout;
        result.layout.layers = set;  // as layoutCard copies them: no round changes them
        round.rasters.unpack({&result.layout.front, &result.layout.sheet});
        // The motions are most of a report's size: made again from the layout, as the round made them.
        result.stability = round.moved ? assessStability(result.layout) : round.stability;
        laidOut = round.laidOut;
        for (std::size_t i = 0; i < records.size(); ++i) {
            records[i].strip = round.records[i].strip;
            records[i].hiddenMm2 = round.records[i].hiddenMm2;
            if (key.layers[i].hold.kind == HoldRequest::Kind::Strip) records[i].chosen = round.records[i].chosen;
        }
        return true;
    }

    void keep(Key key, RefinementResult& result, const std::vector<Record>& records, const StabilityReport& laidOut)
    {
        if (!enabled_) return;
        auto round = std::make_shared<Round>();
        round->key = std::move(key);
        // The shell only (its rasters and layers moved aside meanwhile): copies of the rasters freed
        // again would leave holes in the heap that the next rasters cannot use.
        SheetLayout& l = result.layout;
        round->rasters.keep({&l.front, &l.sheet});
        LabelMap front = std::move(l.front), sheet = std::move(l.sheet);
        LayerSet layers = std::move(l.layers);
        round->layout = l;  // the rasters' sizes without their pixels
        l.front = std::move(front);
        l.sheet = std::move(sheet);
        l.layers = std::move(layers);
        round->stability = result.stability;
        round->moved = !round->stability.linkage.modes.empty();
        round->stability.linkage.modes.clear();
        round->laidOut = laidOut;
        for (const Record& r : records) round->records.push_back({r.strip, r.hiddenMm2, r.chosen});
        const std::size_t bytes = sizeof(LabelRuns::value_type) * (round->key.labels.size() + round->rasters.runCount())
            + sizeof(ContourPoint) * round->layout.contour.size();
        const std::uint64_t hash = hashOf(round->key);
        {
            std::lock_guard lock(mutex_);
            erase(hash, round->key);
            if (bytes_ + bytes <= kMemoBytes && !find(hash, round->key)) {
                bytes_ += bytes;
                rounds_.emplace(hash, std::move(round));
            }
        }
        made_.notify_all();
    }

    int shared() const { return shared_; }

    void release(const Key& key)
    {
        {
            std::lock_guard lock(mutex_);
            erase(hashOf(key), key);
        }
        made_.notify_all();
    }

private:
    static constexpr std::size_t kMemoBytes = std::size_t{256} << 20;
    struct RecordOut {  // what a round writes to a record
        HoldKind strip = HoldKind::Unheld;
        double hiddenMm2 = 0;
        std::string chosen;
    };
    struct Round {
        Key key;
        SheetLayout layout;  // without its layers, and its rasters kept as runs
        PackedMaps<2> rasters;  // front, sheet
        StabilityReport stability, laidOut;  // after the repairs (without motions), and before them
        bool moved = false;                  // the report after the repairs had motions
        std::vector<RecordOut> records;
    };

    bool making(std::uint64_t hash, const Key& key) const
    {
        const auto [from, to] = making_.equal_range(hash);
        return std::any_of(from, to, [&](const auto& e) { return e.second == key; });
    }
    void erase(std::uint64_t hash, const Key& key)
    {
        const auto [from, to] = making_.equal_range(hash);
        const auto it = std::find_if(from, to, [&](const auto& e) { return e.second == key; });
        if (it != to) making_.erase(it);
    }
    std::shared_ptr<const Round> find(std::uint64_t hash, const Key& key) const
    {
        const auto [from, to] = rounds_.equal_range(hash);
        const auto it = std::find_if(from, to, [&](const auto& e) { return e.second->key == key; });
        return it == to ? nullptr : it->second;
    }
    static std::uint64_t hashOf(const Key& key)
    {
        std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the runs and the layers' distances
        const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
        for (const auto& [label, length] : key.labels)
            mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(label)) << 32) | static_cast<std::uint32_t>(length));
        for (const LayerKey& l : key.layers) mix(static_cast<std::uint64_t>(std::llround(l.distanceMm * 1000)));
        mix(key.eager);
        return h;
    }

    std::mutex mutex_;
    std::condition_variable made_;
    std::unordered_multimap<std::uint64_t, std::shared_ptr<const Round>> rounds_;  // kept
    std::unordered_multimap<std::uint64_t, Key> making_;  // being made by a start
    std::size_t bytes_ = 0;
    int shared_ = 0;
    const bool enabled_;
};

/// The rasters the refinement's starts may hold at once before they take turns.
constexpr std::size_t kStartsBytes = std::size_t{256} << 20;

/// A result whose front view, sheet and layer labels wait as runs (at 2048² they are 67 MB as
/// pixels) while it waits to be compared or restored.
struct PackedResult {
    RefinementResult shell;  // the rasters' sizes without their pixels
    PackedMaps<3> rasters;   // front view, sheet, layer labels

    /// Keeps a copy of `r`, which is left as it was.
    void keep(RefinementResult& r)
    {
        SheetLayout& l = r.layout;
        rasters.keep({&l.front, &l.sheet, &l.layers.labels});
        LabelMap f = std::move(l.front), s = std::move(l.sheet), b = std::move(l.layers.labels);
        shell = r;
        l.front = std::move(f);
        l.sheet = std::move(s);
        l.layers.labels = std::move(b);
    }
    /// Keeps `r` itself.
    void park(RefinementResult&& r)
    {
        shell = std::move(r);
        rasters.park(mapsOf(shell.layout));
    }
    void restore(RefinementResult& r) const
    {
        r = shell;
        rasters.unpack(mapsOf(r.layout));
    }
    RefinementResult take()
    {
        RefinementResult r = std::move(shell);
        rasters.unpack(mapsOf(r.layout));
        return r;
    }

private:
    static std::array<LabelMap*, 3> mapsOf(SheetLayout& l) { return {&l.front, &l.sheet, &l.layers.labels}; }
};

RefinementResult runLoop(LayerSet layers, const LayerParams& layerParams, const LayoutParams& layoutParams,
                         const RefinementParams& params, const std::function<bool()>& cancelled, Start start,
                         const std::atomic<int>& toBeat, RoundMemo& memo, const DepthRanks* ranks,
                         std::counting_semaphore<>* slot = nullptr)
{
    const auto targetOf = [&](int layer) {
        return start == Start::Faithful && ranks ? faithfulMergeTarget(layers, layer, *ranks) : mergeTarget(layers, layer);
    };
    RefinementResult result;
    if (start == Start::PaperMerge) {
        const std::size_t before = layers.notes.size();
        mergeOrphans(layers, layerParams);
        for (std::size_t i = before; i < layers.notes.size(); ++i) result.log.push_back(layers.notes[i].message);
    }
    if (cannotWin(layers, toBeat)) {
        result.layout = layoutCard(layers, layoutParams);
        result.stability = result.initialStability = assessStability(result.layout);
        result.failure = kAbandonedFailure;
        return result;
    }
    std::vector<Record> records(layers.layers.size());
    for (const Layer& l : layers.layers) {
        Record& r = records[static_cast<std::size_t>(l.id - 1)];
        r.lifted = (start == Start::Lifted || start == Start::Faithful) && mayLift(layers, l.id, layerParams, params);
        r.liftTried = r.lifted || start == Start::PaperMerge;
        if (l.hold.kind == HoldRequest::Kind::Shelf) r.lifted = r.liftTried = true;  // rankForSupport stands it on its shelf
    }
    // The best card of the rounds since the last merge: a lift that held fewer layers is undone.
    // Its rasters wait as runs (at 2048² they are 67 MB per start as pixels, and seldom read again).
    struct Best {
        int rigid = -1;
        long held = 0;
        PackedResult kept;
        std::vector<Record> records;
    };
    Best best;
    for (int round = 0;; ++round) {
        // Re-ranking: the layers lifted so far stand behind what they rest on.
        std::vector<char> lift(layers.layers.size() + 1, 0);
        for (const Layer& l : layers.layers) lift[static_cast<std::size_t>(l.id)] = records[static_cast<std::size_t>(l.id - 1)].lifted;
        std::vector<int> measured;
        rankForSupport(layers, layerParams, params, lift, &measured);
        for (const Layer& l : layers.layers) {
            Record& r = records[static_cast<std::size_t>(l.id - 1)];
            r.measuredRank = measured[static_cast<std::size_t>(l.id)];
            r.strip = HoldKind::Unheld;
            r.hiddenMm2 = 0;
        }
        RoundMemo::Key key = RoundMemo::keyOf(layers, start == Start::Strips);
        StabilityReport laidOut;
        const bool stale = cancelled && cancelled();
        // The last round's rasters go before the memo's or a new layout's come, and before a wait for
        // another start's round: 64 MB a start at 2048².
        result.layout = {};
        if (stale || !memo.recall(key, layers, result, records, laidOut, slot)) {
            try {
                result.layout = layoutCard(layers, layoutParams);
                result.stability = laidOut = assessStability(result.layout);
                laidOut.linkage.modes.clear();  // kept for its verdicts (initialStability), not its motions
                if (!laidOut.rigid && stale) {  // a stale run stops before its repairs
                    if (round == 0) result.initialStability = laidOut;
                    result.cancelled = true;
                    result.failure = "cancelled";
                    result.log.clear();  // the caller drops a cancelled card; its first layout is all it keeps
                    return result;
                }
                buildChosenStrips(result, records, layoutParams);
                repairLayout(result, records, layoutParams, start == Start::Strips);
            } catch (...) {
                memo.release(key);  // the starts waiting for this round make it themselves
                throw;
            }
            memo.keep(std::move(key), result, records, laidOut);
        }
        if (round == 0) result.initialStability = laidOut;
        if (result.stability.rigid) break;

        // A lift that held no more layers than the card before it is undone, and not tried again.
        const int rigid = rigidCount(result.stability);
        const long held = heldPixels(result.layout, result.stability);
        if (best.rigid >= 0 && (rigid < best.rigid || (rigid == best.rigid && held <= best.held))) {
            std::vector<Record> kept = best.records;
            for (std::size_t i = 0; i < kept.size(); ++i) kept[i].liftTried = kept[i].liftTried || records[i].liftTried;
            const StabilityReport initial = result.initialStability;
            best.kept.restore(result);
            result.initialStability = initial;
            records = std::move(kept);
        } else {
            best.rigid = rigid;
            best.held = held;
            best.kept.keep(result);
            best.records = records;
        }

        if (round >= params.maxRounds) {
            std::string why;
            for (const LayerStability& s : result.stability.layers)
                if (!s.rigid) {
                    why = describeLayer(result.layout.layers, s.layer) + ": " + s.reason;
                    break;
                }
            result.failure = "the card is still not rigid after " + std::to_string(params.maxRounds)
                + " refinement rounds; " + (why.empty() ? "a connection or loose piece moves" : why);
            break;
        }
        const SheetLayout& layout = result.layout;
        const int unstable = pickUnstableLayer(layout, result.stability);
        if (unstable == 0 && dropFlappingConnections(result)) break;
        if (unstable == 0) {
            // Every layer is rigid and a piece between them moves: merging layers cannot help.
            std::string ids;
            for (int id : result.stability.linkage.moving) {
                const Patch& patch = layout.patches[static_cast<std::size_t>(id)];
                ids += (ids.empty() ? "" : ", ") + std::to_string(id) + " ("
                    + (patch.kind == PatchKind::Connection ? "connection " + std::to_string(patch.connection)
                       : patch.kind == PatchKind::Layer    ? "layer " + std::to_string(patch.layer)
                       : patch.kind == PatchKind::Ground   ? std::string("a loose piece of ground")
                                                           : std::string("a loose piece of backdrop"))
                    + ")";
            }
            result.failure = "every layer is rigid, but sheet patch"
                + std::string(result.stability.linkage.moving.size() == 1 ? " " : "es ") + ids
                + " can still move, and the refinement only merges layers that move";
            break;
        }
        // Re-ranking before merging: stand the layer behind what it rests on, on that layer's shelf.
        // Every unstable layer that may be lifted is lifted in one round (one layout, not one per
        // layer); if the card then holds no more layers, the whole lift is undone above.
        Record& u = records[static_cast<std::size_t>(unstable - 1)];
        if (!u.lifted && !u.liftTried && mayLift(layers, unstable, layerParams, params)) {
            for (const LayerStability& s : result.stability.layers) {
                Record& r = records[static_cast<std::size_t>(s.layer - 1)];
                if (s.rigid || r.lifted || r.liftTried || !mayLift(layers, s.layer, layerParams, params)) continue;
                r.lifted = true;
                r.liftTried = true;
            }
            continue;
        }
        if (!u.lifted && !u.liftTried && restingLayer(layers, unstable) != 0)
            u.repairs.push_back("re-ranking: its measured depth lies more than --rerank-steps behind the layer it rests on");
        u.liftTried = true;
        // Repair 5: cut off the unheld pieces of a layer whose other pieces stand (the layers change
        // only when it cuts, so the merge target found first stands otherwise).
        const int into = targetOf(unstable);
        if (cutUnheldPieces(result, layers, layerParams, unstable, into == 0, result.log)) {
            records.assign(layers.layers.size(), Record{});  // pieces cut, layers renumbered: start the records afresh
            best = Best{};
            continue;
        }
        if (into == 0 && cutUnheldEdits(result, unstable, result.log)) break;
        if (into == 0) {
            result.failure = describeLayer(layers, unstable) + " is not rigid and has no neighbouring layer to merge into: "
                + result.stability.layers[static_cast<std::size_t>(unstable - 1)].reason;
            break;
        }
        std::string line = "merged " + describeLayer(layers, unstable) + " into " + describeLayer(layers, into);
        const std::vector<std::string> tried = notesOf(layout, unstable);
        if (!tried.empty()) line += " (" + tried.back() + ")";
        if (const HoldRequest::Kind chose = layers.layers[static_cast<std::size_t>(unstable - 1)].hold.kind;
            chose != HoldRequest::Kind::None)
            line += std::string("; the ") + (chose == HoldRequest::Kind::Shelf ? "shelf" : "strip") + " you chose did not hold it";
        result.log.push_back(line);
        mergeRecords(records, unstable, into, "took in " + describeLayer(layers, unstable) + ", which nothing else held");
        mergeLayers(layers, unstable, into, layerParams);
        best = Best{};
        if (cannotWin(layers, toBeat)) {
            result.failure = kAbandonedFailure;
            return result;
        }
    }

    result.holds = holdsOf(result.layout, result.stability);
    for (LayerHold& h : result.holds) {
        Record& r = records[static_cast<std::size_t>(h.layer - 1)];
        if (h.kind == HoldKind::Ground && r.strip != HoldKind::Unheld) {
            h.kind = r.strip;
            h.hiddenMm2 = r.hiddenMm2;
        }
        const Layer& card = result.layout.layers.layers[static_cast<std::size_t>(h.layer - 1)];
        if (card.hold.kind == HoldRequest::Kind::Shelf) {
            const int on = layerAt(result.layout.layers, card.hold.onMm);
            h.chosen = h.kind == HoldKind::Shelf && h.onLayer == on;
            r.chosen = h.chosen ? "stands on the shelf you chose, layer " + std::to_string(on) + "'s"
                                : "the shelf you chose on layer " + std::to_string(on) + " does not hold it";
        } else if (card.hold.kind == HoldRequest::Kind::Strip) {
            h.chosen = h.kind == HoldKind::GroundStrip || h.kind == HoldKind::SupportStrip;
        }
        if (!r.chosen.empty()) {
            h.repairs.insert(h.repairs.begin(), r.chosen);
            result.log.push_back(describeLayer(result.layout.layers, h.layer) + ": " + r.chosen);
        }
        h.measuredRank = r.measuredRank;
        h.depthErrorMm = std::abs(h.rank - h.measuredRank) * result.layout.layers.kappaMm;
        h.repairs.insert(h.repairs.end(), r.repairs.begin(), r.repairs.end());
        if (!h.rigid)
            for (const std::string& n : notesOf(result.layout, h.layer)) h.repairs.push_back(n);
        if (h.rank != h.measuredRank)
            result.log.push_back("re-ranked " + describeLayer(result.layout.layers, h.layer) + " from rank "
                                 + std::to_string(h.measuredRank) + " to " + std::to_string(h.rank) + " ("
                                 + fmt(h.depthErrorMm) + " mm from its measured place) so it stands behind what it rests on");
        if (h.kind == HoldKind::GroundStrip || h.kind == HoldKind::SupportStrip)
            result.log.push_back("stood " + describeLayer(result.layout.layers, h.layer) + " on the ground with a "
                                 + holdKindName(h.kind)
                                 + (h.kind == HoldKind::SupportStrip ? " hiding " + fmt(h.hiddenMm2) + " mm² of a deeper layer" : std::string()));
    }
    return result;
}

/// A layer merged while the layers around it still moved may stand once the card around it is
/// rigid (a snout in front of a face needs the face on the ground before a strip can pass in
/// front of it): each layer of at least 1 % that the finished card took in is split out of it
/// again, those whose own depth would raise the depth agreement most first, and the loop is run
/// again from there; the new card is kept when it is better by CardMerit.
void reviveMerged(RefinementResult& result, CardMerit& merit, const LayerSet& initial, const LayerParams& layerParams,
                  const LayoutParams& layoutParams, const RefinementParams& params, const std::function<bool()>& cancelled,
                  RoundMemo& memo, const DepthRanks& ranks, const ModelDepth& model, const Mask& silhouette)
{
    constexpr int kRevivals = 3, kTriesPerPass = 2;  // each try is a run of the loop: a bound on their cost
    constexpr double kMinGain = 0.02;                 // a revival must be worth a rerun of the loop
    std::set<std::vector<int>> tried;
    long area = 0;
    for (const Layer& l : initial.layers) area += l.pixelCount;
    const long minPixels = std::max(1L, area / 100);
    // Each initial layer's pixels; per pass, the card's layer that holds most of them.
    std::vector<std::vector<std::size_t>> pixelsOf(initial.layers.size() + 1);
    for (std::size_t i = 0; i < initial.labels.pixels.size(); ++i)
        if (initial.labels.pixels[i] > 0) pixelsOf[static_cast<std::size_t>(initial.labels.pixels[i])].push_back(i);
    for (int pass = 0; pass < kRevivals; ++pass) {
        const LayerSet& card = result.layout.layers;
        if (card.labels.pixels.size() != initial.labels.pixels.size()) return;
        const std::vector<DepthRanks::Sums> sums = ranks.sumsOf(card);
        std::vector<double> value(card.layers.size() + 2, 0);
        for (const Layer& l : card.layers) value[static_cast<std::size_t>(l.id)] = l.distanceMm;
        const double base = DepthRanks::agreement(sums, value);
        struct Candidate {
            double gain;
            int into, from;
            std::vector<std::size_t> pixels;
        };
        std::vector<Candidate> candidates;
        for (const Layer& l : initial.layers) {
            if (l.pixelCount < minPixels || tried.count(l.segments)) continue;
            std::map<int, std::vector<std::size_t>> byCard;
            for (std::size_t i : pixelsOf[static_cast<std::size_t>(l.id)])
                if (card.labels.pixels[i] > 0) byCard[card.labels.pixels[i]].push_back(i);
            auto most = std::max_element(byCard.begin(), byCard.end(),
                                         [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
            if (most == byCard.end() || static_cast<long>(most->second.size()) < minPixels) continue;
            const Layer& into = card.layers[static_cast<std::size_t>(most->first - 1)];
            if (into.segments == l.segments || into.pixelCount <= static_cast<int>(most->second.size())) continue;
            // Its depth half a step in front of or behind the layer that took it in, as a requantization would.
            std::vector<DepthRanks::Sums> split = sums;
            split.push_back(ranks.sumsOver(most->second));
            DepthRanks::Sums& rest = split[static_cast<std::size_t>(into.id)];
            rest.n -= split.back().n;
            rest.a -= split.back().a;
            rest.aa -= split.back().aa;
            value.back() = into.distanceMm + (l.measuredMm > into.measuredMm ? 0.5 : -0.5) * card.kappaMm;
            const double gain = DepthRanks::agreement(split, value) - base;
            if (gain > kMinGain) candidates.push_back({gain, into.id, l.id, std::move(most->second)});
        }
        std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.gain > b.gain; });
        // The pass's tries run side by side (the starts' threads are done); the best card of them wins.
        struct Try {
            std::string name, into;
            RefinementResult result;
            CardMerit merit;
        };
        const auto attempt = [&](const Candidate& c) {
            const Layer& like = initial.layers[static_cast<std::size_t>(c.from - 1)];
            Try t{describeLayer(initial, like.id), describeLayer(card, c.into), {}, {}};
            LayerSet set = card;
            if (splitLayer(set, c.into, c.pixels, like, layerParams) == 0) return t;
            std::atomic<int> none{0};
            t.result = runLoop(std::move(set), layerParams, layoutParams, params, cancelled, Start::Measured, none, memo, &ranks);
            t.merit = meritOf(t.result.layout, t.result.stability, t.result.failure, t.result.holds, silhouette);
            if (t.merit.rigid) t.merit.agreement = depthAgreementOf(t.result.layout, *model.distanceMm, *model.coverage);
            return t;
        };
        const std::size_t n = std::min(candidates.size(), static_cast<std::size_t>(kTriesPerPass));
        if (n == 0) return;
        for (std::size_t c = 0; c < n; ++c) tried.insert(initial.layers[static_cast<std::size_t>(candidates[c].from - 1)].segments);
        // The tries read only the card's layers: its front view and sheet wait as runs meanwhile (48 MB at 2048²).
        ParkedMaps<2> parked({&result.layout.front, &result.layout.sheet});
        std::vector<std::future<Try>> later;
        for (std::size_t c = 1; c < n; ++c) later.push_back(std::async(std::launch::async, attempt, std::cref(candidates[c])));
        std::vector<Try> tries;
        if (n > 0) tries.push_back(attempt(candidates[0]));
        for (auto& f : later) tries.push_back(f.get());
        Try* best = nullptr;
        for (Try& t : tries) {
            if (t.result.cancelled) return;
            if (merit < t.merit && (!best || best->merit < t.merit)) best = &t;  // ties keep the likelier try
        }
        const bool better = best != nullptr;
        if (better) {
            std::vector<std::string> log = std::move(result.log);
            char rho[64];
            std::snprintf(rho, sizeof rho, "%.2f → %.2f", merit.agreement, best->merit.agreement);
            log.push_back("split " + best->name + " out of " + best->into + " again once the card stood (depth agreement "
                          + rho + "), and refined from there:");
            for (std::string& line : best->result.log) log.push_back("  " + line);
            best->result.log = std::move(log);
            best->result.initialStability = std::move(result.initialStability);
            best->result.sharedRounds = result.sharedRounds;
            parked.dismiss();  // replaced whole
            result = std::move(best->result);
            merit = best->merit;
        }
        if (!better) return;
    }
}

} // namespace

RefinementResult refine(LayerSet layers, const LayerParams& layerParams, const LayoutParams& layoutParams,
                        const RefinementParams& params, const std::function<bool()>& cancelled,
                        std::atomic<int>* layersToBeat, ModelDepth model)
{
    params.validate();
    std::vector<std::string> log;
    absorbSlivers(layers, layerParams, params, log);
    // A simpler card on request: the smallest layer joins what it rests on until few enough are left.
    while (params.maxLayers > 0 && static_cast<int>(layers.layers.size()) > params.maxLayers) {
        int smallest = 1;
        for (const Layer& l : layers.layers)
            if (l.pixelCount < layers.layers[static_cast<std::size_t>(smallest - 1)].pixelCount) smallest = l.id;
        const int into = mergeTarget(layers, smallest);
        if (into == 0) {
            log.push_back("cut away " + describeLayer(layers, smallest) + " for --max-layers: it touches no other layer");
            removeLayer(layers, smallest, layerParams);
            continue;
        }
        log.push_back("merged " + describeLayer(layers, smallest) + " into " + describeLayer(layers, into)
                      + " for --max-layers " + std::to_string(params.maxLayers));
        mergeLayers(layers, smallest, into, layerParams);
    }
    if (cancelled && cancelled()) {  // a stale run stops before its repairs, with its first layout
        RefinementResult r;
        r.layout = layoutCard(layers, layoutParams);
        r.stability = r.initialStability = assessStability(r.layout);
        r.cancelled = true;
        r.failure = "cancelled";
        return r;
    }
    // Four starts of the same loop, five with the model's depth; the card its users would choose
    // wins (CardMerit, with the depth agreement measured when the model's depth is known). Each
    // start has a thread of its own, as many running as there are cores (the faithful one shares the
    // lifted start's rounds until their merges part).
    Mask silhouette(layers.labels.width, layers.labels.height, 0);
    for (std::size_t i = 0; i < silhouette.pixels.size(); ++i) silhouette.pixels[i] = layers.labels.pixels[i] > 0 ? 1 : 0;
    std::atomic<int> ownBound{0};
    RoundMemo memo(params.shareRounds);
    std::atomic<int>& toBeat = layersToBeat ? *layersToBeat : ownBound;
    std::optional<DepthRanks> ranks;
    if (model) ranks.emplace(model);
    // Every start runs at once unless their rasters (about ten of the front view's size each: layers,
    // layout, a strip's undo, the sheet's owners) would pass kStartsBytes; then as many as there are
    // cores. Which start runs first changes no card: a start is abandoned only once it cannot win.
    const std::size_t perStart = 10 * sizeof(std::int32_t) * std::max<std::size_t>(1, layers.labels.pixels.size());
    const std::ptrdiff_t starts = 5, cores = std::clamp<std::ptrdiff_t>(std::thread::hardware_concurrency(), 2, starts);
    std::counting_semaphore<> slots(std::clamp(static_cast<std::ptrdiff_t>(kStartsBytes / perStart), cores, starts));
    const auto runStart = [&](Start start) {
        slots.acquire();
        struct Release {
            std::counting_semaphore<>& slots;
            ~Release() { slots.release(); }
        } release{slots};
        RefinementResult r = runLoop(layers, layerParams, layoutParams, params, cancelled, start, toBeat, memo,
                                     ranks ? &*ranks : nullptr, &slots);
        CardMerit score = meritOf(r.layout, r.stability, r.failure, r.holds, silhouette);
        if (model && score.rigid) score.agreement = depthAgreementOf(r.layout, *model.distanceMm, *model.coverage);
        for (int seen = toBeat.load(); score.rigid && score.layers > seen && !toBeat.compare_exchange_weak(seen, score.layers);) {
        }
        r.log.insert(r.log.begin(), std::string("started from ") + startName(start));
        PackedResult parked;  // its rasters wait as runs while the other starts run
        parked.park(std::move(r));
        return std::make_pair(std::move(parked), score);
    };
    auto measured = std::async(std::launch::async, runStart, Start::Measured);
    auto strips = std::async(std::launch::async, runStart, Start::Strips);
    std::future<std::pair<PackedResult, CardMerit>> faithful;
    if (ranks) faithful = std::async(std::launch::async, runStart, Start::Faithful);
    auto paper = std::async(std::launch::async, runStart, Start::PaperMerge);
    auto lifted = runStart(Start::Lifted);
    std::vector<std::pair<PackedResult, CardMerit>> runs;
    runs.push_back(paper.get());
    runs.push_back(std::move(lifted));
    if (ranks) runs.push_back(faithful.get());
    runs.push_back(measured.get());
    runs.push_back(strips.get());
    std::size_t best = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].first.shell.cancelled) return runs[i].first.take();
        if (runs[best].second < runs[i].second) best = i;  // ties keep the earlier start
    }
    RefinementResult result = runs[best].first.take();
    if (!runs[best].second.undrawable.empty())
        result.log.push_back("no start gave a card the drawing keeps: " + runs[best].second.undrawable);
    if (ranks && runs[best].second.rigid && !(cancelled && cancelled()))
        reviveMerged(result, runs[best].second, layers, layerParams, layoutParams, params, cancelled, memo, *ranks, model, silhouette);
    result.initialStability.linkage.modes.clear();
    result.sharedRounds = memo.shared();
    result.log.insert(result.log.begin(), log.begin(), log.end());
    return result;
}

bool CardMerit::operator<(const CardMerit& o) const
{
    if (rigid != o.rigid) return !rigid;
    if (stands != o.stands) return !stands;
    if (chosen != o.chosen) return chosen < o.chosen;
    if (layers != o.layers) return layers < o.layers;
    if (distances != o.distances) return distances < o.distances;
    if (agreement != o.agreement) return agreement < o.agreement;
    // The repairs' order of cost to the picture: a strip hiding a layer costs more than a re-rank.
    if (hiddenMm2 != o.hiddenMm2) return hiddenMm2 > o.hiddenMm2;
    return depthError > o.depthError;
}

CardMerit meritOf(const SheetLayout& layout, const StabilityReport& stability, const std::string& failure,
                  const std::vector<LayerHold>& holds, const Mask& silhouette)
{
    CardMerit s;
    // A face the drawing cannot keep joins two horizontal faces at its folds: that card falls apart.
    const std::vector<ThinFace> thin = thinFaces(layout);
    if (!thin.empty()) s.undrawable = describeThinFace(layout, thin.front());
    s.stands = failure.empty() && stability.rigid && thin.empty();
    s.rigid = s.stands && silhouetteIoU(layout, silhouette) >= kFaithfulIoU;
    long total = 0;
    for (const Layer& l : layout.layers.layers) total += l.pixelCount;
    std::set<double> distances;
    std::set<int> onSheet;
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer) onSheet.insert(p.layer);
    for (const Layer& l : layout.layers.layers)
        if (total > 0 && l.pixelCount * 100 >= total && onSheet.count(l.id)) {
            ++s.layers;
            distances.insert(l.distanceMm);
        }
    s.distances = static_cast<int>(distances.size());
    for (const LayerHold& h : holds) {
        s.chosen += h.chosen ? 1 : 0;
        s.hiddenMm2 += h.hiddenMm2;
        s.depthError += h.depthErrorMm;
    }
    return s;
}

double silhouetteIoU(const SheetLayout& layout, const Mask& silhouette)
{
    if (silhouette.empty()) return 0;
    Mask popup(silhouette.width, silhouette.height, 0);
    const double p = layout.card.pxPerMm;
    // Per patch: how many rows a layer patch's sheet cell lies below its front view pixel, or −1.
    std::vector<int> shift(layout.patches.size(), -1);
    for (std::size_t i = 0; i < layout.patches.size(); ++i)
        if (layout.patches[i].kind == PatchKind::Layer) shift[i] = static_cast<int>(std::lround(layout.patches[i].distanceMm * p));
    for (int r = 0; r < layout.sheet.height; ++r) {
        const int* row = layout.sheet.data() + layout.sheet.index(0, r);
        for (int c = 0; c < layout.sheet.width; ++c) {
            if (row[c] < 0 || shift[static_cast<std::size_t>(row[c])] < 0) continue;
            const int rf = r - shift[static_cast<std::size_t>(row[c])];  // back from v = y − d
            if (popup.contains(c, rf)) popup.at(c, rf) = 1;
        }
    }
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < popup.pixels.size(); ++i) {
        both += (popup.pixels[i] && silhouette.pixels[i]) ? 1 : 0;
        either += (popup.pixels[i] || silhouette.pixels[i]) ? 1 : 0;
    }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 0;
}

std::vector<LayerHold> holdsOf(const SheetLayout& layout, const StabilityReport& stability)
{
    std::vector<LayerHold> holds;
    const auto patchOf = [&](int id) -> const Patch& { return layout.patches[static_cast<std::size_t>(id)]; };
    for (const Layer& l : layout.layers.layers) {
        LayerHold h;
        h.layer = l.id;
        h.rank = l.rank;
        h.measuredRank = l.rank;
        const auto s = std::find_if(stability.layers.begin(), stability.layers.end(),
                                    [&](const LayerStability& x) { return x.layer == l.id; });
        h.rigid = s != stability.layers.end() && s->rigid;
        bool ground = false, onSheet = false;
        int shelfConnection = -1;
        for (const Patch& p : layout.patches) onSheet = onSheet || (p.kind == PatchKind::Layer && p.layer == l.id);
        for (const Fold& f : layout.folds) {
            const Patch& v = patchOf(f.verticalPatch);
            const Patch& hp = patchOf(f.horizontalPatch);
            if (v.kind != PatchKind::Layer || v.layer != l.id) continue;
            if (hp.kind == PatchKind::Ground) ground = true;
            if (hp.kind == PatchKind::Connection) {
                const Connection& c = layout.connections[static_cast<std::size_t>(hp.connection)];
                if (c.source != l.id && shelfConnection < 0) shelfConnection = hp.id;
            }
        }
        if (!onSheet) h.kind = HoldKind::Hidden;
        else if (ground) h.kind = HoldKind::Ground;
        else if (shelfConnection >= 0) {
            h.kind = HoldKind::Shelf;
            h.onLayer = layout.connections[static_cast<std::size_t>(patchOf(shelfConnection).connection)].source;
            for (const Fold& f : layout.folds) {
                if (f.horizontalPatch != shelfConnection) continue;
                const Patch& v = patchOf(f.verticalPatch);
                if (v.kind == PatchKind::Backdrop || (v.kind == PatchKind::Layer && v.layer != l.id && v.layer != h.onLayer))
                    h.shoulder = true;
            }
        } else if (h.rigid)
            h.kind = HoldKind::Connections;
        if (!h.rigid && h.kind != HoldKind::Unheld && s != stability.layers.end()) h.repairs.push_back(s->reason);
        holds.push_back(std::move(h));
    }
    return holds;
}

std::vector<char> rigidAtDistances(const SheetLayout& layout, int layer, const std::vector<double>& distancesMm)
{
    std::vector<char> rigid(distancesMm.size(), 0);
    if (layer < 1 || static_cast<std::size_t>(layer) > layout.layers.layers.size()) return rigid;
    SheetLayout moved = layout;
    for (std::size_t i = 0; i < distancesMm.size(); ++i) {
        moved.layers.layers[static_cast<std::size_t>(layer - 1)].distanceMm = distancesMm[i];
        rebuildSheet(moved);  // every patch where the new distance puts it (GEOMETRY.md, v = y − d)
        const StabilityReport report = assessStability(moved);
        for (const LayerStability& s : report.layers)
            if (s.layer == layer) rigid[i] = s.rigid;
    }
    return rigid;
}

HoldForecast forecastHolds(const SheetLayout& layout, int layer, const std::vector<int>& shelves,
                           const LayoutParams& params)
{
    HoldForecast out;
    out.onShelf.assign(shelves.size(), 0);
    const auto& layers = layout.layers.layers;
    const auto valid = [&](int id) { return id >= 1 && static_cast<std::size_t>(id) <= layers.size(); };
    if (!valid(layer)) return out;
    const double own = layers[static_cast<std::size_t>(layer - 1)].distanceMm;
    // A repaired card with the connections the refinement's first repair would give the layer: rigid?
    const auto standsIn = [&](SheetLayout& card) {
        reinforceLayer(card, layer, params);
        updateConnectionWidths(card);
        for (const LayerStability& s : assessStability(card).layers)
            if (s.layer == layer) return s.rigid;
        return false;
    };
    for (std::size_t i = 0; i < shelves.size(); ++i) {
        if (!valid(shelves[i]) || shelves[i] == layer) continue;
        // A shelf holds what stands behind it: the layer goes one κ behind the layer under it, or,
        // with no plane left there before the backdrop, that layer and all in front of it come one κ
        // forward (a re-rank does the same). reinforceLayer gives the moved layer its shelf with
        // shoulders, in the card with its other repairs (they hold the layer under it) or laid out afresh.
        const double under = layers[static_cast<std::size_t>(shelves[i] - 1)].distanceMm, kappa = layout.layers.kappaMm;
        SheetLayout moved = layout;
        std::vector<Layer>& ml = moved.layers.layers;
        if (own >= under && under - kappa > 0) {
            ml[static_cast<std::size_t>(layer - 1)].distanceMm = under - kappa;
        } else if (own >= under) {
            for (Layer& l : ml)
                if (l.id != layer && l.distanceMm >= under) l.distanceMm += kappa;
            ml[static_cast<std::size_t>(layer - 1)].distanceMm = under;
        }
        rebuildSheet(moved);  // every patch where its distance puts it (GEOMETRY.md, v = y − d)
        if (standsIn(moved)) {
            out.onShelf[i] = 1;
            continue;
        }
        // The rerun lays a re-ranked card out afresh too: its connections follow the new order.
        SheetLayout relaid = layoutCard(moved.layers, params);
        out.onShelf[i] = standsIn(relaid);
    }

    // The strip the graph's "Add a support strip here" asks for (at the layer's own x).
    SheetLayout strip = layout;
    std::string why;
    out.stripFits = addStripAt(strip, layer, params, layers[static_cast<std::size_t>(layer - 1)].anchorMm.x, why) >= 0;
    out.byStrip = out.stripFits && standsIn(strip);
    return out;
}

const char* holdKindName(HoldKind kind)
{
    switch (kind) {
    case HoldKind::Ground: return "ground";
    case HoldKind::GroundStrip: return "ground strip";
    case HoldKind::SupportStrip: return "support strip";
    case HoldKind::Shelf: return "shelf";
    case HoldKind::Connections: return "connections";
    case HoldKind::Unheld: return "nothing";
    case HoldKind::Hidden: return "hidden";
    }
    return "nothing";
}

std::string LayerHold::describe() const
{
    std::string s;
    switch (kind) {
    case HoldKind::Ground: s = "stands on the ground"; break;
    case HoldKind::GroundStrip: s = "stands on the ground by a strip of its own"; break;
    case HoldKind::SupportStrip: s = "stands on the ground by a support strip hiding " + fmt(hiddenMm2) + " mm² of a deeper layer"; break;
    case HoldKind::Shelf:
        s = "stands on layer " + std::to_string(onLayer) + "'s shelf" + (shoulder ? " (with a shoulder)" : " (no shoulder)");
        break;
    case HoldKind::Connections: s = "held by its connections to rigid patches"; break;
    case HoldKind::Unheld: s = "nothing holds it"; break;
    case HoldKind::Hidden: s = "has no patch on the sheet: layers in front took all of its area"; break;
    }
    if (chosen) s += ", as you chose";
    s += rigid ? "; rigid" : "; not rigid";
    if (rank != measuredRank)
        s += "; re-ranked from " + std::to_string(measuredRank) + " to " + std::to_string(rank) + " (depth error " + fmt(depthErrorMm) + " mm)";
    return s;
}

} // namespace origamic
