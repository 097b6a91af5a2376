#pragma once
// The layout view: the sheet as it will be printed — layers shaded by depth, connections tinted by
// their score, cuts solid black, mountain folds red dash-dot, valley folds blue dashed (the SVG
// export's styles) — with unstable layers hatched red and explained in their tooltips, and what
// holds each layer (CardResult::holds) marked: shelves, their shoulders, ground and support strips.

#include "locale/Lengths.h"
#include "pipeline/Pipeline.h"
#include "views/CardPictures.h"

#include <QColor>
#include <QGraphicsView>
#include <QPointF>
#include <QPainterPath>
#include <QString>

#include <map>
#include <memory>
#include <vector>

class QFrame;
class QGraphicsScene;
class QGraphicsPathItem;
class QToolButton;

namespace origamic::ui {

class LayoutView : public QGraphicsView {
    Q_OBJECT

public:
    explicit LayoutView(QWidget* parent = nullptr);

    /// Shows the final layout and stability of `card`; fits the sheet into the view.
    void setCard(const CardResult& card);
    /// The same from its picture made beforehand (layoutPictureOf(card), on any thread): swaps it in
    /// and adds the tooltips; null makes it here.
    void setCard(const CardResult& card, std::shared_ptr<const LayoutPicture> picture);
    /// Lengths in the tooltips, mm or inches; takes effect at the next setCard.
    void setLengthUnit(LengthUnit unit) { unit_ = unit; }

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

    /// What a hold mark shows of CardResult::holds.
    enum class MarkKind {
        None,
        Shelf,         ///< A lower layer's top connection, where the layer it holds stands on it.
        Shoulder,      ///< The same connection beside the held layer, folding into the backdrop or a deeper layer.
        GroundStrip,   ///< A strip of the layer's own down to the ground through empty front view.
        SupportStrip,  ///< A strip down to the ground in front of a deeper layer, hiding part of it.
    };
    struct HoldMark {
        MarkKind kind = MarkKind::None;
        int heldLayer = 0;       ///< The layer it holds: a click on the mark selects it.
        int shelfOf = 0;         ///< Shelf, Shoulder: the lower layer whose top connection it is.
        std::vector<int> into;   ///< Shoulder: what it folds into beside the held layer (0 = the backdrop).
        std::vector<int> hides;  ///< SupportStrip: the deeper layers whose front view it covers.
        double hiddenMm2 = 0;    ///< SupportStrip: the front-view area it hides (LayerHold::hiddenMm2).
        QPainterPath region;     ///< Its outline in scene coordinates.
    };
    /// The marks of the card shown, made with its picture.
    const std::vector<HoldMark>& holdMarks() const { return marks_; }
    /// The mark at a sheet point (kind None off every mark).
    HoldMark markAt(double xMm, double vMm) const;
    static QString markName(MarkKind kind);
    static QColor markColour(MarkKind kind);
    /// The legend's lines, in order (what each mark and line of the view means).
    QStringList legendEntries() const;
    /// The legend box in the view's corner, shown or hidden by its toggle button.
    QFrame* legend() const { return legend_; }
    QToolButton* legendButton() const { return legendButton_; }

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
    /// The picture's hold marks as items, their tooltips ending in the tip of the patch under them.
    void addHoldMarks(const std::vector<QString>& patchTips);
    void buildLegend();
    void placeLegend();
    /// Index into marks_ of the mark under a scene point, −1 for none.
    int markIndexAt(QPointF scenePos) const;

    QGraphicsScene* scene_;
    LengthUnit unit_ = LengthUnit::Millimetres;
    QToolButton* legendButton_ = nullptr;
    QFrame* legend_ = nullptr;
    bool legendChosen_ = false;  ///< The user toggled the legend: it stays as they left it.
    bool legendFolding_ = false; ///< placeLegend itself is toggling it.
    std::vector<HoldMark> marks_;
    QRectF sheetRect_;
    QRectF cardRect_;  ///< Scene box of the layers and connections: what the legend must not cover.
    bool userZoomed_ = false;  ///< Once the user zooms, resizing keeps their view.
    std::shared_ptr<const LayoutPicture> picture_;  ///< The card's shapes shown (never null).
    QGraphicsPathItem* selection_ = nullptr;
    int selectedLayer_ = 0;
    QPointF pressPos_;
};

} // namespace origamic::ui
