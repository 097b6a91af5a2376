#pragma once
// How deep inside its own label each pixel lies: the exact Euclidean distance to the nearest pixel
// that is not interior. The shape stage erodes pieces with it (a disc of radius r fits where it is
// at least r) and both the shape and the layer stage find their most interior points with it.

#include "common/Raster.h"

#include <vector>

namespace origamic {

/// Which neighbours must carry a pixel's label for the pixel to count as interior.
enum class Neighbourhood { Four, Eight };

struct InteriorDistance {
    int x0 = 0, y0 = 0;  ///< Where `dist` sits in the label map.
    FloatMap dist;       ///< The box's distances; empty when the box is empty.
};

/// Distances over the box [x0, x1] × [y0, y1] of `labels` (clipped to the map). Only labels with
/// `measured[label]` set count as interior (an empty list: every label but 0). A pixel's nearest
/// non-interior pixel is on its own label's rim, so a box holding a label's pixels gives the same
/// distances for them as the whole map.
InteriorDistance interiorDistance(const LabelMap& labels, int x0, int y0, int x1, int y1, Neighbourhood neighbourhood,
                                  const std::vector<char>& measured = {});

} // namespace origamic
