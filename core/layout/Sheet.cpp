// From the front view and the connections to the sheet: claims, patches and folds (GEOMETRY.md).
#include "layout/Layout.h"
#include "layout/LayoutDetail.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

namespace origamic {

namespace {

constexpr double kMinNeckMm = 0.6;  // the narrowest paper bridge a cut card keeps

// A fold must leave the narrowest bridge between the cuts fitted at its ends (outlineOf's 0.25 mm
// tolerance each): a shorter one no hand can crease, and the drawing's cut strokes cover it.
constexpr double kMinFoldMm = 2 * kCutFitToleranceMm + kMinNeckMm;

int toPx(double mm, double pxPerMm) { return static_cast<int>(std::lround(mm * pxPerMm)); }

/// Owner of a sheet pixel before patches are split into connected pieces, packed in one int:
/// the kind in the top bits, the layer id or connection index below.
enum OwnerKind : std::uint32_t { Backdrop = 1, Ground = 2, LayerOwner = 3, ConnectionOwner = 4 };
constexpr int kKindShift = 27;
constexpr std::uint32_t kIndexMask = (1u << kKindShift) - 1;
constexpr std::uint32_t owner(OwnerKind kind, int index) { return (static_cast<std::uint32_t>(kind) << kKindShift) | static_cast<std::uint32_t>(index); }
constexpr OwnerKind kindOf(std::uint32_t o) { return static_cast<OwnerKind>(o >> kKindShift); }
constexpr int indexOf(std::uint32_t o) { return static_cast<int>(o & kIndexMask); }
constexpr bool claimed(std::uint32_t o) { return kindOf(o) == LayerOwner || kindOf(o) == ConnectionOwner; }

/// Distance in whole pixels of a layer id (0 = backdrop).
int layerDistancePx(const SheetLayout& layout, int layer)
{
    if (layer <= 0) return 0;
    return toPx(layout.layers.layers.at(static_cast<std::size_t>(layer - 1)).distanceMm, layout.card.pxPerMm);
}

/// A run of equal owners in one sheet row, a node of the union-find that splits owners into pieces.
struct OwnerRun {
    int row = 0, c0 = 0, c1 = 0;
    std::uint32_t owner = 0;
    int parent = 0;
};

int findRoot(std::vector<OwnerRun>& runs, int i)
{
    while (runs[static_cast<std::size_t>(i)].parent != i) {
        OwnerRun& r = runs[static_cast<std::size_t>(i)];
        r.parent = runs[static_cast<std::size_t>(r.parent)].parent;
        i = r.parent;
    }
    return i;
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
    const auto at = [cols](int c, int r) { return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c); };

    const auto layerCount = layout.layers.layers.size();
    std::vector<int> dpx(layerCount + 1, 0);
    for (const Layer& l : layout.layers.layers) dpx[static_cast<std::size_t>(l.id)] = layerDistancePx(layout, l.id);

    // Only a box of the sheet holds anything but backdrop and ground: the layers' cells
    // (v = y − d) and the connections' cells. Outside it every row is plain backdrop (v > 0) or
    // ground, so only the box gets a raster of owners; outside rows enter the pieces as whole runs.
    int bx0 = cols, bx1 = -1, by0 = rows, by1 = -1;
    const auto include = [&](int c0, int c1, int r0, int r1) {
        r0 = std::max(r0, 0);
        r1 = std::min(r1, rows - 1);
        if (c1 < c0 || r1 < r0) return;
        bx0 = std::min(bx0, c0);
        bx1 = std::max(bx1, c1);
        by0 = std::min(by0, r0);
        by1 = std::max(by1, r1);
    };
    {
        const std::vector<std::array<int, 4>> boxes = layout_detail::labelBoxes(layout.front, layerCount);
        for (std::size_t id = 1; id <= layerCount; ++id)
            include(boxes[id][0], boxes[id][2], boxes[id][1] + dpx[id], boxes[id][3] + dpx[id]);
    }
    for (const Connection& con : layout.connections) {
        const int rowAbove = frontRows - toPx(con.heightMm, p) - 1;
        if (rowAbove < 0 || rowAbove + 1 >= frontRows) continue;
        include(std::max(0, toPx(con.x0Mm + card.widthMm / 2, p)), std::min(cols, toPx(con.x1Mm + card.widthMm / 2, p)) - 1,
                rowAbove + 1, rowAbove + layerDistancePx(layout, con.source));
    }
    const bool anyBox = bx1 >= bx0;
    const int bw = anyBox ? bx1 - bx0 + 1 : 0, bh = anyBox ? by1 - by0 + 1 : 0;
    const auto plain = [centre](int r) { return owner(r < centre ? Backdrop : Ground, 0); };
    // Rebuilt after every change of the refinement at about the same size: the scratch raster is kept.
    thread_local std::vector<std::uint32_t> owners;
    owners.resize(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh));
    for (int r = by0; r <= by1; ++r)
        std::fill_n(owners.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(r - by0) * static_cast<std::size_t>(bw)), bw, plain(r));
    const auto ownerAt = [&](int c, int r) -> std::uint32_t& {
        return owners[static_cast<std::size_t>(r - by0) * static_cast<std::size_t>(bw) + static_cast<std::size_t>(c - bx0)];
    };

    // Front layers claim the sheet first (GEOMETRY.md): a deeper layer loses what they already hold.
    // One pass over the front view: a cell goes to the layer earliest in the claim order.
    std::vector<int> order;
    for (const Layer& l : layout.layers.layers) order.push_back(l.id);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return layout.layers.layers[static_cast<std::size_t>(a - 1)].distanceMm
            > layout.layers.layers[static_cast<std::size_t>(b - 1)].distanceMm;
    });
    std::vector<int> priority(layerCount + 1, 0);
    for (std::size_t i = 0; i < order.size(); ++i) priority[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    for (int rf = 0; rf < frontRows; ++rf) {
        const std::int32_t* frontRow = layout.front.data() + static_cast<std::size_t>(rf) * static_cast<std::size_t>(cols);
        for (int c = 0; c < cols;) {  // by runs of one label: a run lands on one sheet row
            const int id = frontRow[c];
            const int e = runEnd(frontRow, c, cols);
            const int rs = id > 0 ? rf + dpx[static_cast<std::size_t>(id)] : rows;  // v = y − d
            if (static_cast<std::size_t>(id) > layerCount || rs >= rows) {
                c = e;
                continue;
            }
            for (std::uint32_t* o = &ownerAt(c, rs); c < e; ++c, ++o) {
                if (kindOf(*o) == LayerOwner && priority[static_cast<std::size_t>(indexOf(*o))] < priority[static_cast<std::size_t>(id)]) continue;
                *o = owner(LayerOwner, id);
            }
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
            for (int r = top; r <= bottom && free; ++r) free = r >= 0 && r < rows && !claimed(ownerAt(c, r));
            if (!free) continue;
            for (int r = top; r <= bottom; ++r) ownerAt(c, r) = owner(ConnectionOwner, static_cast<int>(ci));
            ++kept;
        }
        if (kept < c1 - c0)
            layout.notes.push_back("connection " + std::to_string(ci) + ": " + std::to_string(c1 - c0 - kept)
                                   + " of its columns had no room on the sheet");
    }

    // Patches: 4-connected pieces of each owner, found on runs of equal owners row by row (a
    // union-find over runs), numbered in the raster order of their first pixel. Ground and
    // backdrop pieces touching the sheet's border are the held halves (patches 0 and 1); other
    // pieces of them are loose.
    // Pieces joined only through a neck narrower than kMinNeckMm are apart: a knife (and the SVG's
    // fitted cuts) sever such a neck, so the linkage must not count on it.
    const int neckPx = std::max(1, toPx(kMinNeckMm, p));
    thread_local std::vector<OwnerRun> runs;
    runs.clear();
    std::size_t previousRow = 0;  // first run of the row above
    const auto addRun = [&](int r, int c0, int c1, std::uint32_t o, std::size_t rowStart) {
        if (runs.size() > rowStart && runs.back().owner == o && runs.back().c1 == c0) runs.back().c1 = c1;
        else runs.push_back({r, c0, c1, o, static_cast<int>(runs.size())});
    };
    for (int r = 0; r < rows; ++r) {
        const std::size_t rowStart = runs.size();
        if (!anyBox || r < by0 || r > by1) {
            addRun(r, 0, cols, plain(r), rowStart);
        } else {
            if (bx0 > 0) addRun(r, 0, bx0, plain(r), rowStart);
            const std::uint32_t* row = &ownerAt(bx0, r);
            for (int c = 0; c < bw;) {
                const int e = runEnd(row, c, bw);
                addRun(r, bx0 + c, bx0 + e, row[c], rowStart);
                c = e;
            }
            if (bx1 + 1 < cols) addRun(r, bx1 + 1, cols, plain(r), rowStart);
        }
        // Runs of the row above overlapping a run with the same owner are the same piece.
        std::size_t above = previousRow;
        for (std::size_t self = rowStart; self < runs.size(); ++self) {
            const int c0 = runs[self].c0, c1 = runs[self].c1;
            while (above < rowStart && runs[above].c1 <= c0) ++above;
            for (std::size_t k = above; k < rowStart && runs[k].c0 < c1; ++k) {
                if (runs[k].owner != runs[self].owner) continue;
                const bool thin = c1 - c0 < neckPx && runs[k].c1 - runs[k].c0 < neckPx;  // a thin strip stays one piece
                if (!thin && std::min(c1, runs[k].c1) - std::max(c0, runs[k].c0) < neckPx) continue;
                const int a = findRoot(runs, static_cast<int>(k)), b = findRoot(runs, static_cast<int>(self));
                if (a != b) runs[static_cast<std::size_t>(std::max(a, b))].parent = std::min(a, b);
            }
        }
        previousRow = rowStart;
    }
    // A root is its piece's first run in raster order, so ascending roots are the discovery order.
    std::vector<int> idOfRoot(runs.size(), -1);
    std::vector<char> touchesBorder(runs.size(), 0);
    std::vector<int> pixelsOfRoot(runs.size(), 0);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto root = static_cast<std::size_t>(findRoot(runs, static_cast<int>(i)));
        const OwnerRun& run = runs[i];
        pixelsOfRoot[root] += run.c1 - run.c0;
        if ((kindOf(run.owner) == Backdrop && run.row == 0) || (kindOf(run.owner) == Ground && run.row == rows - 1))
            touchesBorder[root] = 1;
    }
    layout.patches.clear();
    layout.patches.push_back({0, PatchKind::Backdrop, 0, -1, 0, 0, 0});
    layout.patches.push_back({1, PatchKind::Ground, 0, -1, 0, 0, 0});
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (static_cast<std::size_t>(runs[i].parent) != i) continue;
        const std::uint32_t o = runs[i].owner;
        int id = 0;
        if (kindOf(o) == Backdrop && touchesBorder[i]) id = 0;
        else if (kindOf(o) == Ground && touchesBorder[i]) id = 1;
        else {
            Patch patch;
            patch.id = static_cast<int>(layout.patches.size());
            switch (kindOf(o)) {
            case Backdrop: patch.kind = PatchKind::Backdrop; break;
            case Ground: patch.kind = PatchKind::Ground; break;
            case LayerOwner:
                patch.kind = PatchKind::Layer;
                patch.layer = indexOf(o);
                patch.distanceMm = layerDistancePx(layout, indexOf(o)) / p;
                break;
            case ConnectionOwner:
                patch.kind = PatchKind::Connection;
                patch.connection = indexOf(o);
                patch.heightMm = toPx(layout.connections[static_cast<std::size_t>(indexOf(o))].heightMm, p) / p;
                break;
            }
            layout.patches.push_back(patch);
            id = patch.id;
        }
        idOfRoot[i] = id;
        layout.patches[static_cast<std::size_t>(id)].pixelCount += pixelsOfRoot[i];
    }
    if (layout.sheet.width != cols || layout.sheet.height != rows) layout.sheet = LabelMap(cols, rows, -1);
    std::vector<int> idOfRun(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const OwnerRun& run = runs[i];
        idOfRun[i] = idOfRoot[static_cast<std::size_t>(findRoot(runs, static_cast<int>(i)))];
        std::int32_t* first = layout.sheet.data() + at(run.c0, run.row);
        const int n = run.c1 - run.c0;
        // A plain row outside the box is mostly so already (the sheet is rebuilt in place): reading is cheaper.
        if (n == cols && first[0] == idOfRun[i] && runEnd(first, 0, n) == n) continue;
        std::fill(first, first + n, idOfRun[i]);
    }

    // Folds: a horizontal pixel boundary between a vertical and a horizontal patch exactly at v = h − d.
    layout.folds.clear();
    struct Run {
        int above = -1, below = -1, start = 0;
    };
    std::vector<Fold> central, others;
    // Two rows outside the box are each one patch across, the same one unless they meet at the
    // central fold: only the rows next to the box and the central fold can hold folds.
    std::vector<int> foldRows;
    for (int r = anyBox ? std::max(0, by0 - 1) : 0; anyBox && r <= std::min(rows - 2, by1); ++r) foldRows.push_back(r);
    if (centre - 1 >= 0 && centre - 1 <= rows - 2 && !std::binary_search(foldRows.begin(), foldRows.end(), centre - 1)) {
        foldRows.push_back(centre - 1);
        std::sort(foldRows.begin(), foldRows.end());
    }
    const int minFoldPx = static_cast<int>(std::ceil(kMinFoldMm * p - 1e-9));
    for (int r : foldRows) {
        const int boundaryPx = centre - (r + 1);  // v of the boundary in pixels
        Run run;
        auto flush = [&](int end) {
            if (run.above < 0) return;
            // Too short to draw or crease (kMinFoldMm): a cut, which holds nothing.
            if (r != centre - 1 && end - run.start < minFoldPx) {
                run = Run{};
                return;
            }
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
        // Left and right of the box both rows hold one plain patch each: the same one, or (only at
        // the central fold) backdrop above ground, which folds all across.
        const bool across = r == centre - 1;
        const int cs = across ? 0 : std::max(0, bx0 - 1), ce = across ? cols : std::min(cols, bx1 + 2);
        const std::int32_t* rowA = layout.sheet.data() + layout.sheet.index(0, r);
        const std::int32_t* rowB = rowA + cols;
        for (int c = cs; c < ce; ++c) {
            if (run.above < 0 && rowA[c] == rowB[c])  // no fold open: on to where the rows differ
                c = firstDifference(rowA, rowB, c, ce);
            if (c >= ce) break;
            const int ia = rowA[c], ib = rowB[c];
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
        flush(ce);
    }
    layout.folds = central;
    layout.folds.insert(layout.folds.end(), others.begin(), others.end());

    // Loose pieces of ground or backdrop that no pop-up patch folds into would fall out or flap
    // on the central fold alone: they are cut away, with their folds. A fold between two plain
    // pieces holds neither up (a loose backdrop and ground pair fall out together).
    std::vector<int> popupFolds(layout.patches.size(), 0);
    for (const Fold& f : layout.folds) {
        const Patch& a = layout.patches[static_cast<std::size_t>(f.verticalPatch)];
        const Patch& b = layout.patches[static_cast<std::size_t>(f.horizontalPatch)];
        const auto plain = [](const Patch& q) { return q.kind == PatchKind::Backdrop || q.kind == PatchKind::Ground; };
        if (plain(a) && plain(b)) continue;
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
    // Rows outside the box hold only the held patches 0 and 1, which keep their ids; inside it only
    // the runs of renumbered or dropped patches are painted again.
    if (kept.size() != layout.patches.size())
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const OwnerRun& run = runs[i];
            const int id = idOfRun[i];
            if (id < 0 || remap[static_cast<std::size_t>(id)] == id) continue;
            std::fill(layout.sheet.pixels.begin() + static_cast<std::ptrdiff_t>(at(run.c0, run.row)),
                      layout.sheet.pixels.begin() + static_cast<std::ptrdiff_t>(at(run.c1, run.row)), remap[static_cast<std::size_t>(id)]);
        }
    std::vector<Fold> keptFolds;
    for (Fold f : layout.folds) {
        f.verticalPatch = remap[static_cast<std::size_t>(f.verticalPatch)];
        f.horizontalPatch = remap[static_cast<std::size_t>(f.horizontalPatch)];
        if (f.verticalPatch >= 0 && f.horizontalPatch >= 0) keptFolds.push_back(f);
    }
    layout.folds = std::move(keptFolds);
    layout.patches = std::move(kept);
}

std::vector<ThinFace> thinFaces(const SheetLayout& layout)
{
    std::vector<ThinFace> faces;
    const double p = layout.card.pxPerMm;
    const int frontRows = layout.front.height > 0 ? layout.front.height : layout.sheet.height / 2;
    const auto boundaryOf = [&](const Fold& f) { return frontRows - toPx(f.vMm, p); };  // rows below it start here
    const auto columnOf = [&](double xMm) { return toPx(xMm + layout.card.widthMm / 2, p); };
    const double fitPx = kCutFitToleranceMm * p;
    for (const Fold& above : layout.folds) {
        if (above.kind != FoldKind::Mountain) continue;  // its vertical patch lies below it
        for (const Fold& below : layout.folds) {
            if (below.kind != FoldKind::Valley || below.verticalPatch != above.verticalPatch) continue;
            const int top = boundaryOf(above), bottom = boundaryOf(below);
            if (bottom <= top || bottom - top >= fitPx - 1e-9 || top < 0 || bottom > layout.sheet.height) continue;
            const int c0 = std::max(0, columnOf(std::max(above.x0Mm, below.x0Mm)));
            const int c1 = std::min(layout.sheet.width, columnOf(std::min(above.x1Mm, below.x1Mm)));
            for (int c = c0; c < c1; ++c) {
                bool run = true;
                for (int r = top; r < bottom && run; ++r)
                    run = layout.sheet.at(c, r) == above.verticalPatch;
                if (!run) continue;
                faces.push_back({above.verticalPatch, above.horizontalPatch, below.horizontalPatch, (bottom - top) / p,
                                 layout.xOfColumnLeft(c)});
                break;
            }
        }
    }
    return faces;
}

std::string describeThinFace(const SheetLayout& layout, const ThinFace& face)
{
    const auto patch = [&](int id) -> const Patch& { return layout.patches.at(static_cast<std::size_t>(id)); };
    const Patch& v = patch(face.patch);
    const Patch &a = patch(face.above), &b = patch(face.below);
    const auto name = [&](const Patch& h) {
        return h.kind == PatchKind::Connection ? "connection " + std::to_string(h.connection) : std::string("the ground");
    };
    std::string between = name(a) + " and " + name(b);
    if (a.kind == PatchKind::Connection && b.kind == PatchKind::Connection)
        between = "connections " + std::to_string(a.connection) + " and " + std::to_string(b.connection);
    char height[32];
    std::snprintf(height, sizeof height, "%.1f", face.heightMm);
    return (v.kind == PatchKind::Layer ? "layer " + std::to_string(v.layer) + "'s face" : std::string("the backdrop"))
        + " between " + between + " is " + height + " mm tall: too thin to fold";
}

} // namespace origamic
