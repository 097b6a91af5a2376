#include "common/InteriorDistance.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace origamic {

InteriorDistance interiorDistance(const LabelMap& labels, int x0, int y0, int x1, int y1, Neighbourhood neighbourhood,
                                  const std::vector<char>& measured)
{
    InteriorDistance out;
    const int W = labels.width, H = labels.height;
    x0 = std::max(0, x0);
    y0 = std::max(0, y0);
    x1 = std::min(W - 1, x1);
    y1 = std::min(H - 1, y1);
    if (x1 < x0 || y1 < y0) return out;
    out.x0 = x0;
    out.y0 = y0;
    const bool eight = neighbourhood == Neighbourhood::Eight;
    cv::Mat interior(y1 - y0 + 1, x1 - x0 + 1, CV_8U, cv::Scalar(0));
    for (int y = std::max(1, y0); y <= std::min(H - 2, y1); ++y) {
        const std::int32_t* up = labels.data() + labels.index(0, y - 1);
        const std::int32_t* mid = labels.data() + labels.index(0, y);
        const std::int32_t* down = labels.data() + labels.index(0, y + 1);
        std::uint8_t* dst = interior.ptr<std::uint8_t>(y - y0) - x0;
        for (int x = std::max(1, x0); x <= std::min(W - 2, x1); ++x) {
            const std::int32_t l = mid[x];
            if (l == 0 || (!measured.empty() && !measured[static_cast<std::size_t>(l)])) continue;
            dst[x] = up[x] == l && mid[x - 1] == l && mid[x + 1] == l && down[x] == l
                && (!eight || (up[x - 1] == l && up[x + 1] == l && down[x - 1] == l && down[x + 1] == l));
        }
    }
    out.dist = FloatMap(x1 - x0 + 1, y1 - y0 + 1, 0.0f);
    cv::Mat dist(out.dist.height, out.dist.width, CV_32F, out.dist.data());
    // Exact Euclidean distances, so "at least r from the outline" means a disc of radius r fits.
    cv::distanceTransform(interior, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    return out;
}

} // namespace origamic
