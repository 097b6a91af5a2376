#include "views/LayoutView.h"

#include "output/CardOutline.h"
#include "output/ExportCommon.h"

#include <QBrush>
#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QMouseEvent>
#include <QGraphicsScene>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QPen>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace origamic::ui {

namespace {

namespace ex = exportdetail;

QColor toQColor(const ex::Rgb& c)
{
    return QColor::fromRgbF(float(c.r), float(c.g), float(c.b));
}

// Screen lines keep a constant on-screen width (cosmetic pens); dashes are in pen widths, so the
// SVG's mm pattern is scaled to read the same at the default width.
constexpr double kLinePx = 2.0;
constexpr double kDashScale = 2.0;

QPen linePen(const QColor& colour, const std::vector<double>& dashMm)
{
    QPen pen(colour, kLinePx);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::FlatCap);
    if (!dashMm.empty()) {
        QList<qreal> pattern;
        for (double d : dashMm) pattern << d * kDashScale;
        pen.setDashPattern(pattern);
    }
    return pen;
}

// Hit area of a drawn line in mm: the cosmetic pen's width in scene units would swallow whole patches.
constexpr double kLineHitMm = 0.6;

// A line or curve whose shape is its thin stroke only, so hovering shows the patch underneath.
class StrokeItem : public QGraphicsPathItem {
public:
    using QGraphicsPathItem::QGraphicsPathItem;
    QPainterPath shape() const override
    {
        QPainterPathStroker stroker;
        stroker.setWidth(kLineHitMm);
        return stroker.createStroke(path());
    }
};

StrokeItem* addStroke(QGraphicsScene* scene, const QPainterPath& path, const QPen& pen, double z, const QString& tip)
{
    auto* item = new StrokeItem(path);
    item->setPen(pen);
    item->setZValue(z);
    item->setToolTip(tip);
    scene->addItem(item);
    return item;
}

QPointF toScene(SheetPoint p)
{
    return LayoutView::scenePointOf(p.x, p.v);
}

QString ruleName(PaperRule rule)
{
    switch (rule) {
    case PaperRule::GroundAndBackdrop: return LayoutView::tr("rule 1 (ground and backdrop)");
    case PaperRule::GroundOrBackdropAndStable: return LayoutView::tr("rule 2 (ground or backdrop, and a stable layer)");
    case PaperRule::TwoStableLayers: return LayoutView::tr("rule 3 (two stable layers)");
    case PaperRule::None: break;
    }
    return LayoutView::tr("none of the three rules");
}

} // namespace

LayoutView::LayoutView(QWidget* parent) : QGraphicsView(parent), scene_(new QGraphicsScene(this))
{
    setScene(scene_);
    setRenderHint(QPainter::Antialiasing, true);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setBackgroundBrush(QColor(200, 200, 200));
    setMinimumSize(200, 200);
    // Panning is by dragging; scroll bars would only crowd the sheet.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

QColor LayoutView::mountainColour() { return toQColor(ex::kMountainColour); }
QColor LayoutView::valleyColour() { return toQColor(ex::kValleyColour); }
QColor LayoutView::unstableColour() { return {230, 30, 30}; }

QColor LayoutView::scoreColour(double t)
{
    // Orange (weak) through yellow to green (strong): avoids the fold reds and blues.
    t = std::clamp(t, 0.0, 1.0);
    const double hue = 30 + 90 * t;
    return QColor::fromHsvF(float(hue / 360.0), 0.75f, 0.95f);
}

void LayoutView::setCard(const CardResult& card)
{
    scene_->clear();
    userZoomed_ = false;
    const SheetLayout& layout = card.layout;
    const double W = layout.card.widthMm, H = layout.card.heightMm, p = layout.card.pxPerMm;
    sheetRect_ = QRectF(-W / 2, -H / 2, W, H);

    auto* paper = scene_->addRect(sheetRect_, QPen(Qt::NoPen), QBrush(Qt::white));
    paper->setZValue(0);

    // Patch shapes from the sheet raster, pixel rectangles merged per patch.
    std::vector<QPainterPath> shapes(layout.patches.size());
    for (const ex::PixelRect& r : ex::patchRects(layout.sheet)) {
        const auto i = static_cast<std::size_t>(r.patch);
        if (r.patch < 0 || i >= shapes.size()) continue;
        shapes[i].addRect(QRectF(r.c0 / p - W / 2, r.r0 / p - H / 2, (r.c1 - r.c0) / p, (r.r1 - r.r0) / p));
    }

    double sMin = 0, sMax = 0;
    bool anyScore = false;
    for (const Connection& c : layout.connections) {
        sMin = anyScore ? std::min(sMin, c.score) : c.score;
        sMax = anyScore ? std::max(sMax, c.score) : c.score;
        anyScore = true;
    }

    std::map<int, const LayerStability*> stabilityOf;
    for (const LayerStability& s : card.stability.layers) stabilityOf[s.layer] = &s;

    const auto shades = ex::patchShades(layout);
    std::map<int, QPainterPath>& layerShapes = layerShapes_;
    layerShapes.clear();
    selection_ = nullptr;
    for (const Patch& patch : layout.patches) {
        const auto i = static_cast<std::size_t>(patch.id);
        if (i >= shapes.size() || shapes[i].isEmpty()) continue;
        QColor fill = i < shades.size() && shades[i] ? toQColor(*shades[i]) : QColor(Qt::white);
        QString tip;
        if (patch.kind == PatchKind::Layer) {
            layerShapes[patch.layer].addPath(shapes[i]);
            tip = tr("Layer %1, %2 mm in front of the backdrop").arg(patch.layer).arg(patch.distanceMm, 0, 'f', 1);
        } else if (patch.kind == PatchKind::Connection && patch.connection >= 0 &&
                   static_cast<std::size_t>(patch.connection) < layout.connections.size()) {
            const Connection& c = layout.connections[static_cast<std::size_t>(patch.connection)];
            const double t = sMax > sMin ? (c.score - sMin) / (sMax - sMin) : 1.0;
            // A pale tint of the score colour: connections stay lighter than the layers they carry.
            const QColor ramp = scoreColour(t);
            fill = QColor::fromRgbF(0.45f * ramp.redF() + 0.55f, 0.45f * ramp.greenF() + 0.55f,
                                    0.45f * ramp.blueF() + 0.55f);
            const QString kind = c.kind == ConnectionKind::Horizontal ? tr("horizontal") : tr("vertical");
            tip = tr("score %1, width %2 mm, %3").arg(c.score, 0, 'f', 2).arg(c.widthMm, 0, 'f', 1).arg(kind);
            if (c.reinforcement) tip += tr(" (reinforcement)");
            tip += tr("\nconnects layer %1 to %2")
                       .arg(c.source)
                       .arg(c.target == 0 ? tr("the backdrop") : tr("layer %1").arg(c.target));
        } else if (patch.kind == PatchKind::Backdrop) {
            tip = tr("Backdrop");
        } else if (patch.kind == PatchKind::Ground) {
            tip = tr("Ground");
        }
        auto* item = scene_->addPath(shapes[i], QPen(Qt::NoPen), QBrush(fill));
        item->setZValue(1);
        item->setToolTip(tip);
    }

    // Unstable layers: a red hatch and outline on top, the stability verdict in the tooltip.
    for (const auto& [layer, path] : layerShapes) {
        const auto it = stabilityOf.find(layer);
        if (it == stabilityOf.end() || it->second->rigid) continue;
        const LayerStability& s = *it->second;
        QStringList moving;
        for (int m : s.movingPatches) moving << QString::number(m);
        QString tip = tr("Layer %1 is not rigid: %2").arg(layer).arg(QString::fromStdString(s.reason));
        tip += tr("\nPaper rules: %1").arg(s.paperStable ? ruleName(s.paperRule) : ruleName(PaperRule::None));
        tip += tr("\nMoving patches: %1").arg(moving.isEmpty() ? tr("none listed") : moving.join(QStringLiteral(", ")));
        QPen outline(unstableColour(), 2.0);
        outline.setCosmetic(true);
        QBrush hatch(unstableColour(), Qt::BDiagPattern);
        auto* item = scene_->addPath(path.simplified(), outline, hatch);
        item->setZValue(2);
        item->setToolTip(tip);
    }

    const std::shared_ptr<const CardOutline> fitted = card.outline ? card.outline : std::make_shared<const CardOutline>(outlineOf(layout));
    const CardOutline& outline = *fitted;
    QPainterPath cuts;
    for (const CutPath& c : outline.cuts) {
        if (c.segments.empty()) continue;
        cuts.moveTo(toScene(c.segments.front().p0));
        for (const CubicSegment& s : c.segments) cuts.cubicTo(toScene(s.c0), toScene(s.c1), toScene(s.p1));
        if (c.closed) cuts.closeSubpath();
    }
    addStroke(scene_, cuts, linePen(toQColor(ex::kCutColour), {}), 3, tr("Cut"));

    for (const FoldLine& f : outline.folds) {
        const bool mountain = f.kind == FoldKind::Mountain;
        const QPen pen = mountain ? linePen(mountainColour(), ex::kMountainDash) : linePen(valleyColour(), ex::kValleyDash);
        QPainterPath line(toScene(f.a));
        line.lineTo(toScene(f.b));
        addStroke(scene_, line, pen, 4,
                  (mountain ? tr("Mountain fold") : tr("Valley fold")) + tr(" at v = %1 mm").arg(f.a.v, 0, 'f', 1));
    }

    auto* border = scene_->addRect(sheetRect_, linePen(toQColor(ex::kOutlineColour), {}), Qt::NoBrush);
    border->setZValue(5);

    scene_->setSceneRect(sheetRect_.adjusted(-W * 0.5, -H * 0.5, W * 0.5, H * 0.5));
    fitToSheet();
    const int keep = selectedLayer_;
    selectedLayer_ = 0;
    selectLayer(keep);  // the same layer id after a rerun, if it still exists
}

void LayoutView::selectLayer(int layer)
{
    if (selection_) {
        scene_->removeItem(selection_);
        delete selection_;
        selection_ = nullptr;
    }
    const auto it = layerShapes_.find(layer);
    selectedLayer_ = it == layerShapes_.end() ? 0 : layer;
    if (!selectedLayer_) return;
    QPen pen(selectionColour(), 3.0);
    pen.setCosmetic(true);
    QColor fill = selectionColour();
    fill.setAlphaF(0.22f);
    selection_ = scene_->addPath(it->second.simplified(), pen, QBrush(fill));
    selection_->setZValue(6);
    selection_->setAcceptedMouseButtons(Qt::NoButton);
}

int LayoutView::layerAt(QPointF scenePos) const
{
    for (const auto& [layer, path] : layerShapes_)
        if (path.contains(scenePos)) return layer;
    return 0;
}

void LayoutView::mousePressEvent(QMouseEvent* event)
{
    pressPos_ = event->position();
    QGraphicsView::mousePressEvent(event);
}

void LayoutView::mouseReleaseEvent(QMouseEvent* event)
{
    QGraphicsView::mouseReleaseEvent(event);
    // A click, not the end of a pan: select the layer under the pointer (or clear on paper).
    if (event->button() != Qt::LeftButton || (event->position() - pressPos_).manhattanLength() > 4) return;
    const int layer = layerAt(mapToScene(event->position().toPoint()));
    if (layer == selectedLayer_) return;
    selectLayer(layer);
    emit layerSelected(selectedLayer_);
}

QString LayoutView::toolTipAt(double xMm, double vMm) const
{
    const QPointF at = scenePointOf(xMm, vMm);
    for (QGraphicsItem* item : scene_->items(at, Qt::IntersectsItemShape, Qt::DescendingOrder))
        if (!item->toolTip().isEmpty()) return item->toolTip();
    return {};
}

void LayoutView::fitToSheet()
{
    if (sheetRect_.isEmpty()) return;
    userZoomed_ = false;
    const double m = std::max(sheetRect_.width(), sheetRect_.height()) * 0.02;  // a thin frame of table
    fitInView(sheetRect_.adjusted(-m, -m, m, m), Qt::KeepAspectRatio);
}

void LayoutView::wheelEvent(QWheelEvent* event)
{
    const double factor = std::pow(1.0015, event->angleDelta().y());
    const double current = transform().m11();
    // Bounds keep the sheet findable: from a tenth of a pixel to 200 pixels per mm.
    if ((factor > 1 && current > 200) || (factor < 1 && current < 0.1)) return;
    userZoomed_ = true;
    scale(factor, factor);
    event->accept();
}

void LayoutView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (!userZoomed_) fitToSheet();
}

} // namespace origamic::ui
