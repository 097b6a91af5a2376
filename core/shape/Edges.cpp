// Canny edges of the bi-level shading and of the remapped depth map (thesis §4.1, Table 4.1).

#include "shape/Shape.h"
#include "shape/ShapeDetail.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace origamic {
namespace detail {

namespace {
// Fixed-point scale of a [0, 1] image: a full step gives a 3x3 Sobel response of 4 S = 16000 < 2^15.
constexpr double kEdgeScale = 4000.0;
// The rectangle keeps one ring of background around the silhouette for the 3x3 Sobel.
constexpr int kFillMargin = 2;
} // namespace

SilhouetteFill makeSilhouetteFill(const Mask& coverage)
{
    SilhouetteFill fill;
    int minX = coverage.width, minY = coverage.height, maxX = -1, maxY = -1;
    for (int y = 0; y < coverage.height; ++y) {
        const std::uint8_t* row = coverage.data() + coverage.index(0, y);
        for (int x = 0; x < coverage.width; ++x)
            if (row[x]) {
                minX = std::min(minX, x);
                maxX = std::max(maxX, x);
                minY = std::min(minY, y);
                maxY = std::max(maxY, y);
            }
    }
    if (maxX < 0) return fill;
    fill.x0 = std::max(0, minX - kFillMargin);
    fill.y0 = std::max(0, minY - kFillMargin);
    fill.width = std::min(coverage.width - 1, maxX + kFillMargin) - fill.x0 + 1;
    fill.height = std::min(coverage.height - 1, maxY + kFillMargin) - fill.y0 + 1;
    return fill;
}

Mask detectEdges(const FloatMap& image, const Mask& coverage, const SilhouetteFill& fill, double high, double low)
{
    Mask out(coverage.width, coverage.height, 0);
    if (fill.empty()) return out;
    const int W = coverage.width, H = coverage.height;
    const auto value = [&](int x, int y) {
        return std::lround(std::clamp(double(image.pixels[image.index(x, y)]), 0.0, 1.0) * kEdgeScale);
    };
    const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && coverage.at(x, y); };

    // The ring of background pixels touching the silhouette takes the nearest silhouette values
    // (the mean of its 4-neighbours inside, else of its diagonal ones), so the Sobel at the
    // silhouette sees no step into the background and the outline itself fires no edge.
    cv::Mat scaled(fill.height, fill.width, CV_16S, cv::Scalar(0));
    for (int ry = 0; ry < fill.height; ++ry) {
        auto* row = scaled.ptr<std::int16_t>(ry);
        const int y = fill.y0 + ry;
        for (int rx = 0; rx < fill.width; ++rx) {
            const int x = fill.x0 + rx;
            if (coverage.at(x, y)) {
                row[rx] = static_cast<std::int16_t>(value(x, y));
                continue;
            }
            long sum = 0;
            int n = 0;
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                if (inside(x + dx, y + dy)) sum += value(x + dx, y + dy), ++n;
            if (n == 0)
                for (const auto& [dx, dy] : {std::pair{1, 1}, {-1, 1}, {1, -1}, {-1, -1}})
                    if (inside(x + dx, y + dy)) sum += value(x + dx, y + dy), ++n;
            if (n > 0) row[rx] = static_cast<std::int16_t>(sum / n);
        }
    }
    cv::Mat dx, dy, edges;
    cv::Sobel(scaled, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(scaled, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
    // No gradient outside the silhouette: the background can neither fire nor feed hysteresis.
    for (int ry = 0; ry < fill.height; ++ry) {
        auto* gx = dx.ptr<std::int16_t>(ry);
        auto* gy = dy.ptr<std::int16_t>(ry);
        const std::uint8_t* cov = coverage.data() + coverage.index(fill.x0, fill.y0 + ry);
        for (int rx = 0; rx < fill.width; ++rx)
            if (!cov[rx]) gx[rx] = gy[rx] = 0;
    }
    // Thresholds are shares of a full 0-to-1 step, whose Sobel magnitude is 4 S.
    cv::Canny(dx, dy, edges, low * 4 * kEdgeScale, high * 4 * kEdgeScale, true);

    for (int ry = 0; ry < fill.height; ++ry) {
        const auto* row = edges.ptr<std::uint8_t>(ry);
        for (int rx = 0; rx < fill.width; ++rx) {
            const std::size_t idx = coverage.index(fill.x0 + rx, fill.y0 + ry);
            if (row[rx] && coverage.pixels[idx]) out.pixels[idx] = 1;
        }
    }
    return out;
}

} // namespace detail

Mask detectEdges(const FloatMap& image, const Mask& coverage, double high, double low)
{
    return detail::detectEdges(image, coverage, detail::makeSilhouetteFill(coverage), high, low);
}

Mask detectEdges(const Mask& binary, const Mask& coverage, double high, double low)
{
    FloatMap image(binary.width, binary.height, 0.0f);
    for (std::size_t i = 0; i < binary.pixels.size(); ++i) image.pixels[i] = binary.pixels[i] ? 1.0f : 0.0f;
    return detectEdges(image, coverage, high, low);
}

} // namespace origamic
