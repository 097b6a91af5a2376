#pragma once
// The card and the front-view raster that the shape stage works on.
//
// Card coordinates (GEOMETRY.md): x mm to the right of the card's centre line, y mm above the
// ground, z mm in front of the backdrop. The sheet is `widthMm` x `heightMm` flat; the central fold
// halves it, so the backdrop (and the ground) are `widthMm` x `heightMm / 2`. The front view looks
// along -z at the backdrop: it covers x in [-W/2, W/2] and y in [0, H/2].

#include "common/Geometry.h"

#include <cmath>

namespace origamic {

struct CardSpec {
    double widthMm = 150;   ///< Sheet width.
    double heightMm = 200;  ///< Sheet height, both halves (backdrop + ground).
    double pxPerMm = 5;     ///< Resolution of every raster stage.

    bool operator==(const CardSpec&) const = default;

    double backdropHeightMm() const { return heightMm / 2; }
    int viewWidthPx() const { return static_cast<int>(std::lround(widthMm * pxPerMm)); }
    int viewHeightPx() const { return static_cast<int>(std::lround(backdropHeightMm() * pxPerMm)); }

    /// Centre of pixel (col, row) of the front view, in card millimetres (x, y).
    Vec2 pixelToCard(double col, double row) const
    {
        return {(col + 0.5) / pxPerMm - widthMm / 2, backdropHeightMm() - (row + 0.5) / pxPerMm};
    }
    /// Fractional pixel coordinates (col, row) whose centre is card point (x, y).
    Vec2 cardToPixel(double x, double y) const
    {
        return {(x + widthMm / 2) * pxPerMm - 0.5, (backdropHeightMm() - y) * pxPerMm - 0.5};
    }
};

} // namespace origamic
