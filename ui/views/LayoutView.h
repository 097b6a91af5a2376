#pragma once
// The layout view: the sheet as it will be printed — layers shaded by depth, connections tinted by
// their score, cuts solid black, mountain folds red dash-dot, valley folds blue dashed (the SVG
// export's styles) — with unstable layers hatched red and explained in their tooltips.

#include "pipeline/Pipeline.h"

#include <QColor>
#include <QGraphicsView>
#include <QPointF>
#include <QPainterPath>
#include <QString>

#include <map>

class QGraphicsScene;
class QGraphicsPathItem;

namespace origamic::ui {

class LayoutView : public QGraphicsView {
    Q_OBJECT

public:
    explicit LayoutView(QWidget* parent = nullptr);

    /// Shows the final layout and stability of `card`; fits the sheet into the view.
    void setCard(const CardResult& card);

    static QColor mountainColour();
    static QColor valleyColour();
    static QColor unstableColour();
    static QColor selectionColour() { return {255, 0, 200}; }
    /// The selected layer (final layer id), 0 for none.
    int selectedLayer() const { return selectedLayer_; }
    /// The layer whose patches cover a scene point, 0 for none.
    int layerAt(QPointF scenePos) const;
    /// Ramp for connection scores: t = 0 the weakest connection of the card, 1 the strongest.
    static QColor scoreColour(double t);

    /// Scene position of sheet point (x mm right of centre, v mm up from the central fold).
    static QPointF scenePointOf(double xMm, double vMm) { return {xMm, -vMm}; }
    /// The tooltip of the topmost item with one at a sheet point (empty if none), for tests.
    QString toolTipAt(double xMm, double vMm) const;

public slots:
    void fitToSheet();
    /// Outlines a layer's patches (0 or an unknown id clears); does not emit layerSelected.
    void selectLayer(int layer);

signals:
    /// The user clicked a layer (0: clicked off every layer).
    void layerSelected(int layer);

protected:
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    QGraphicsScene* scene_;
    QRectF sheetRect_;
    bool userZoomed_ = false;  ///< Once the user zooms, resizing keeps their view.
    std::map<int, QPainterPath> layerShapes_;  ///< Scene outline of each layer's patches.
    QGraphicsPathItem* selection_ = nullptr;
    int selectedLayer_ = 0;
    QPointF pressPos_;
};

} // namespace origamic::ui
