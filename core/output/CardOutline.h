#pragma once
// The printable drawing of a layout in millimetres: folds as exact straight lines at v = h − d,
// cuts as smooth curves fitted to the pixel contours (no staircase) that end exactly on fold ends:
// few cubic Béziers, each fitted by least squares over as many simplified spans as the tolerance
// allows (after Schneider), joined with shared tangents.
// Every exporter (SVG, PDF, DXF, PNG) draws from this one description.

#include "layout/SheetLayout.h"

#include <vector>

namespace origamic {

/// Sheet-space point: x mm right of centre, v mm up from the central fold.
struct SheetPoint {
    double x = 0, v = 0;
};

/// A cubic Bézier piece; a straight piece has its control points on the chord.
struct CubicSegment {
    SheetPoint p0, c0, c1, p1;
};

struct CutPath {
    std::vector<CubicSegment> segments;  ///< Consecutive: segments[i].p1 == segments[i+1].p0.
    bool closed = false;
    int sides[2] = {-1, -1};  ///< Sheet labels (patch ids, −1 cut away) on its two sides.
};

struct FoldLine {
    SheetPoint a, b;  ///< Horizontal on the sheet: a.v == b.v.
    FoldKind kind = FoldKind::Valley;
    int verticalPatch = 0, horizontalPatch = 0;
};

/// One patch's area on the sheet as closed loops drawn from the same pieces as the cuts (the fitted
/// curves, bit-identical) and the folds and sheet border (straight); fill it with the even-odd rule,
/// so loops inside loops are holes.
struct PatchRegion {
    int patch = 0;
    std::vector<std::vector<CubicSegment>> loops;  ///< Each closed: back().p1 == front().p0.
};

struct CardOutline {
    double widthMm = 0, heightMm = 0;  ///< The sheet.
    std::vector<FoldLine> folds;
    std::vector<CutPath> cuts;
    std::vector<PatchRegion> regions;  ///< Every patch with pixels on the sheet, ascending id.
};

/// Traces the boundaries between patches (and cut-away areas) that are not folds, fits curves.
/// `toleranceMm`: the largest distance of a fitted curve from the pixel contour.
CardOutline outlineOf(const SheetLayout& layout, double toleranceMm = kCutFitToleranceMm);

} // namespace origamic
