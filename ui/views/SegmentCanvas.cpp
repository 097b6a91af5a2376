#include "views/SegmentCanvas.h"

#include "locale/Lengths.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace origamic::ui {

namespace {

constexpr double kMinZoomShare = 0.25;  // relative to the fitted zoom: never lose the picture
constexpr double kMaxZoom = 64;         // widget pixels per front-view pixel

QColor mix(const QColor& a, const QColor& b, double t)
{
    auto lerp = [t](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * t)); };
    return {lerp(a.red(), b.red()), lerp(a.green(), b.green()), lerp(a.blue(), b.blue())};
}

} // namespace

SegmentCanvas::SegmentCanvas(QWidget* parent) : QWidget(parent), picture_(std::make_shared<const SegmentPicture>())
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
    setToolTip(tr("Click a segment to select it, shift-click a neighbour to add it, M merges, Esc clears."));
}

QColor SegmentCanvas::segmentColour(int label, bool lit)
{
    const auto c = labelColour(label);
    const QColor base(c[0], c[1], c[2]);
    // The segment colour dominates; the shading shows through as a lighter or darker tone.
    return lit ? mix(base, QColor(255, 255, 255), 0.25) : mix(base, QColor(40, 40, 40), 0.45);
}

struct SegmentPicture {
    LabelMap segments;
    std::vector<Segment> segmentInfo;
    CardSpec card;
    QImage image;  ///< One image pixel per front-view pixel, segments over shading.
    std::set<std::pair<int, int>> neighbours;  ///< Label pairs (smaller first) that share an edge.
};

std::shared_ptr<const SegmentPicture> segmentPictureOf(const ShapeResult& result, const CardSpec& card)
{
    // Only what the canvas draws and picks from: the shape stage's other maps are many times its size.
    auto out = std::make_shared<SegmentPicture>();
    out->segments = result.segments;
    out->segmentInfo = result.segmentInfo;
    out->card = card;

    const LabelMap& seg = out->segments;
    int labels = static_cast<int>(out->segmentInfo.size());
    for (std::int32_t l : seg.pixels) labels = std::max(labels, static_cast<int>(l));
    std::vector<QRgb> lit(static_cast<std::size_t>(labels) + 1), dark(lit.size());  // one colour mix per segment, not per pixel
    for (int l = 1; l <= labels; ++l) {
        lit[static_cast<std::size_t>(l)] = SegmentCanvas::segmentColour(l, true).rgb();
        dark[static_cast<std::size_t>(l)] = SegmentCanvas::segmentColour(l, false).rgb();
    }
    QImage& picture = out->image;
    picture = QImage(seg.width, seg.height, QImage::Format_RGB32);
    const QRgb background = SegmentCanvas::backgroundColour().rgb();
    const bool haveShading = result.shading.width == seg.width && result.shading.height == seg.height;
    std::pair<int, int> lastPair{0, 0};
    const auto touch = [&](int a, int b) {
        const std::pair<int, int> pair = a < b ? std::pair{a, b} : std::pair{b, a};
        if (pair == lastPair) return;  // a border runs on: the same pair again and again
        lastPair = pair;
        out->neighbours.insert(pair);
    };
    for (int y = 0; y < seg.height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(picture.scanLine(y));
        const std::int32_t* labelRow = &seg.pixels[seg.index(0, y)];
        const std::int32_t* below = y + 1 < seg.height ? &seg.pixels[seg.index(0, y + 1)] : nullptr;
        const std::uint8_t* shadeRow = haveShading ? &result.shading.pixels[result.shading.index(0, y)] : nullptr;
        for (int x = 0; x < seg.width; ++x) {
            const int l = labelRow[x];
            if (l <= 0) {
                row[x] = background;
                continue;
            }
            row[x] = (!shadeRow || shadeRow[x]) ? lit[static_cast<std::size_t>(l)] : dark[static_cast<std::size_t>(l)];
            // Neighbours by 4-adjacency: only segments that share an edge can merge into one piece.
            if (x + 1 < seg.width && labelRow[x + 1] > 0 && labelRow[x + 1] != l) touch(l, labelRow[x + 1]);
            if (below && below[x] > 0 && below[x] != l) touch(l, below[x]);
        }
    }
    return out;
}

void SegmentCanvas::setResult(const ShapeResult& result, const CardSpec& card)
{
    setPicture(segmentPictureOf(result, card));
}

void SegmentCanvas::setPicture(std::shared_ptr<const SegmentPicture> picture)
{
    picture_ = picture ? std::move(picture) : std::make_shared<const SegmentPicture>();
    selected_.clear();
    hoverLabel_ = -1;
    hoverText_.clear();
    rebuildSelectionOverlay();
    fit();
    emit selectionChanged();
}

void SegmentCanvas::fit()
{
    const QImage& picture = picture_->image;
    if (picture.isNull() || picture.width() == 0 || picture.height() == 0) return;
    zoom_ = std::min(double(width()) / picture.width(), double(height()) / picture.height());
    offset_ = QPointF((width() - zoom_ * picture.width()) / 2, (height() - zoom_ * picture.height()) / 2);
    update();
}

QPointF SegmentCanvas::toPixel(QPointF widgetPos) const
{
    return (widgetPos - offset_) / zoom_;
}

QPoint SegmentCanvas::widgetPointOf(Vec2 cardMm) const
{
    // cardToPixel gives the pixel centre as (col, row); the picture's pixel col spans [col, col + 1).
    const Vec2 px = picture_->card.cardToPixel(cardMm.x, cardMm.y);
    const QPointF w = offset_ + QPointF(px.x + 0.5, px.y + 0.5) * zoom_;
    return QPoint(static_cast<int>(std::floor(w.x())), static_cast<int>(std::floor(w.y())));
}

int SegmentCanvas::labelAt(QPointF widgetPos) const
{
    const QPointF p = toPixel(widgetPos);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    const LabelMap& seg = picture_->segments;
    return seg.contains(x, y) ? seg.at(x, y) : 0;
}

QList<int> SegmentCanvas::selectedLabels() const
{
    QList<int> out(selected_.begin(), selected_.end());
    std::sort(out.begin(), out.end());
    return out;
}

bool SegmentCanvas::adjacentToSelection(int label) const
{
    return std::any_of(selected_.begin(), selected_.end(),
                       [&](int s) { return picture_->neighbours.count(std::minmax(s, label)) > 0; });
}

void SegmentCanvas::rebuildSelectionOverlay()
{
    const LabelMap& seg = picture_->segments;
    if (selected_.isEmpty()) {  // never drawn so: a full-size image is not filled for nothing at every rerun
        overlay_ = QImage();
        return;
    }
    overlay_ = QImage(seg.width, seg.height, QImage::Format_ARGB32_Premultiplied);
    overlay_.fill(Qt::transparent);
    const QRgb border = qRgba(20, 20, 20, 255), tint = qPremultiply(qRgba(255, 255, 255, 110));
    constexpr int kRimPx = 2;
    for (int y = 0; y < seg.height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(overlay_.scanLine(y));
        for (int x = 0; x < seg.width; ++x) {
            const int l = seg.at(x, y);
            if (l <= 0 || !selected_.contains(l)) continue;
            bool rim = false;
            for (int d = -kRimPx; !rim && d <= kRimPx; ++d) {
                auto other = [&](int cx, int cy) { return !seg.contains(cx, cy) || seg.at(cx, cy) != l; };
                rim = other(x + d, y) || other(x, y + d);
            }
            // A dark rim a few pixels wide reads at the fitted zoom; the pale tint marks the inside.
            row[x] = rim ? border : tint;
        }
    }
}

void SegmentCanvas::mergeSelected()
{
    if (selected_.size() < 2) {
        emit statusMessage(tr("Select at least two neighbouring segments to merge."));
        return;
    }
    MergeGroup group;
    for (int l : selectedLabels()) {
        const auto i = static_cast<std::size_t>(l - 1);
        if (i < picture_->segmentInfo.size()) group.push_back(picture_->segmentInfo[i].anchorMm);
    }
    clearSelection();
    emit mergeRequested(group);
}

void SegmentCanvas::selectSegments(const QList<int>& labels)
{
    QSet<int> wanted;
    for (int label : labels)
        if (label > 0 && label <= static_cast<int>(picture_->segmentInfo.size())) wanted.insert(label);
    if (wanted == selected_) return;
    selected_ = wanted;
    rebuildSelectionOverlay();
    update();
    emit selectionChanged();
}

void SegmentCanvas::clearSelection()
{
    if (selected_.isEmpty()) return;
    selected_.clear();
    rebuildSelectionOverlay();
    update();
    emit selectionChanged();
}

void SegmentCanvas::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QImage& picture = picture_->image;
    if (picture.isNull()) {
        p.drawText(rect(), Qt::AlignCenter, tr("No segments yet: generate a card first."));
        return;
    }
    // Nearest-neighbour scaling: segment borders stay crisp and colours exact when zoomed in.
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    const QRectF target(offset_, QSizeF(picture.width() * zoom_, picture.height() * zoom_));
    p.drawImage(target, picture);
    if (!selected_.isEmpty()) p.drawImage(target, overlay_);
}

void SegmentCanvas::resizeEvent(QResizeEvent*)
{
    fit();
}

void SegmentCanvas::wheelEvent(QWheelEvent* event)
{
    const QImage& picture = picture_->image;
    if (picture.isNull()) return;
    const double fitted = std::min(double(width()) / picture.width(), double(height()) / picture.height());
    const double factor = std::pow(1.0015, event->angleDelta().y());
    const double z = std::clamp(zoom_ * factor, fitted * kMinZoomShare, kMaxZoom);
    // Zoom about the cursor: the picture point under it stays put.
    const QPointF at = event->position(), pixel = toPixel(at);
    zoom_ = z;
    offset_ = at - pixel * zoom_;
    update();
    event->accept();
}

void SegmentCanvas::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
        panning_ = true;
        panStart_ = event->position();
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    setFocus(Qt::MouseFocusReason);
    const int l = labelAt(event->position());
    if (!(event->modifiers() & Qt::ShiftModifier)) {
        selected_.clear();
        if (l > 0) selected_.insert(l);
    } else if (l > 0) {
        if (selected_.contains(l))
            selected_.remove(l);  // shift-click again takes a segment back out
        else if (selected_.isEmpty() || adjacentToSelection(l))
            selected_.insert(l);
        else
            emit statusMessage(tr("Segment %1 does not touch the selection; only neighbours can be merged.").arg(l));
    }
    rebuildSelectionOverlay();
    update();
    emit selectionChanged();
}

void SegmentCanvas::mouseMoveEvent(QMouseEvent* event)
{
    if (panning_) {
        offset_ += event->position() - panStart_;
        panStart_ = event->position();
        update();
        return;
    }
    updateHover(event->position(), event->globalPosition().toPoint());
}

void SegmentCanvas::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) panning_ = false;
}

void SegmentCanvas::updateHover(QPointF widgetPos, QPoint globalPos)
{
    const int l = labelAt(widgetPos);
    if (l == hoverLabel_) return;
    hoverLabel_ = l;
    const auto i = static_cast<std::size_t>(l - 1);
    if (l <= 0 || i >= picture_->segmentInfo.size()) {
        hoverText_.clear();
        QToolTip::hideText();
    } else {
        const Segment& s = picture_->segmentInfo[i];
        const CardSpec& card = picture_->card;
        const double mm2 = s.pixelCount / (card.pxPerMm * card.pxPerMm);
        hoverText_ = tr("Segment %1: depth %2, %3 px (%4)")
                         .arg(l)
                         .arg(s.meanDepth, 0, 'f', 3)
                         .arg(s.pixelCount)
                         .arg(areaText(mm2, unit_, 1));
        QToolTip::showText(globalPos, hoverText_, this);
    }
    emit statusMessage(hoverText_);
}

void SegmentCanvas::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_M: mergeSelected(); break;
    case Qt::Key_Escape: clearSelection(); break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void SegmentCanvas::leaveEvent(QEvent*)
{
    hoverLabel_ = -1;
    hoverText_.clear();
    emit statusMessage(QString());
}

} // namespace origamic::ui
