// Shading and depth images of the front view (thesis §4.1, eqs. 4.1 and 4.2) and the whole stage.

#include "shape/Shape.h"
#include "common/Memory.h"
#include "shape/ShapeDetail.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>

namespace origamic {

void ShapeParams::validate() const
{
    const auto finite = [](double v) { return std::isfinite(v); };
    if (!finite(k) || k < 0 || k > 1) throw ParameterError("--k", "must be in [0, 1]");
    if (!finite(alpha)) throw ParameterError("--alpha", "must be a finite number");
    if (!finite(beta) || beta <= 0) throw ParameterError("--beta", "must be a finite number greater than 0");
    if (!finite(cannyHigh) || cannyHigh < 0 || cannyHigh > 1)
        throw ParameterError("--canny-high", "must be in [0, 1]");
    if (!finite(cannyLow) || cannyLow < 0 || cannyLow > cannyHigh)
        throw ParameterError("--canny-low", "must be in [0, --canny-high]");
    if (erodePx < 0 || erodePx > 100) throw ParameterError("--erode", "must be in [0, 100] pixels");
    if (!finite(depthBandMm) || depthBandMm < 0 || depthBandMm > 1000)
        throw ParameterError("--depth-band", "must be 0 (off) or a depth in (0, 1000] mm");
    if (!finite(light.x) || !finite(light.y) || !finite(light.z) || length(light) == 0)
        throw ParameterError("--light", "must be a finite, non-zero direction");
}

Mask bilevelShading(const ProjectionMaps& maps, const Vec3& light, double k)
{
    const Vec3 l = normalized(light);
    Mask out(maps.coverage.width, maps.coverage.height, 0);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        if (!maps.coverage.pixels[i]) continue;
        const auto& n = maps.normals.pixels[i];
        out.pixels[i] = n[0] * l.x + n[1] * l.y + n[2] * l.z >= k;  // Eq. 4.1: C_s = [n . l >= k].
    }
    return out;
}

FloatMap depthMap(const ProjectionMaps& maps)
{
    FloatMap out(maps.coverage.width, maps.coverage.height, 0.0f);
    const double range = double(maps.nearestMm) - double(maps.farthestMm);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        if (!maps.coverage.pixels[i]) continue;
        // Near is bright: 1 at the largest z, 0 at the smallest; a flat scene is all nearest.
        out.pixels[i] = range > 0
                            ? static_cast<float>(std::clamp((maps.distanceMm.pixels[i] - maps.farthestMm) / range, 0.0, 1.0))
                            : 1.0f;
    }
    return out;
}

FloatMap remapDepth(const FloatMap& depth, const Mask& coverage, double alpha, double beta)
{
    FloatMap out(depth.width, depth.height, 0.0f);
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        if (coverage.pixels[i])
            out.pixels[i] = static_cast<float>(std::clamp(beta * (alpha - depth.pixels[i]), 0.0, 1.0));  // Eq. 4.2.
    return out;
}

namespace {

struct Box {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
};

template <typename T>
Raster<T> cropRaster(const Raster<T>& full, const Box& b)
{
    Raster<T> out(b.width(), b.height());
    for (int y = 0; y < b.height(); ++y)
        std::copy_n(full.data() + full.index(b.x0, b.y0 + y), b.width(), out.data() + out.index(0, y));
    return out;
}

template <typename T>
Raster<T> pasteRaster(const Raster<T>& part, const Box& b, int width, int height)
{
    Raster<T> out(width, height, T{});
    for (int y = 0; y < b.height(); ++y)
        std::copy_n(part.data() + part.index(0, y), b.width(), out.data() + out.index(b.x0, b.y0 + y));
    return out;
}

/// The steps on a view whose pixels are all there is.
ShapeResult runSteps(const ProjectionMaps& maps, const ShapeParams& params, const std::vector<MergeGroup>& merges)
{
    ShapeResult r;
    Stopwatch watch;
    r.shading = bilevelShading(maps, params.light, params.k);
    watch.lap(r.times, "shading");
    r.depth = depthMap(maps);
    r.depthBandMm = params.depthBandMm;
    r.nearestMm = maps.nearestMm;
    r.farthestMm = maps.farthestMm;
    r.remappedDepth = remapDepth(r.depth, maps.coverage, params.alpha, params.beta);
    watch.lap(r.times, "depth");
    // Both edge maps share one nearest-silhouette fill of the background.
    const detail::SilhouetteFill fill = detail::makeSilhouetteFill(maps.coverage);
    FloatMap shadingImage(r.shading.width, r.shading.height, 0.0f);
    for (std::size_t i = 0; i < r.shading.pixels.size(); ++i) shadingImage.pixels[i] = r.shading.pixels[i];
    r.shadingEdges = detail::detectEdges(shadingImage, maps.coverage, fill, params.cannyHigh, params.cannyLow);
    r.depthEdges = detail::detectEdges(r.remappedDepth, maps.coverage, fill, params.cannyHigh, params.cannyLow);
    watch.lap(r.times, "edges");
    r.pieceCount = splitPieces(maps.coverage, r.shadingEdges, r.depthEdges, r.pieces);
    watch.lap(r.times, "pieces");
    erodeAndGrow(r.pieces, maps.coverage, params.erodePx, r.grownSegments, &r.survivingPieceCount);
    watch.lap(r.times, "segments");
    if (params.depthBandMm > 0) {
        LabelMap banded;
        splitByDepthBands(r.grownSegments, maps.distanceMm, maps.farthestMm, params.depthBandMm, maps.card.pxPerMm, banded);
        erodeAndGrow(banded, maps.coverage, params.erodePx, r.unmergedSegments);
    } else {
        r.unmergedSegments = r.grownSegments;
    }
    watch.lap(r.times, "bands");
    applyMerges(r.unmergedSegments, merges, maps.card, r.segments, r.mergeNotes);
    watch.lap(r.times, "merge");
    r.segmentInfo = describeSegments(r.segments, r.remappedDepth, maps.card);
    watch.lap(r.times, "depths");
    return r;
}

} // namespace

ShapeResult runShapeStage(const ProjectionMaps& maps, const ShapeParams& params, const std::vector<MergeGroup>& merges)
{
    params.validate();
    retainLargeAllocations();
    const int W = maps.coverage.width, H = maps.coverage.height;
    Box b{W, H, 0, 0};
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (maps.coverage.at(x, y)) {
                b.x0 = std::min(b.x0, x);
                b.y0 = std::min(b.y0, y);
                b.x1 = std::max(b.x1, x + 1);
                b.y1 = std::max(b.y1, y + 1);
            }
    // Every step is local and the background stays background, so the silhouette's box plus a
    // margin wider than the Canny window and the 2 mm merge snap gives the same result for less.
    const int margin = std::max(8, static_cast<int>(std::ceil(2.5 * maps.card.pxPerMm)));
    b = {std::max(0, b.x0 - margin), std::max(0, b.y0 - margin), std::min(W, b.x1 + margin), std::min(H, b.y1 + margin)};
    if (b.width() <= 0 || b.height() <= 0 || (b.width() == W && b.height() == H)) {
        ShapeResult r = runSteps(maps, params, merges);
        r.times.push_back({"paste", 0.0});  // nothing to paste back: the box is the whole view
        return r;
    }

    ProjectionMaps crop;
    crop.card = maps.card;
    // A card whose front view starts at the box: pixelToCard/cardToPixel then agree with the full view.
    crop.card.widthMm = maps.card.widthMm - 2.0 * b.x0 / maps.card.pxPerMm;
    crop.card.heightMm = maps.card.heightMm - 2.0 * b.y0 / maps.card.pxPerMm;
    crop.coverage = cropRaster(maps.coverage, b);
    crop.distanceMm = cropRaster(maps.distanceMm, b);
    crop.normals = cropRaster(maps.normals, b);
    crop.modelIndex = cropRaster(maps.modelIndex, b);
    crop.nearestMm = maps.nearestMm;
    crop.farthestMm = maps.farthestMm;
    ShapeResult r = runSteps(crop, params, merges);

    Stopwatch watch;
    r.shading = pasteRaster(r.shading, b, W, H);
    r.depth = pasteRaster(r.depth, b, W, H);
    r.remappedDepth = pasteRaster(r.remappedDepth, b, W, H);
    r.shadingEdges = pasteRaster(r.shadingEdges, b, W, H);
    r.depthEdges = pasteRaster(r.depthEdges, b, W, H);
    r.pieces = pasteRaster(r.pieces, b, W, H);
    r.grownSegments = pasteRaster(r.grownSegments, b, W, H);
    r.unmergedSegments = pasteRaster(r.unmergedSegments, b, W, H);
    r.segments = pasteRaster(r.segments, b, W, H);
    for (Segment& s : r.segmentInfo) {  // bounding boxes back in full-view pixels
        s.bboxX0 += b.x0;
        s.bboxX1 += b.x0;
        s.bboxY0 += b.y0;
        s.bboxY1 += b.y0;
    }
    watch.lap(r.times, "paste");
    return r;
}

std::array<std::uint8_t, 3> labelColour(int label)
{
    if (label <= 0) return {0, 0, 0};
    // Golden-ratio hue steps keep consecutive labels far apart on the colour wheel.
    const double h = std::fmod(0.13 + label * 0.6180339887498949, 1.0) * 6.0;
    const double s = label % 2 ? 0.65 : 0.85, v = label % 3 ? 0.95 : 0.8;
    const int sector = static_cast<int>(h) % 6;
    const double f = h - std::floor(h);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r = v, g = t, b = p;
    switch (sector) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
    }
    const auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255)); };
    return {byte(r), byte(g), byte(b)};
}

} // namespace origamic
