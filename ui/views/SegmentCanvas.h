#pragma once
// The segment canvas: the shape stage's segments in their label colours over the bi-level shading.
// Hover tells a segment's depth and size, click / shift-click select neighbouring segments, and
// M (or mergeSelected()) asks for them to be merged — by card points, so the merge survives reruns.

#include "common/Card.h"
#include "common/Geometry.h"
#include "locale/Lengths.h"
#include "shape/Shape.h"
#include "views/CardPictures.h"

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QSet>
#include <QString>
#include <QWidget>

#include <memory>

namespace origamic::ui {

class SegmentCanvas : public QWidget {
    Q_OBJECT

public:
    explicit SegmentCanvas(QWidget* parent = nullptr);

    /// Shows a new shape result; clears the selection and fits the picture into the widget.
    void setResult(const ShapeResult& result, const CardSpec& card);
    /// The same from its picture made beforehand (segmentPictureOf, on any thread): only swaps it in.
    void setPicture(std::shared_ptr<const SegmentPicture> picture);
    /// Areas in the hover text, mm² or in².
    void setLengthUnit(LengthUnit unit) { unit_ = unit; }

    /// The colour a segment pixel is painted with (lit or dark shading), for tests and legends.
    static QColor segmentColour(int label, bool lit);
    static QColor backgroundColour() { return {246, 246, 246}; }

    /// Where card point `cardMm` (x, y mm) appears in widget coordinates.
    QPoint widgetPointOf(Vec2 cardMm) const;
    /// The segment label under a widget point; 0 for the background or outside the picture.
    int labelAt(QPointF widgetPos) const;

    QList<int> selectedLabels() const;
    QString hoverText() const { return hoverText_; }
    double zoom() const { return zoom_; }

public slots:
    /// Emits mergeRequested with the anchors of the selected segments (at least two), then clears.
    void mergeSelected();
    void clearSelection();
    /// Selects exactly these segment labels (e.g. a layer's segments); emits selectionChanged.
    void selectSegments(const QList<int>& labels);
    /// Fits the whole front view into the widget.
    void fit();

signals:
    void mergeRequested(const origamic::MergeGroup& group);
    void selectionChanged();
    /// Status-bar text: what the mouse is over, or why a click did nothing.
    void statusMessage(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    LengthUnit unit_ = LengthUnit::Millimetres;
    QPointF toPixel(QPointF widgetPos) const;
    bool adjacentToSelection(int label) const;
    void rebuildSelectionOverlay();
    void updateHover(QPointF widgetPos, QPoint globalPos);

    /// The segments, their table, the card and the image drawn (never null).
    std::shared_ptr<const SegmentPicture> picture_;
    QImage overlay_;  ///< Selection outline, the picture's size; null while nothing is selected.
    QSet<int> selected_;
    QString hoverText_;
    int hoverLabel_ = -1;
    double zoom_ = 1;    ///< Widget pixels per front-view pixel.
    QPointF offset_;     ///< Widget position of the picture's top-left corner.
    bool panning_ = false;
    QPointF panStart_;
};

} // namespace origamic::ui
