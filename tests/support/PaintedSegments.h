#pragma once
// Hand-built shape-stage results: rectangles of segment labels painted into the front view, each
// with a chosen eq. 4.3 mean depth. No OpenCV, so layer and stability tests know every pixel.

#include "common/Card.h"
#include "shape/Shape.h"

#include <algorithm>
#include <cassert>
#include <vector>

namespace origamic::test {

/// Paints segments into a card's front view. Pixel rows count from the top; the last row stands
/// on the ground (y = 0).
class SegmentPainter {
public:
    explicit SegmentPainter(const CardSpec& card)
        : card_(card), labels_(card.viewWidthPx(), card.viewHeightPx(), 0)
    {
    }

    int width() const { return labels_.width; }
    int height() const { return labels_.height; }

    /// A new segment over columns [x0, x1) and rows [y0, y1) (overwriting), mean depth `depth`.
    int add(int x0, int y0, int x1, int y1, double depth)
    {
        depths_.push_back(depth);
        const int label = static_cast<int>(depths_.size());
        paint(label, x0, y0, x1, y1);
        return label;
    }

    /// More pixels for an existing segment (or 0 to clear them).
    void paint(int label, int x0, int y0, int x1, int y1)
    {
        assert(label >= 0 && label <= static_cast<int>(depths_.size()));
        for (int y = std::max(0, y0); y < std::min(y1, labels_.height); ++y)
            for (int x = std::max(0, x0); x < std::min(x1, labels_.width); ++x) labels_.at(x, y) = label;
    }

    /// Card point (mm) of the centre of pixel (col, row).
    Vec2 point(int col, int row) const { return card_.pixelToCard(col, row); }

    /// The ShapeResult: `segments` as painted (labels that lost every pixel keep an empty entry),
    /// segmentInfo with pixel counts, bounding boxes, the chosen depths and a pixel of each as anchor.
    ShapeResult result() const
    {
        ShapeResult r;
        r.segments = labels_;
        r.segmentInfo.resize(depths_.size());
        for (std::size_t i = 0; i < depths_.size(); ++i) {
            Segment& s = r.segmentInfo[i];
            s.label = static_cast<int>(i) + 1;
            s.meanDepth = depths_[i];
            s.bboxX0 = labels_.width;
            s.bboxY0 = labels_.height;
            s.bboxX1 = s.bboxY1 = -1;
        }
        for (int y = 0; y < labels_.height; ++y)
            for (int x = 0; x < labels_.width; ++x) {
                const int l = labels_.at(x, y);
                if (l == 0) continue;
                Segment& s = r.segmentInfo[static_cast<std::size_t>(l - 1)];
                if (s.pixelCount++ == 0) s.anchorMm = card_.pixelToCard(x, y);
                s.bboxX0 = std::min(s.bboxX0, x);
                s.bboxY0 = std::min(s.bboxY0, y);
                s.bboxX1 = std::max(s.bboxX1, x);
                s.bboxY1 = std::max(s.bboxY1, y);
            }
        return r;
    }

private:
    CardSpec card_;
    LabelMap labels_;
    std::vector<double> depths_;
};

} // namespace origamic::test
