// PNGs of every shape-stage intermediate, for the CLI's --debug-images and for looking at results.

#include "shape/Shape.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace origamic {
namespace {

void write(const std::filesystem::path& path, const cv::Mat& image)
{
    bool ok = false;
    try {
        ok = cv::imwrite(path.string(), image);
    } catch (const cv::Exception& e) {
        throw std::runtime_error("Cannot write " + path.string() + ": " + e.what());
    }
    if (!ok) throw std::runtime_error("Cannot write " + path.string());
}

cv::Mat grey(const Mask& m)
{
    cv::Mat out(m.height, m.width, CV_8U);
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) out.at<std::uint8_t>(y, x) = m.at(x, y) ? 255 : 0;
    return out;
}

cv::Mat grey(const FloatMap& f)
{
    cv::Mat out(f.height, f.width, CV_8U);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            out.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(std::clamp(f.at(x, y), 0.0f, 1.0f) * 255));
    return out;
}

// Label colours; with `shading`, blended over it so the segments still show the model's form.
cv::Mat colour(const LabelMap& labels, const Mask* shading)
{
    cv::Mat out(labels.height, labels.width, CV_8UC3);
    for (int y = 0; y < labels.height; ++y)
        for (int x = 0; x < labels.width; ++x) {
            const int l = labels.at(x, y);
            auto c = labelColour(l);
            if (shading && l > 0) {
                const double lit = shading->at(x, y) ? 1.0 : 0.55;
                for (auto& v : c) v = static_cast<std::uint8_t>(std::lround(v * lit));
            }
            out.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);  // OpenCV stores BGR.
        }
    return out;
}

} // namespace

void writeStageImages(const ShapeResult& result, const std::filesystem::path& dir)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("Cannot create " + dir.string() + ": " + ec.message());
    write(dir / "shading.png", grey(result.shading));
    write(dir / "depth.png", grey(result.depth));
    write(dir / "remapped-depth.png", grey(result.remappedDepth));
    write(dir / "shading-edges.png", grey(result.shadingEdges));
    write(dir / "depth-edges.png", grey(result.depthEdges));
    write(dir / "pieces.png", colour(result.pieces, nullptr));
    write(dir / "segments-unmerged.png", colour(result.unmergedSegments, nullptr));
    write(dir / "segments.png", colour(result.segments, &result.shading));
}

} // namespace origamic
