// Horizontal (§5.2) and vertical (§5.3) connections: front-view edits, sheet-space checks
// (rule 1 of §5.2, simulated per column as rebuildSheet claims), the "good connection" rules (§5.4).
#include "layout/LayoutDetail.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <set>

namespace origamic::layout_detail {

int Context::toPx(double mm) const { return static_cast<int>(std::lround(mm * pxPerMm)); }

std::string layerName(int id) { return id == 0 ? std::string("the backdrop") : "layer " + std::to_string(id); }

Context makeContext(SheetLayout& layout, const LayoutParams& params)
{
    Context ctx;
    ctx.layout = &layout;
    ctx.params = &params;
    ctx.pxPerMm = layout.card.pxPerMm;
    ctx.width = layout.front.width;
    ctx.frontRows = layout.front.height;
    ctx.sheetRows = layout.sheetRows();
    const auto& ls = layout.layers.layers;
    ctx.dpx.assign(ls.size() + 1, 0);
    for (const Layer& l : ls)
        if (l.id > 0 && static_cast<std::size_t>(l.id) <= ls.size())
            ctx.dpx[static_cast<std::size_t>(l.id)] = ctx.toPx(l.distanceMm);
    ctx.order.assign(ls.size() + 1, INT_MAX);
    std::vector<int> ids;
    for (const Layer& l : ls) ids.push_back(l.id);
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return ctx.distance(a) > ctx.distance(b); });
    for (std::size_t i = 0; i < ids.size(); ++i) ctx.order[static_cast<std::size_t>(ids[i])] = static_cast<int>(i);
    // κ of §5.2 comes with the layers; hand-built sets may leave it 0, then LayerParams' default 6 mm.
    const double kappa = layout.layers.kappaMm > 0 ? layout.layers.kappaMm : 6.0;
    ctx.bandPx = std::max(1, static_cast<int>(std::floor(2.0 * kappa / 3.0 * ctx.pxPerMm + 1e-9)));
    ctx.minPx = std::max(1, static_cast<int>(std::ceil(params.minConnectionMm * ctx.pxPerMm - 1e-9)));
    return ctx;
}

std::vector<std::array<int, 4>> labelBoxes(const LabelMap& f, std::size_t labels)
{
    std::vector<std::array<int, 4>> boxes(labels + 1, {f.width, f.height, -1, -1});
    for (int y = 0; y < f.height; ++y) {
        const std::int32_t* row = f.data() + f.index(0, y);
        for (int x = 0; x < f.width;) {
            const int l = row[x];
            const int e = runEnd(row, x, f.width);
            if (l > 0 && static_cast<std::size_t>(l) <= labels) {
                std::array<int, 4>& b = boxes[static_cast<std::size_t>(l)];
                b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], e - 1), std::max(b[3], y)};
            }
            x = e;
        }
    }
    return boxes;
}

bool straightenColumn(const Context& ctx, int c, int source, int hPx, int band, bool backdropOnly,
                      std::vector<PixelEdit>& edits, int& eaten, int& farEnd)
{
    const LabelMap& f = ctx.layout->front;
    const int rows = ctx.frontRows;
    if (c < 0 || c >= ctx.width || hPx <= 0 || hPx >= rows) return false;
    const int rowBelow = rows - hPx, rowAbove = rowBelow - 1;
    const int dS = ctx.distance(source);
    auto deeper = [&](int label) { return label != source && ctx.distance(label) < dS; };
    // The source's top nearest to h within the band (upper one first on a tie): where B sits.
    int top = -1;
    for (int k = 0; k <= band && top < 0; ++k)
        for (int r : {rowBelow - k, rowBelow + k}) {
            if (r < 1 || r >= rows || f.at(c, r) != source || !deeper(f.at(c, r - 1))) continue;
            top = r;
            break;
        }
    if (top < 0) return false;
    if (top <= rowBelow) {
        // The source sticks up above h: those pixels go to the far end (they count in Δ, eq. 5.5).
        for (int r = top; r <= rowBelow; ++r)
            if (f.at(c, r) != source) return false;
        const int far = f.at(c, top - 1);
        if (backdropOnly && far != 0) return false;
        for (int r = top; r <= rowAbove; ++r) {
            edits.push_back({c, r, far, source});
            ++eaten;
        }
        farEnd = far;
        return true;
    }
    // The source stops below h: it grows up to h into deeper pixels, the far end keeps the rest.
    for (int r = rowBelow; r < top; ++r)
        if (!deeper(f.at(c, r))) return false;
    if (!deeper(f.at(c, rowAbove))) return false;
    if (backdropOnly && f.at(c, rowAbove) != 0) return false;
    for (int r = rowBelow; r < top; ++r) edits.push_back({c, r, source, f.at(c, r)});
    farEnd = f.at(c, rowAbove);
    return true;
}

double erosionScore(const Context& ctx, int source, int hPx, int c0, int c1)
{
    if (c1 <= c0) return -1;
    std::vector<PixelEdit> edits;
    int eaten = 0, far = 0;
    for (int c = c0; c < c1; ++c)
        if (!straightenColumn(ctx, c, source, hPx, ctx.bandPx, false, edits, eaten, far)) return -1;
    return static_cast<double>(eaten) / (c1 - c0);  // eq. 5.5: Δ = N(C ∩ L) / ℓ
}

namespace {

std::vector<ConnectionPx> connectionPixels(const Context& ctx)
{
    std::vector<ConnectionPx> out;
    const double half = ctx.layout->card.widthMm / 2;
    for (const Connection& con : ctx.layout->connections)
        out.push_back({con.source, ctx.toPx(con.heightMm), std::max(0, ctx.toPx(con.x0Mm + half)),
                       std::min(ctx.width, ctx.toPx(con.x1Mm + half))});
    return out;
}

/// Which connections keep their cells in column `c` when the front column is `col` (rebuildSheet's
/// per-column claims: layers first, then connections in index order, a blocked column dropped).
std::vector<char> simulateColumn(const Context& ctx, const std::vector<int>& col, int c,
                                 const std::vector<ConnectionPx>& specs, std::vector<char>& claimed)
{
    claimed.assign(static_cast<std::size_t>(ctx.sheetRows), 0);
    for (int rf = 0; rf < ctx.frontRows; ++rf) {
        const int id = col[static_cast<std::size_t>(rf)];
        if (id <= 0) continue;
        const int rs = rf + ctx.distance(id);  // v = y − d
        if (rs < ctx.sheetRows) claimed[static_cast<std::size_t>(rs)] = 1;
    }
    std::vector<char> kept(specs.size(), 0);
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ConnectionPx& s = specs[i];
        if (c < s.c0 || c >= s.c1) continue;
        const int rowAbove = ctx.frontRows - s.hPx - 1, rowBelow = ctx.frontRows - s.hPx;
        if (rowAbove < 0 || rowBelow >= ctx.frontRows || col[static_cast<std::size_t>(rowBelow)] != s.source) continue;
        const int dSrc = ctx.distance(s.source), dFar = ctx.distance(col[static_cast<std::size_t>(rowAbove)]);
        if (dFar >= dSrc) continue;
        const int top = rowAbove + 1 + dFar, bottom = rowAbove + dSrc;
        bool free = true;
        for (int r = top; r <= bottom && free; ++r)
            free = r >= 0 && r < ctx.sheetRows && !claimed[static_cast<std::size_t>(r)];
        if (!free) continue;
        for (int r = top; r <= bottom; ++r) claimed[static_cast<std::size_t>(r)] = 1;
        kept[i] = 1;
    }
    return kept;
}

void grow(std::array<int, 4>& box, int x, int y)
{
    box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
}

/// The box of layer `id` (see Context::boxes), computed for every layer in one scan on first use.
const std::array<int, 4>& boxOf(const Context& ctx, int id)
{
    if (ctx.boxes.empty()) ctx.boxes = labelBoxes(ctx.layout->front, ctx.dpx.size() - 1);
    return ctx.boxes[static_cast<std::size_t>(id)];
}

/// 4-connected pieces of `label` inside box (x0, y0, x1, y1), which holds all its pixels: runs of
/// the label row by row, joined with the overlapping runs of the row above (union-find).
int countPieces(const LabelMap& f, int label, const std::array<int, 4>& box)
{
    const int x0 = std::max(0, box[0]), y0 = std::max(0, box[1]);
    const int x1 = std::min(f.width - 1, box[2]), y1 = std::min(f.height - 1, box[3]);
    if (x1 < x0 || y1 < y0) return 0;
    thread_local std::vector<std::array<int, 3>> runs;  // c0, c1 (exclusive), parent
    runs.clear();
    auto root = [](int i) {
        while (runs[static_cast<std::size_t>(i)][2] != i) {
            auto& r = runs[static_cast<std::size_t>(i)];
            r[2] = runs[static_cast<std::size_t>(r[2])][2];
            i = r[2];
        }
        return i;
    };
    int pieces = 0;
    std::size_t above = 0, aboveEnd = 0;
    for (int y = y0; y <= y1; ++y) {
        const std::size_t rowStart = runs.size();
        const std::int32_t* row = f.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(f.width);
        std::size_t k = above;
        for (int x = x0; x <= x1;) {
            const int e = runEnd(row, x, x1 + 1);
            if (row[x] != label) {
                x = e;
                continue;
            }
            const int self = static_cast<int>(runs.size());
            runs.push_back({x, e, self});
            ++pieces;
            while (k < aboveEnd && runs[k][1] <= x) ++k;
            for (std::size_t j = k; j < aboveEnd && runs[j][0] < e; ++j) {
                const int a = root(static_cast<int>(j)), b = root(self);
                if (a == b) continue;
                runs[static_cast<std::size_t>(std::max(a, b))][2] = std::min(a, b);
                --pieces;
            }
            x = e;
        }
        above = rowStart;
        aboveEnd = runs.size();
    }
    return pieces;
}

int eatenOf(const Candidate& cand)
{
    int n = 0;
    for (const PixelEdit& e : cand.edits) n += e.previous == cand.con.source && e.label != cand.con.source ? 1 : 0;
    return n;
}

/// Keeps only columns [a, b) of a horizontal candidate, with its record updated (eq. 5.5, 5.7).
void restrict(const Context& ctx, Candidate& cand, int a, int b)
{
    std::erase_if(cand.edits, [&](const PixelEdit& e) { return e.x < a || e.x >= b; });
    cand.c0 = a;
    cand.c1 = b;
    cand.con.x0Mm = ctx.layout->xOfColumnLeft(a);
    cand.con.x1Mm = ctx.layout->xOfColumnLeft(b);
    cand.con.widthMm = ctx.toMm(b - a);
    if (cand.con.kind == ConnectionKind::Horizontal) {
        cand.con.erosion = b > a ? static_cast<double>(eatenOf(cand)) / (b - a) : 0;
        cand.con.score = cand.con.widthMm * ctx.params->nu;
    }
}

} // namespace

std::vector<bool> freeColumns(const Context& ctx, const Candidate& cand)
{
    const std::vector<ConnectionPx> before = connectionPixels(ctx);
    std::vector<ConnectionPx> after = before;
    std::size_t mine = 0;
    if (cand.extendIndex >= 0) {
        mine = static_cast<std::size_t>(cand.extendIndex);
        after[mine].c0 = std::min(after[mine].c0, cand.c0);
        after[mine].c1 = std::max(after[mine].c1, cand.c1);
    } else {
        mine = after.size();
        after.push_back({cand.con.source, cand.hPx, cand.c0, cand.c1});
    }
    std::map<int, std::vector<const PixelEdit*>> byColumn;
    for (const PixelEdit& e : cand.edits) byColumn[e.x].push_back(&e);
    std::set<int> columns;
    for (int c = cand.c0; c < cand.c1; ++c) columns.insert(c);
    for (const auto& [c, list] : byColumn) columns.insert(c);

    std::vector<bool> free(static_cast<std::size_t>(std::max(0, cand.c1 - cand.c0)), true);
    const LabelMap& f = ctx.layout->front;
    std::vector<int> col(static_cast<std::size_t>(ctx.frontRows));
    std::vector<char> claimed;
    bool othersHurt = false;
    for (int c : columns) {
        for (int r = 0; r < ctx.frontRows; ++r) col[static_cast<std::size_t>(r)] = f.at(c, r);
        const std::vector<char> keptBefore = simulateColumn(ctx, col, c, before, claimed);
        if (auto it = byColumn.find(c); it != byColumn.end())
            for (const PixelEdit* e : it->second) col[static_cast<std::size_t>(e->y)] = e->label;
        const std::vector<char> keptAfter = simulateColumn(ctx, col, c, after, claimed);
        bool ok = c < cand.c0 || c >= cand.c1 || keptAfter[mine];
        for (std::size_t i = 0; i < before.size(); ++i)
            if (i != mine && keptBefore[i] && !keptAfter[i]) ok = false;
        if (c >= cand.c0 && c < cand.c1) free[static_cast<std::size_t>(c - cand.c0)] = ok;
        else if (!ok) othersHurt = true;
    }
    // An edit outside the strip that costs a placed connection its cells blocks the whole candidate.
    if (othersHurt) std::fill(free.begin(), free.end(), false);
    return free;
}

bool breaksALayer(const Context& ctx, const std::vector<PixelEdit>& edits, int* broken)
{
    std::set<int> losing;
    for (const PixelEdit& e : edits)
        if (e.previous > 0 && e.previous != e.label) losing.insert(e.previous);
    if (losing.empty()) return false;
    LabelMap& f = ctx.layout->front;
    std::vector<int> before;
    if (ctx.pieces.empty()) ctx.pieces.assign(ctx.dpx.size(), -1);
    for (int id : losing) {
        int& known = ctx.pieces[static_cast<std::size_t>(id)];
        if (known < 0) known = countPieces(f, id, boxOf(ctx, id));
        before.push_back(known);
    }
    for (const PixelEdit& e : edits) f.at(e.x, e.y) = e.label;
    int hit = 0;
    std::size_t i = 0;
    for (int id : losing) {
        std::array<int, 4> box = boxOf(ctx, id);
        for (const PixelEdit& e : edits)
            if (e.label == id) grow(box, e.x, e.y);
        if (hit == 0 && countPieces(f, id, box) > before[i]) hit = id;
        ++i;
    }
    for (auto it = edits.rbegin(); it != edits.rend(); ++it) f.at(it->x, it->y) = it->previous;
    if (broken) *broken = hit;
    return hit != 0;
}

void commit(Context& ctx, const Candidate& cand)
{
    if (!ctx.boxes.empty())
        for (const PixelEdit& e : cand.edits)
            if (e.label > 0) grow(ctx.boxes[static_cast<std::size_t>(e.label)], e.x, e.y);
    for (const PixelEdit& e : cand.edits) ctx.layout->front.at(e.x, e.y) = e.label;
    if (!ctx.pieces.empty())
        for (const PixelEdit& e : cand.edits)
            for (int id : {e.label, e.previous})
                if (id > 0) ctx.pieces[static_cast<std::size_t>(id)] = -1;
    if (cand.extendIndex >= 0) {
        Connection& con = ctx.layout->connections[static_cast<std::size_t>(cand.extendIndex)];
        con.x0Mm = std::min(con.x0Mm, cand.con.x0Mm);
        con.x1Mm = std::max(con.x1Mm, cand.con.x1Mm);
        con.widthMm = con.x1Mm - con.x0Mm;
        con.score = con.widthMm * ctx.params->nu;  // eq. 5.7 for the widened strip
        con.reinforcement = con.reinforcement || cand.con.reinforcement;
        return;
    }
    ctx.layout->connections.push_back(cand.con);
}

Candidate horizontalCandidate(const Context& ctx, int source, int target, int c0, int c1, int minRow, int maxRow,
                              Refusal& why)
{
    const int rows = ctx.frontRows;
    const double eps = ctx.params->epsilon;
    double lastDelta = -1;
    // h starts at the bottom of B and moves up while Δ > ε, until B' no longer meets B (§5.2).
    std::vector<PixelEdit> scratch;
    std::vector<signed char> straight;  // per column at this h: −1 not tried yet, else straightenColumn's answer
    std::vector<int> eatenIn;           // per column: source pixels it gives the far end
    for (int hPx = rows - maxRow; hPx <= rows - minRow; ++hPx) {
        straight.assign(static_cast<std::size_t>(ctx.width), -1);
        eatenIn.assign(static_cast<std::size_t>(ctx.width), 0);
        int eaten = 0, far = 0;
        auto ok = [&](int c) {
            signed char& known = straight[static_cast<std::size_t>(c)];
            if (known < 0) {
                scratch.clear();
                int fe = 0;
                known = straightenColumn(ctx, c, source, hPx, ctx.bandPx, false, scratch,
                                         eatenIn[static_cast<std::size_t>(c)], fe) ? 1 : 0;
            }
            return known == 1;
        };
        // Widest run of the sub-segment's columns that can be straightened: the connecting base.
        int a = -1, b = -1;
        for (int c = c0; c < c1;) {
            if (!ok(c)) {
                ++c;
                continue;
            }
            int e = c;
            while (e < c1 && ok(e)) ++e;
            if (e - c > b - a) {
                a = c;
                b = e;
            }
            c = e;
        }
        if (a < 0) continue;
        // The connection's top may be wider than the base: extend along the source's top (§5.2).
        while (a > 0 && ok(a - 1)) --a;
        while (b < ctx.width && ok(b)) ++b;
        for (int c = a; c < b; ++c) eaten += eatenIn[static_cast<std::size_t>(c)];
        const double delta = static_cast<double>(eaten) / (b - a);  // eq. 5.5
        lastDelta = delta;
        if (delta > eps) continue;
        Candidate cand;
        int again = 0;
        for (int c = a; c < b; ++c) straightenColumn(ctx, c, source, hPx, ctx.bandPx, false, cand.edits, again, far);
        cand.hPx = hPx;
        cand.c0 = a;
        cand.c1 = b;
        cand.con.source = source;
        cand.con.target = target;
        cand.con.kind = ConnectionKind::Horizontal;
        cand.con.heightMm = ctx.toMm(hPx);
        cand.con.x0Mm = ctx.layout->xOfColumnLeft(a);
        cand.con.x1Mm = ctx.layout->xOfColumnLeft(b);
        cand.con.widthMm = ctx.toMm(b - a);
        cand.con.erosion = delta;
        cand.con.score = cand.con.widthMm * ctx.params->nu;  // eq. 5.7: S = ℓ·ν
        why.clear();
        return cand;
    }
    if (lastDelta < 0) why = {Refusal::Reason::NotStraightened, 0, 0, 0, "its top cannot be straightened at any height of B"};
    else
        why = {Refusal::Reason::ErosionEverywhere, lastDelta, eps, 0,
               "erosion Δ = " + std::to_string(lastDelta) + " > ε = " + std::to_string(eps) + " at every height of B (eq. 5.5)"};
    return {};
}

Candidate verticalCandidate(const Context& ctx, int source, int target, std::uint8_t side,
                            const std::vector<std::pair<int, int>>& borderRows, Refusal& why)
{
    Candidate cand;
    const LabelMap& f = ctx.layout->front;
    if (borderRows.empty()) {
        why = {Refusal::Reason::EmptySegment, 0, 0, 0, "empty segment"};
        return {};
    }
    const int s = side == Right ? 1 : -1;  // the target lies at x + s
    std::map<int, int> border(borderRows.begin(), borderRows.end());
    const int rTop = borderRows.front().first, rBot = borderRows.back().first;
    const int dPx = ctx.distance(source) - ctx.distance(target);  // |D|
    const int ensure = std::max(1, dPx / 2);  // ensuring part: source space kept under the connection
    const int wPx = ctx.toPx(ctx.params->verticalWidthMm);
    const int n = rBot - rTop + 1;
    if (dPx <= 0 || n < ensure + dPx + 1) {
        why = {Refusal::Reason::TooShort, ctx.toMm(n), ctx.toMm(ensure + dPx + 1), 0,
               "segment " + std::to_string(n) + " px high, needs " + std::to_string(ensure + dPx + 1)
                   + " (ensuring part + |D| + eroding part, §5.3)"};
        return {};
    }
    const int rowBelow = rBot - ensure + 1, rowAbove = rowBelow - 1;
    const int hPx = ctx.frontRows - rowBelow;
    const int xb0 = border.at(rowBelow);
    const int c0 = s > 0 ? xb0 - wPx + 1 : xb0, c1 = c0 + wPx;
    if (c0 < 0 || c1 > ctx.width) {
        why = {Refusal::Reason::NoRoomAtEdge, 0, 0, 0, "no room for the strip beside the card edge"};
        return {};
    }
    for (int c = c0; c < c1; ++c)
        if (f.at(c, rowBelow) != source) {
            why = {Refusal::Reason::SourceTooNarrow, ctx.params->verticalWidthMm, 0, 0,
                   "the source is not " + std::to_string(ctx.params->verticalWidthMm) + " mm wide under the strip"};
            return {};
        }
    const int erodeBottom = rowBelow - dPx - 1;  // lowest row of S_E
    const int hE = erodeBottom - rTop + 1;        // H of eq. 5.6
    auto edit = [&](int x, int r) {
        if (x >= 0 && x < ctx.width && f.at(x, r) == source) cand.edits.push_back({x, r, target, source});
    };
    for (int r = rowAbove; r >= rTop; --r) {
        const auto it = border.find(r);
        const int xb = it != border.end() ? it->second : xb0;
        if (r > erodeBottom) {
            // Connecting part: the target pushed into the whole strip, and up to its border.
            const int lo = s > 0 ? c0 : std::min(c0, xb), hi = s > 0 ? std::max(c1, xb + 1) : c1;
            for (int x = lo; x < hi; ++x) edit(x, r);
        } else {
            // Eq. 5.6 with h measured down from the top of S_E: full W_C where the wedge meets the
            // connecting part, tapering to nothing at the top, so the target's border joins smoothly.
            const int hFromTop = r - rTop + 1;
            const int w = static_cast<int>(std::ceil(wPx * static_cast<double>(hFromTop) / hE - 1e-9));
            for (int k = 0; k < w; ++k) edit(xb - s * k, r);
        }
    }
    for (int c = c0; c < c1; ++c) {
        int above = f.at(c, rowAbove);
        for (const PixelEdit& e : cand.edits)
            if (e.x == c && e.y == rowAbove) above = e.label;
        if (ctx.distance(above) >= ctx.distance(source) || above == source) {
            why = {Refusal::Reason::TargetTooLow, 0, 0, 0, "the target does not reach above the strip"};
            return {};
        }
    }
    cand.hPx = hPx;
    cand.c0 = c0;
    cand.c1 = c1;
    cand.con.source = source;
    cand.con.target = target;
    cand.con.kind = ConnectionKind::Vertical;
    cand.con.heightMm = ctx.toMm(hPx);
    cand.con.x0Mm = ctx.layout->xOfColumnLeft(c0);
    cand.con.x1Mm = ctx.layout->xOfColumnLeft(c1);
    cand.con.widthMm = ctx.toMm(wPx);
    cand.con.score = ctx.toMm(hE);  // eq. 5.7: S = H for a vertical connection
    cand.con.erosion = static_cast<double>(eatenOf(cand)) / wPx;
    why.clear();
    return cand;
}

bool place(Context& ctx, Candidate cand, bool mayNarrow, Refusal& why)
{
    if (cand.c1 - cand.c0 < ctx.minPx) {
        why = {Refusal::Reason::TooNarrow, ctx.toMm(cand.c1 - cand.c0), ctx.params->minConnectionMm, 0,
               "narrower than --min-connection (" + std::to_string(ctx.toMm(cand.c1 - cand.c0)) + " mm < "
                   + std::to_string(ctx.params->minConnectionMm) + " mm, §5.4)"};
        return false;
    }
    // Rule 1 (§5.2): its sheet cells must be free of any other layer and of placed connections.
    const std::vector<bool> free = freeColumns(ctx, cand);
    if (std::find(free.begin(), free.end(), false) != free.end()) {
        if (!mayNarrow) {
            why = {Refusal::Reason::SheetTaken, 0, 0, 0, "its sheet area is taken by another layer or connection (rule 1, §5.2)"};
            return false;
        }
        int a = -1, b = -1;
        for (int i = 0; i < static_cast<int>(free.size());) {
            if (!free[static_cast<std::size_t>(i)]) {
                ++i;
                continue;
            }
            int e = i;
            while (e < static_cast<int>(free.size()) && free[static_cast<std::size_t>(e)]) ++e;
            if (e - i > b - a) {
                a = i;
                b = e;
            }
            i = e;
        }
        if (b - a < ctx.minPx) {
            why = {Refusal::Reason::SheetTaken, 0, 0, 0, "its sheet area is taken by another layer or connection (rule 1, §5.2)"};
            return false;
        }
        restrict(ctx, cand, cand.c0 + a, cand.c0 + b);
    }
    // Rule 2 (§5.2) / good connection rule 2 (§5.4): erode horizontally until no layer breaks.
    int broken = 0;
    const int step = std::max(1, ctx.minPx / 2);
    while (breaksALayer(ctx, cand.edits, &broken)) {
        if (!mayNarrow || cand.c1 - cand.c0 - 2 * step < ctx.minPx) {
            why = {Refusal::Reason::BreaksLayer, 0, 0, broken, "it would break " + layerName(broken) + " into pieces (rule 2, §5.2)"};
            return false;
        }
        restrict(ctx, cand, cand.c0 + step, cand.c1 - step);
    }
    if (cand.con.kind == ConnectionKind::Horizontal && cand.con.erosion > ctx.params->epsilon) {
        why = {Refusal::Reason::ErosionAfterNarrowing, cand.con.erosion, ctx.params->epsilon, 0,
               "erosion Δ = " + std::to_string(cand.con.erosion) + " > ε after narrowing (eq. 5.5)"};
        return false;
    }
    commit(ctx, cand);
    why.clear();
    return true;
}

bool extendConnection(Context& ctx, int index, int dir, bool toBackdrop, std::string& why)
{
    const SheetLayout& layout = *ctx.layout;
    const Connection& con = layout.connections[static_cast<std::size_t>(index)];
    const double half = layout.card.widthMm / 2;
    const int hPx = ctx.toPx(con.heightMm);
    const int c0 = std::max(0, ctx.toPx(con.x0Mm + half)), c1 = std::min(ctx.width, ctx.toPx(con.x1Mm + half));
    Candidate cand;
    cand.extendIndex = index;
    cand.hPx = hPx;
    cand.con = con;
    cand.con.reinforcement = true;
    // Columns outward from the strip's end whose source top can be straightened at the same h.
    std::vector<int> cols;
    std::vector<char> reachesBackdrop;
    for (int c = dir < 0 ? c0 - 1 : c1; c >= 0 && c < ctx.width; c += dir) {
        std::vector<PixelEdit> edits;
        int eaten = 0, far = -1;
        if (!straightenColumn(ctx, c, con.source, hPx, ctx.bandPx, false, edits, eaten, far)) break;
        if (toBackdrop && far != 0 && far != con.target) break;
        cols.push_back(c);
        reachesBackdrop.push_back(far == 0 ? 1 : 0);
        cand.edits.insert(cand.edits.end(), edits.begin(), edits.end());
    }
    if (cols.empty()) {
        why = "the source's top does not continue at h = " + std::to_string(con.heightMm) + " mm";
        return false;
    }
    cand.c0 = std::min(cols.front(), cols.back());
    cand.c1 = std::max(cols.front(), cols.back()) + 1;
    // Only the part adjacent to the strip counts: a gap would split it into two patches.
    const std::vector<bool> free = freeColumns(ctx, cand);
    std::size_t n = 0;
    while (n < cols.size() && free[static_cast<std::size_t>(cols[n] - cand.c0)]) ++n;
    const int step = std::max(1, ctx.minPx / 2);
    for (;;) {
        int backdropCols = 0;
        for (std::size_t i = 0; i < n; ++i) backdropCols += reachesBackdrop[i];
        if (n == 0 || (toBackdrop && backdropCols < ctx.minPx)) {
            why = toBackdrop ? "no " + std::to_string(ctx.params->minConnectionMm) + " mm of free backdrop beside it at h"
                             : std::string("no free sheet beside it at h");
            return false;
        }
        const int lo = std::min(cols.front(), cols[n - 1]), hi = std::max(cols.front(), cols[n - 1]) + 1;
        Candidate part = cand;
        std::erase_if(part.edits, [&](const PixelEdit& e) { return e.x < lo || e.x >= hi; });
        part.c0 = lo;
        part.c1 = hi;
        part.con.x0Mm = layout.xOfColumnLeft(lo);
        part.con.x1Mm = layout.xOfColumnLeft(hi);
        int broken = 0;
        if (!breaksALayer(ctx, part.edits, &broken)) {
            commit(ctx, part);
            why.clear();
            return true;
        }
        if (n <= static_cast<std::size_t>(step)) {
            why = "it would break " + layerName(broken) + " into pieces (rule 2, §5.2)";
            return false;
        }
        n -= static_cast<std::size_t>(step);  // erode the outer end (Fig. 5.6)
    }
}

void rebuild(SheetLayout& layout)
{
    std::erase_if(layout.notes, [](const std::string& n) {
        return n.rfind("connection ", 0) == 0 && n.find("had no room on the sheet") != std::string::npos;
    });
    rebuildSheet(layout);
}

std::vector<double> sheetWidthsMm(const SheetLayout& layout)
{
    const std::size_t n = layout.connections.size();
    std::vector<int> narrowest(n, INT_MAX), run(n, 0);
    std::vector<char> present(n, 0);
    // Connection cells lie only in their own columns, between the rows just below h and h − d of
    // their source (rebuildSheet), so only that box is read; the column after it ends every run.
    const double p = layout.card.pxPerMm, half = layout.card.widthMm / 2;
    const int frontRows = layout.front.height;
    int cMin = layout.sheet.width, cMax = 0, rMin = layout.sheet.height, rMax = -1;
    for (const Connection& con : layout.connections) {
        const int hPx = static_cast<int>(std::lround(con.heightMm * p));
        const int dSrc = con.source >= 1 && static_cast<std::size_t>(con.source) <= layout.layers.layers.size()
            ? static_cast<int>(std::lround(layout.layers.layers[static_cast<std::size_t>(con.source - 1)].distanceMm * p))
            : layout.sheet.height;
        cMin = std::min(cMin, std::max(0, static_cast<int>(std::lround((con.x0Mm + half) * p))));
        cMax = std::max(cMax, std::min(layout.sheet.width, static_cast<int>(std::lround((con.x1Mm + half) * p))));
        rMin = std::min(rMin, std::max(0, frontRows - hPx));
        rMax = std::max(rMax, std::min(layout.sheet.height - 1, frontRows - hPx - 1 + dSrc));
    }
    // Which connections have cells in each column, read row by row (a column walk misses the cache).
    const std::size_t span = cMax > cMin ? static_cast<std::size_t>(cMax - cMin) : 0;
    std::vector<char> inColumn(span * n, 0);
    for (int r = rMin; span > 0 && r <= rMax; ++r) {
        const std::int32_t* row = layout.sheet.data() + layout.sheet.index(cMin, r);
        for (int k = 0; k < static_cast<int>(span);) {  // by runs of one patch: most are layers or plain
            const int id = row[k];
            const int e = runEnd(row, k, static_cast<int>(span));
            const Patch* p = id > 1 ? &layout.patches[static_cast<std::size_t>(id)] : nullptr;  // ≤ 1: cut away, held backdrop, ground
            if (p && p->kind == PatchKind::Connection && p->connection >= 0 && static_cast<std::size_t>(p->connection) < n)
                for (int c = k; c < e; ++c) inColumn[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(p->connection)] = 1;
            k = e;
        }
    }
    for (int c = cMin; c <= cMax; ++c) {
        if (c < cMax) std::copy_n(inColumn.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(c - cMin) * n), n, present.begin());
        else std::fill(present.begin(), present.end(), 0);  // the column after the box ends every run
        for (std::size_t i = 0; i < n; ++i) {
            if (present[i]) ++run[i];
            else if (run[i] > 0) {
                narrowest[i] = std::min(narrowest[i], run[i]);
                run[i] = 0;
            }
        }
    }
    std::vector<double> out(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        out[i] = narrowest[i] == INT_MAX ? 0 : narrowest[i] / layout.card.pxPerMm;
    return out;
}

} // namespace origamic::layout_detail
