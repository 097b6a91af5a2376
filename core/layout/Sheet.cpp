// From the front view and the connections to the sheet: claims, patches and folds (GEOMETRY.md).
#include "layout/Layout.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <stdexcept>

namespace origamic {

namespace {

constexpr int kUnclaimed = -2;

int toPx(double mm, double pxPerMm) { return static_cast<int>(std::lround(mm * pxPerMm)); }

/// Owner of a sheet pixel before patches are split into connected pieces.
struct Owner {
    enum Kind : std::int8_t { None, Backdrop, Ground, Layer, Connection } kind = None;
    int index = 0;  // layer id or connection index
    bool operator==(const Owner&) const = default;
};

/// Distance in whole pixels of a layer id (0 = backdrop).
int layerDistancePx(const SheetLayout& layout, int layer)
{
    if (layer <= 0) return 0;
    return toPx(layout.layers.layers.at(static_cast<std::size_t>(layer - 1)).distanceMm, layout.card.pxPerMm);
}

} // namespace

void rebuildSheet(SheetLayout& layout)
{
    const CardSpec& card = layout.card;
    const int cols = layout.front.width;
    const int frontRows = layout.front.height;
    const int rows = layout.sheetRows();
    const int centre = frontRows;  // sheet row index of the first row below the central fold (v < 0)
    const double p = card.pxPerMm;

    Raster<Owner> owner(cols, rows);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) owner.at(c, r) = {r < centre ? Owner::Backdrop : Owner::Ground, 0};

    // Front layers claim the sheet first (GEOMETRY.md): a deeper layer loses what they already hold.
    std::vector<int> order;
    for (const Layer& l : layout.layers.layers) order.push_back(l.id);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return layout.layers.layers[static_cast<std::size_t>(a - 1)].distanceMm
            > layout.layers.layers[static_cast<std::size_t>(b - 1)].distanceMm;
    });
    Raster<std::uint8_t> claimed(cols, rows, 0);
    for (int id : order) {
        const int dpx = layerDistancePx(layout, id);
        for (int rf = 0; rf < frontRows; ++rf)
            for (int c = 0; c < cols; ++c) {
                if (layout.front.at(c, rf) != id) continue;
                const int rs = rf + dpx;  // v = y − d
                if (rs >= rows || claimed.at(c, rs)) continue;
                owner.at(c, rs) = {Owner::Layer, id};
                claimed.at(c, rs) = 1;
            }
    }

    // Connections: per column from the source's top (v = h − d_source) to the far end visible
    // just above h in the front view (v = h − d_far). A column that would overlap a layer is dropped.
    for (std::size_t ci = 0; ci < layout.connections.size(); ++ci) {
        Connection& con = layout.connections[ci];
        const int hpx = toPx(con.heightMm, p);         // pixel rows above the ground
        const int rowAbove = frontRows - hpx - 1;      // front row just above h
        const int rowBelow = frontRows - hpx;          // front row just below h
        const int dSrc = layerDistancePx(layout, con.source);
        const int c0 = std::max(0, toPx(con.x0Mm + card.widthMm / 2, p));
        const int c1 = std::min(cols, toPx(con.x1Mm + card.widthMm / 2, p));
        int kept = 0;
        for (int c = c0; c < c1; ++c) {
            if (rowAbove < 0 || rowBelow >= frontRows) break;
            if (layout.front.at(c, rowBelow) != con.source) continue;
            const int far = layout.front.at(c, rowAbove);
            const int dFar = layerDistancePx(layout, far);
            if (dFar >= dSrc) continue;
            const int top = rowAbove + 1 + dFar;  // sheet row of the first pixel below v = h − d_far
            const int bottom = rowAbove + dSrc;   // sheet row of the last pixel above v = h − d_source
            bool free = true;
            for (int r = top; r <= bottom && free; ++r) free = r >= 0 && r < rows && !claimed.at(c, r);
            if (!free) continue;
            for (int r = top; r <= bottom; ++r) {
                owner.at(c, r) = {Owner::Connection, static_cast<int>(ci)};
                claimed.at(c, r) = 1;
            }
            ++kept;
        }
        if (kept < c1 - c0)
            layout.notes.push_back("connection " + std::to_string(ci) + ": " + std::to_string(c1 - c0 - kept)
                                   + " of its columns had no room on the sheet");
    }

    // Patches: connected pieces of each owner. Ground and backdrop pieces touching the sheet's
    // border are the held halves (patches 1 and 0); other pieces of them are loose.
    layout.sheet = LabelMap(cols, rows, -1);
    layout.patches.clear();
    layout.patches.push_back({0, PatchKind::Backdrop, 0, -1, 0, 0, 0});
    layout.patches.push_back({1, PatchKind::Ground, 0, -1, 0, 0, 0});
    std::vector<int> queueX, queueY;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            if (layout.sheet.at(c, r) != -1) continue;
            const Owner o = owner.at(c, r);
            // Flood the piece first, then decide its patch id.
            std::vector<std::pair<int, int>> piece;
            bool touchesBorder = false;
            std::queue<std::pair<int, int>> q;
            q.push({c, r});
            layout.sheet.at(c, r) = kUnclaimed;
            while (!q.empty()) {
                auto [x, y] = q.front();
                q.pop();
                piece.push_back({x, y});
                if ((o.kind == Owner::Backdrop && y == 0) || (o.kind == Owner::Ground && y == rows - 1))
                    touchesBorder = true;
                const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
                for (int k = 0; k < 4; ++k) {
                    if (!layout.sheet.contains(nx[k], ny[k]) || layout.sheet.at(nx[k], ny[k]) != -1) continue;
                    if (!(owner.at(nx[k], ny[k]) == o)) continue;
                    layout.sheet.at(nx[k], ny[k]) = kUnclaimed;
                    q.push({nx[k], ny[k]});
                }
            }
            int id = 0;
            if (o.kind == Owner::Backdrop && touchesBorder) id = 0;
            else if (o.kind == Owner::Ground && touchesBorder) id = 1;
            else {
                Patch patch;
                patch.id = static_cast<int>(layout.patches.size());
                switch (o.kind) {
                case Owner::Backdrop: patch.kind = PatchKind::Backdrop; break;
                case Owner::Ground: patch.kind = PatchKind::Ground; break;
                case Owner::Layer:
                    patch.kind = PatchKind::Layer;
                    patch.layer = o.index;
                    patch.distanceMm = layerDistancePx(layout, o.index) / p;
                    break;
                case Owner::Connection:
                    patch.kind = PatchKind::Connection;
                    patch.connection = o.index;
                    patch.heightMm = toPx(layout.connections[static_cast<std::size_t>(o.index)].heightMm, p) / p;
                    break;
                case Owner::None: break;
                }
                layout.patches.push_back(patch);
                id = patch.id;
            }
            for (auto [x, y] : piece) layout.sheet.at(x, y) = id;
            layout.patches[static_cast<std::size_t>(id)].pixelCount += static_cast<int>(piece.size());
        }

    // Folds: a horizontal pixel boundary between a vertical and a horizontal patch exactly at v = h − d.
    layout.folds.clear();
    struct Run {
        int above = -1, below = -1, start = 0;
    };
    std::vector<Fold> central, others;
    for (int r = 0; r + 1 < rows; ++r) {
        const int boundaryPx = centre - (r + 1);  // v of the boundary in pixels
        Run run;
        auto flush = [&](int end) {
            if (run.above < 0) return;
            const Patch& a = layout.patches[static_cast<std::size_t>(run.above)];
            const Patch& b = layout.patches[static_cast<std::size_t>(run.below)];
            Fold f;
            f.verticalPatch = a.vertical() ? a.id : b.id;
            f.horizontalPatch = a.vertical() ? b.id : a.id;
            f.vMm = boundaryPx / p;
            f.x0Mm = layout.xOfColumnLeft(run.start);
            f.x1Mm = layout.xOfColumnLeft(end);
            f.kind = a.vertical() ? FoldKind::Valley : FoldKind::Mountain;
            (f.verticalPatch == 0 && f.horizontalPatch == 1 ? central : others).push_back(f);
            run = Run{};
        };
        for (int c = 0; c < cols; ++c) {
            const int ia = layout.sheet.at(c, r), ib = layout.sheet.at(c, r + 1);
            bool fold = false;
            if (ia >= 0 && ib >= 0 && ia != ib) {
                const Patch& a = layout.patches[static_cast<std::size_t>(ia)];
                const Patch& b = layout.patches[static_cast<std::size_t>(ib)];
                if (a.vertical() != b.vertical()) {
                    const Patch& vert = a.vertical() ? a : b;
                    const Patch& hor = a.vertical() ? b : a;
                    fold = toPx(hor.heightMm, p) - toPx(vert.distanceMm, p) == boundaryPx;
                }
            }
            if (fold && (ia != run.above || ib != run.below)) {
                flush(c);
                run = {ia, ib, c};
            } else if (!fold)
                flush(c);
        }
        flush(cols);
    }
    layout.folds = central;
    layout.folds.insert(layout.folds.end(), others.begin(), others.end());

    // Loose pieces of ground or backdrop that no pop-up patch folds into would fall out or flap
    // on the central fold alone: they are cut away, with their folds.
    std::vector<int> popupFolds(layout.patches.size(), 0);
    for (const Fold& f : layout.folds) {
        const bool toHeld = f.verticalPatch <= 1 || f.horizontalPatch <= 1;
        const bool bothHeldOrLoose = [&] {
            const Patch& a = layout.patches[static_cast<std::size_t>(f.verticalPatch)];
            const Patch& b = layout.patches[static_cast<std::size_t>(f.horizontalPatch)];
            const auto plain = [](const Patch& q) { return q.kind == PatchKind::Backdrop || q.kind == PatchKind::Ground; };
            return plain(a) && plain(b);
        }();
        if (toHeld && bothHeldOrLoose) continue;
        ++popupFolds[static_cast<std::size_t>(f.verticalPatch)];
        ++popupFolds[static_cast<std::size_t>(f.horizontalPatch)];
    }
    std::vector<int> remap(layout.patches.size(), -1);
    std::vector<Patch> kept;
    for (const Patch& pt : layout.patches) {
        const bool loose = pt.id > 1 && (pt.kind == PatchKind::Backdrop || pt.kind == PatchKind::Ground)
            && popupFolds[static_cast<std::size_t>(pt.id)] == 0;
        if (loose) continue;
        remap[static_cast<std::size_t>(pt.id)] = static_cast<int>(kept.size());
        kept.push_back(pt);
        kept.back().id = static_cast<int>(kept.size()) - 1;
    }
    for (int& v : layout.sheet.pixels)
        if (v >= 0) v = remap[static_cast<std::size_t>(v)];
    std::vector<Fold> keptFolds;
    for (Fold f : layout.folds) {
        f.verticalPatch = remap[static_cast<std::size_t>(f.verticalPatch)];
        f.horizontalPatch = remap[static_cast<std::size_t>(f.horizontalPatch)];
        if (f.verticalPatch >= 0 && f.horizontalPatch >= 0) keptFolds.push_back(f);
    }
    layout.folds = std::move(keptFolds);
    layout.patches = std::move(kept);
}

} // namespace origamic
