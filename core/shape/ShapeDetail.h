#pragma once
// Internal helpers shared by the shape stage's translation units. Not part of the public API.

#include "common/Raster.h"

#include <cstdint>
#include <vector>

namespace origamic::detail {

/// The rectangle around the silhouette (plus a ring of background) that edge detection works on.
struct SilhouetteFill {
    int x0 = 0, y0 = 0, width = 0, height = 0;  ///< The rectangle, in view pixels.
    bool empty() const { return width <= 0 || height <= 0; }
};

SilhouetteFill makeSilhouetteFill(const Mask& coverage);
Mask detectEdges(const FloatMap& image, const Mask& coverage, const SilhouetteFill& fill, double high,
                 double low);

/// Relabels non-zero labels 1..N in raster order of each label's first pixel; returns N.
int relabelRasterOrder(LabelMap& labels);

} // namespace origamic::detail
