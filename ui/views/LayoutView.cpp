#include "views/LayoutView.h"

#include "locale/Lengths.h"
#include "output/CardOutline.h"
#include "output/ExportCommon.h"
#include "views/SceneUpdates.h"

#include <QBrush>
#include <QScopedValueRollback>
#include <QFontMetricsF>
#include <QFrame>
#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QGridLayout>
#include <QLabel>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QGraphicsScene>
#include <QPainter>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QPen>
#include <QPixmap>
#include <QStyleOptionGraphicsItem>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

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
    // The path's box grown by the hit width: QGraphicsPathItem's would stroke the whole path (shape())
    // when the item is first drawn.
    QRectF boundingRect() const override
    {
        return path().controlPointRect().adjusted(-kLineHitMm, -kLineHitMm, kLineHitMm, kLineHitMm);
    }
    // Curves are flattened on the screen first (half a pixel, as the rasteriser does) and the polygons
    // stroked: the same line, without the stroker offsetting every Bézier segment.
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        const QTransform toDevice = painter->worldTransform();
        painter->save();
        painter->resetTransform();
        painter->setPen(pen());
        painter->setBrush(Qt::NoBrush);
        for (const QPolygonF& line : path().toSubpathPolygons(toDevice)) {
            if (line.size() > 2 && line.isClosed()) painter->drawPolygon(line.data(), int(line.size()) - 1);
            else painter->drawPolyline(line);
        }
        painter->restore();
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

// A pale tint of a score colour: connections stay lighter than the layers they carry.
QColor paleTint(const QColor& ramp)
{
    return QColor::fromRgbF(0.45f * ramp.redF() + 0.55f, 0.45f * ramp.greenF() + 0.55f, 0.45f * ramp.blueF() + 0.55f);
}

using MarkKind = LayoutView::MarkKind;

// Hold marks lie over the patches and the unstable hatch, under the cuts and folds.
constexpr double kMarkZ = 2.5;
constexpr int kMarkKey = 0;      // QGraphicsItem::data key of a mark's items: its index in marks_
constexpr double kHatchPx = 7;   // screen pixels between hatch lines, at any zoom
constexpr double kMinMarkPx = 6; // a mark is boxed to at least this many screen pixels each way

// Shelves read as planks (horizontal lines), shoulders as the braces beside them (vertical),
// strips as posts down to the ground (diagonal; crossed where they hide a deeper layer).
enum class Hatch { Horizontal, Vertical, Diagonal, Cross };

Hatch hatchOf(MarkKind kind)
{
    switch (kind) {
    case MarkKind::Shelf: return Hatch::Horizontal;
    case MarkKind::Shoulder: return Hatch::Vertical;
    case MarkKind::SupportStrip: return Hatch::Cross;
    case MarkKind::GroundStrip:
    case MarkKind::None: break;
    }
    return Hatch::Diagonal;
}

// A pale wash of `colour`, hatch lines kHatchPx screen pixels apart (`pxPerUnit`: the painter's
// screen pixels per path unit) anchored to the path's coordinates, and an outline.
void paintHatched(QPainter& painter, const QPainterPath& path, const QColor& colour, Hatch hatch, double pxPerUnit,
                  const QRectF& exposed)
{
    painter.save();
    QColor wash = colour;
    wash.setAlpha(95);
    painter.fillPath(path, wash);
    painter.setClipPath(path, Qt::IntersectClip);
    QPen pen(colour, 1.4);
    pen.setCosmetic(true);
    painter.setPen(pen);
    const QRectF r = path.boundingRect().intersected(exposed);
    const double step = kHatchPx / std::max(pxPerUnit, 1e-6);
    if (!r.isEmpty()) {
        const auto lines = [&](double from, double to, double by, const auto& draw) {
            for (double k = std::floor(from / by) * by; k <= to; k += by) draw(k);
        };
        const double diag = step * std::sqrt(2.0);  // x ± y steps that keep `step` between the lines
        if (hatch == Hatch::Horizontal)
            lines(r.top(), r.bottom(), step, [&](double y) { painter.drawLine(QPointF(r.left(), y), QPointF(r.right(), y)); });
        if (hatch == Hatch::Vertical)
            lines(r.left(), r.right(), step, [&](double x) { painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom())); });
        if (hatch == Hatch::Diagonal || hatch == Hatch::Cross)  // "/" on screen: x + y constant
            lines(r.left() + r.top(), r.right() + r.bottom(), diag,
                  [&](double k) { painter.drawLine(QPointF(k - r.bottom(), r.bottom()), QPointF(k - r.top(), r.top())); });
        if (hatch == Hatch::Cross)  // "\\": x − y constant
            lines(r.left() - r.bottom(), r.right() - r.top(), diag,
                  [&](double k) { painter.drawLine(QPointF(k + r.top(), r.top()), QPointF(k + r.bottom(), r.bottom())); });
    }
    painter.restore();
    QPen outline(colour, 1.6);
    outline.setCosmetic(true);
    painter.strokePath(path, outline);
}

// A hold mark's region: hatched at a constant on-screen spacing; its shape is the region alone
// (the cosmetic outline's width in scene units would reach over the neighbours).
class MarkItem : public QGraphicsPathItem {
public:
    MarkItem(const QPainterPath& region, const QColor& colour, Hatch hatch)
        : QGraphicsPathItem(region), colour_(colour), hatch_(hatch)
    {
        QPen pen(colour, 1.6);  // only widens the bounding rectangle; paint() draws the outline
        pen.setCosmetic(true);
        setPen(pen);
        setFlag(QGraphicsItem::ItemUsesExtendedStyleOption);
    }
    QPainterPath shape() const override { return path(); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) override
    {
        const double scale = std::sqrt(std::abs(painter->worldTransform().determinant()));
        paintHatched(*painter, path(), colour_, hatch_, scale, option->exposedRect);
        // A region thinner than a few screen pixels (a strip one row tall) still shows: a box around it.
        const QRectF box = path().boundingRect();
        const double minScene = kMinMarkPx / std::max(scale, 1e-6);
        if (box.width() >= minScene && box.height() >= minScene) return;
        const double dx = std::max(0.0, minScene - box.width()) / 2, dy = std::max(0.0, minScene - box.height()) / 2;
        QPen pen(colour_, 1.6);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(box.adjusted(-dx, -dy, dx, dy));
    }

private:
    QColor colour_;
    Hatch hatch_;
};

// A label beside a mark, the same size at any zoom: a white tag with the mark's colour.
class TagItem : public QGraphicsItem {
public:
    TagItem(const QString& text, const QColor& colour) : text_(text), colour_(colour)
    {
        setFlag(QGraphicsItem::ItemIgnoresTransformations);
        const QFontMetricsF fm(font_);
        box_ = QRectF(6, -fm.height() / 2 - 2, fm.horizontalAdvance(text_) + 8, fm.height() + 4);
    }
    QRectF boundingRect() const override { return box_.adjusted(-7, -1, 1, 1); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        painter->setPen(QPen(colour_, 1.2));
        painter->drawLine(QPointF(-1, 0), QPointF(box_.left(), 0));  // a short leader from the mark
        painter->setBrush(QColor(255, 255, 255, 235));
        painter->drawRoundedRect(box_, 3, 3);
        painter->setFont(font_);
        painter->setPen(colour_.darker(130));
        painter->drawText(box_, Qt::AlignCenter, text_);
    }

private:
    QString text_;
    QColor colour_;
    QFont font_;
    QRectF box_;
};

QString layerList(const std::vector<int>& layers)
{
    if (layers.size() == 1) return LayoutView::tr("layer %1").arg(layers.front());
    QStringList ids;
    for (int l : layers) ids << QString::number(l);
    return LayoutView::tr("layers %1").arg(ids.join(QStringLiteral(", ")));
}

QString markTip(const LayoutView::HoldMark& m, LengthUnit unit)
{
    switch (m.kind) {
    case MarkKind::Shelf: return LayoutView::tr("Shelf of layer %1 holding layer %2").arg(m.shelfOf).arg(m.heldLayer);
    case MarkKind::Shoulder: {
        QStringList into;
        for (int l : m.into) into << (l == 0 ? LayoutView::tr("the backdrop") : LayoutView::tr("layer %1").arg(l));
        if (into.isEmpty()) return LayoutView::tr("Shoulder of layer %1's shelf holding layer %2").arg(m.shelfOf).arg(m.heldLayer);
        return LayoutView::tr("Shoulder of layer %1's shelf holding layer %2: beside it the shelf folds into %3")
            .arg(m.shelfOf)
            .arg(m.heldLayer)
            .arg(into.join(QStringLiteral(", ")));
    }
    case MarkKind::GroundStrip:
        return LayoutView::tr("Ground strip of layer %1, down to the ground through empty front view").arg(m.heldLayer);
    case MarkKind::SupportStrip:
        return LayoutView::tr("Support strip of layer %1, hides %2 of %3")
            .arg(m.heldLayer)
            .arg(areaText(m.hiddenMm2, unit, 1))
            .arg(m.hides.empty() ? LayoutView::tr("a deeper layer") : layerList(m.hides));
    case MarkKind::None: break;
    }
    return {};
}

// The legend's rows: what each fill, hatch and line of the view means.
enum class LegendRow { Layer, Connection, Cut, Mountain, Valley, Unstable, Selected, Shelf, Shoulder, GroundStrip, SupportStrip };
constexpr LegendRow kLegendRows[] = {LegendRow::Layer,    LegendRow::Connection, LegendRow::Cut,
                                     LegendRow::Mountain, LegendRow::Valley,     LegendRow::Unstable,
                                     LegendRow::Selected, LegendRow::Shelf,      LegendRow::Shoulder,
                                     LegendRow::GroundStrip, LegendRow::SupportStrip};

QString legendText(LegendRow row)
{
    switch (row) {
    case LegendRow::Layer: return LayoutView::tr("Layer (darker: nearer the front)");
    case LegendRow::Connection: return LayoutView::tr("Connection (orange weak, green strong score)");
    case LegendRow::Cut: return LayoutView::tr("Cut");
    case LegendRow::Mountain: return LayoutView::tr("Mountain fold");
    case LegendRow::Valley: return LayoutView::tr("Valley fold");
    case LegendRow::Unstable: return LayoutView::tr("Layer that is not rigid");
    case LegendRow::Selected: return LayoutView::tr("Selected layer and what holds it");
    case LegendRow::Shelf: return LayoutView::tr("%1: a lower layer's top, under the layer it holds").arg(LayoutView::markName(MarkKind::Shelf));
    case LegendRow::Shoulder:
        return LayoutView::tr("%1: the shelf beside it, folding into the backdrop or a deeper layer").arg(LayoutView::markName(MarkKind::Shoulder));
    case LegendRow::GroundStrip:
        return LayoutView::tr("%1: the layer's own paper down to the ground").arg(LayoutView::markName(MarkKind::GroundStrip));
    case LegendRow::SupportStrip:
        return LayoutView::tr("%1: like a ground strip, hiding part of a deeper layer").arg(LayoutView::markName(MarkKind::SupportStrip));
    }
    return {};
}

QPixmap legendSwatch(LegendRow row, qreal dpr)
{
    const QSizeF size(30, 16);
    QPixmap pix((size * dpr).toSize());
    pix.setDevicePixelRatio(dpr);
    pix.fill(Qt::white);
    QPainter painter(&pix);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QRectF box(1, 1, size.width() - 2, size.height() - 2);
    QPainterPath boxPath;
    boxPath.addRect(box);
    const auto line = [&](const QPen& pen) { painter.setPen(pen); painter.drawLine(QPointF(box.left(), box.center().y()), QPointF(box.right(), box.center().y())); };
    switch (row) {
    case LegendRow::Layer: {
        QLinearGradient g(box.topLeft(), box.topRight());
        g.setColorAt(0, toQColor(ex::Rgb{0.80, 0.86, 0.93}));  // the depth shades of ex::patchShades
        g.setColorAt(1, toQColor(ex::Rgb{0.45, 0.53, 0.68}));
        painter.fillRect(box, g);
        break;
    }
    case LegendRow::Connection: {
        QLinearGradient g(box.topLeft(), box.topRight());
        g.setColorAt(0, paleTint(LayoutView::scoreColour(0)));
        g.setColorAt(1, paleTint(LayoutView::scoreColour(1)));
        painter.fillRect(box, g);
        break;
    }
    case LegendRow::Cut: line(linePen(toQColor(ex::kCutColour), {})); break;
    case LegendRow::Mountain: line(linePen(LayoutView::mountainColour(), ex::kMountainDash)); break;
    case LegendRow::Valley: line(linePen(LayoutView::valleyColour(), ex::kValleyDash)); break;
    case LegendRow::Unstable:
        painter.setPen(QPen(LayoutView::unstableColour(), 1.5));
        painter.setBrush(QBrush(LayoutView::unstableColour(), Qt::BDiagPattern));
        painter.drawRect(box);
        break;
    case LegendRow::Selected: {
        QColor fill = LayoutView::selectionColour();
        fill.setAlphaF(0.22f);
        painter.setPen(QPen(LayoutView::selectionColour(), 2.0));
        painter.setBrush(fill);
        painter.drawRect(box.adjusted(1, 1, -1, -1));
        break;
    }
    case LegendRow::Shelf:
    case LegendRow::Shoulder:
    case LegendRow::GroundStrip:
    case LegendRow::SupportStrip: {
        const MarkKind kind = row == LegendRow::Shelf      ? MarkKind::Shelf
                              : row == LegendRow::Shoulder ? MarkKind::Shoulder
                              : row == LegendRow::GroundStrip ? MarkKind::GroundStrip
                                                              : MarkKind::SupportStrip;
        paintHatched(painter, boxPath, LayoutView::markColour(kind), hatchOf(kind), 1.6, box);
        break;
    }
    }
    return pix;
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

LayoutView::LayoutView(QWidget* parent)
    : QGraphicsView(parent), scene_(new QGraphicsScene(this)), picture_(std::make_shared<const LayoutPicture>())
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
    buildLegend();
}

void LayoutView::buildLegend()
{
    legendButton_ = new QToolButton(this);
    legendButton_->setObjectName(QStringLiteral("layoutLegendButton"));
    legendButton_->setText(tr("Legend"));
    legendButton_->setToolTip(tr("Show or hide what the marks and lines of the layout mean"));
    legendButton_->setCheckable(true);
    legendButton_->setChecked(true);
    legend_ = new QFrame(this);
    legend_->setObjectName(QStringLiteral("layoutLegend"));
    legend_->setFrameShape(QFrame::StyledPanel);
    legend_->setAutoFillBackground(true);
    QPalette pal = legend_->palette();
    pal.setColor(QPalette::Window, QColor(255, 255, 255, 235));
    pal.setColor(QPalette::WindowText, QColor(30, 30, 30));
    legend_->setPalette(pal);
    auto* grid = new QGridLayout(legend_);
    grid->setContentsMargins(8, 6, 8, 6);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(2);
    int row = 0;
    for (LegendRow r : kLegendRows) {
        auto* swatch = new QLabel(legend_);
        swatch->setPixmap(legendSwatch(r, devicePixelRatioF()));
        auto* text = new QLabel(legendText(r), legend_);
        text->setObjectName(QStringLiteral("legendEntry"));
        grid->addWidget(swatch, row, 0);
        grid->addWidget(text, row, 1);
        ++row;
    }
    connect(legendButton_, &QToolButton::toggled, this, [this](bool on) {
        if (!legendFolding_) legendChosen_ = true;
        legend_->setVisible(on);
        placeLegend();
    });
    placeLegend();
}

void LayoutView::placeLegend()
{
    if (!legendButton_) return;
    // The bottom-left corner: the far end of the ground half, which a card rarely reaches.
    legendButton_->adjustSize();
    legendButton_->move(6, height() - legendButton_->height() - 6);
    legend_->adjustSize();
    legend_->move(6, legendButton_->y() - legend_->height() - 3);
    legendButton_->raise();
    legend_->raise();
    // Until the user says otherwise, the legend shows only where it leaves the card in view: in a
    // small window it folds to its button instead of hiding half the layers.
    if (!legendChosen_ && !cardRect_.isEmpty()) {
        const bool covers = legend_->geometry().intersects(mapFromScene(cardRect_).boundingRect().translated(viewport()->pos()));
        if (legendButton_->isChecked() == covers) {
            const QScopedValueRollback<bool> folding(legendFolding_, true);
            legendButton_->setChecked(!covers);  // toggled() shows or hides it
        }
    }
}

QStringList LayoutView::legendEntries() const
{
    QStringList out;
    for (LegendRow r : kLegendRows) out << legendText(r);
    return out;
}

QString LayoutView::markName(MarkKind kind)
{
    switch (kind) {
    case MarkKind::Shelf: return tr("Shelf");
    case MarkKind::Shoulder: return tr("Shoulder");
    case MarkKind::GroundStrip: return tr("Ground strip");
    case MarkKind::SupportStrip: return tr("Support strip");
    case MarkKind::None: break;
    }
    return {};
}

QColor LayoutView::markColour(MarkKind kind)
{
    // Hues the view uses nowhere else: not the fold red and blue, the score ramp, the selection or the layers' blue-grey.
    switch (kind) {
    case MarkKind::Shelf: return {0, 140, 120};
    case MarkKind::Shoulder: return {130, 60, 190};
    case MarkKind::GroundStrip: return {110, 120, 0};
    case MarkKind::SupportStrip: return {165, 90, 20};
    case MarkKind::None: break;
    }
    return Qt::black;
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

struct LayoutPicture {
    QRectF sheetRect;
    QRectF cardRect;  ///< Scene box of the layers and connections.
    struct PatchShape {
        int patch = -1;      ///< Index into the layout's patches.
        QPainterPath path;   ///< Its pixel rectangles in scene coordinates.
        QColor fill;
    };
    std::vector<PatchShape> patches;  ///< In the layout's patch order, the empty ones left out.
    std::map<int, QPainterPath> layerShapes;      ///< Scene outline of each layer's patches.
    std::map<int, QPainterPath> simplifiedLayers; ///< The same simplified: the unstable hatch and the selection draw it.
    std::vector<LayoutView::HoldMark> marks;
    std::vector<int> markPatch;  ///< Per mark, a patch it lies on (its tooltip's second part), −1 for none.
    QPainterPath cuts;
    struct FoldStroke {
        QPainterPath line;
        bool mountain = false;
        double vMm = 0;
    };
    std::vector<FoldStroke> folds;
};

namespace {

// The marks' regions of CardResult::holds, with the patch each lies on.
void holdMarksOf(const CardResult& card, LayoutPicture& out)
{
    std::vector<LayoutView::HoldMark>& marks = out.marks;
    const SheetLayout& layout = card.layout;
    const LabelMap& sheet = layout.sheet;
    const LabelMap& front = layout.front;
    const double p = layout.card.pxPerMm;
    if (card.holds.empty() || sheet.empty() || front.empty()) return;
    const auto patchAt = [&](int id) -> const Patch* {
        return id >= 0 && static_cast<std::size_t>(id) < layout.patches.size() ? &layout.patches[static_cast<std::size_t>(id)] : nullptr;
    };
    LabelMap raster(sheet.width, sheet.height, -1);  // mark index per sheet pixel
    std::vector<int> markPatch;                      // per mark: a patch it lies on (its tooltip's second part)
    const auto claim = [&](int c, int r, int mark) {
        raster.at(c, r) = mark;
        if (markPatch[static_cast<std::size_t>(mark)] < 0) markPatch[static_cast<std::size_t>(mark)] = sheet.at(c, r);
    };

    // Shelves: the connection patches leaving onLayer's top that fold into the held layer (as
    // holdsOf reads them); per column, under the held layer where the front view just above the
    // shelf's height is that layer, else the shoulder.
    struct ShelfUse {
        int held = 0, shelf = -1, shoulder = -1;
    };
    std::vector<std::vector<ShelfUse>> shelfUses(layout.patches.size());
    std::vector<int> rowAbove(layout.patches.size(), -1);  // front row just above the shelf's height
    for (const LayerHold& h : card.holds) {
        if (h.kind != HoldKind::Shelf) continue;
        std::set<int> patches;
        for (const Fold& f : layout.folds) {
            const Patch* v = patchAt(f.verticalPatch);
            const Patch* c = patchAt(f.horizontalPatch);
            if (!v || !c || v->kind != PatchKind::Layer || v->layer != h.layer || c->kind != PatchKind::Connection) continue;
            if (c->connection < 0 || static_cast<std::size_t>(c->connection) >= layout.connections.size()) continue;
            if (layout.connections[static_cast<std::size_t>(c->connection)].source == h.onLayer) patches.insert(c->id);
        }
        if (patches.empty()) continue;
        std::set<int> into;
        for (const Fold& f : layout.folds) {
            const Patch* v = patchAt(f.verticalPatch);
            if (!v || !patches.count(f.horizontalPatch)) continue;
            if (v->kind == PatchKind::Backdrop) into.insert(0);
            else if (v->kind == PatchKind::Layer && v->layer != h.layer && v->layer != h.onLayer) into.insert(v->layer);
        }
        LayoutView::HoldMark shelf;
        shelf.kind = MarkKind::Shelf;
        shelf.heldLayer = h.layer;
        shelf.shelfOf = h.onLayer;
        LayoutView::HoldMark shoulder = shelf;
        shoulder.kind = MarkKind::Shoulder;
        shoulder.into.assign(into.begin(), into.end());
        const int at = static_cast<int>(marks.size());
        marks.push_back(shelf);
        marks.push_back(shoulder);
        markPatch.resize(marks.size(), -1);
        for (int id : patches) {
            const Connection& c = layout.connections[static_cast<std::size_t>(layout.patches[static_cast<std::size_t>(id)].connection)];
            rowAbove[static_cast<std::size_t>(id)] = front.height - static_cast<int>(std::lround(c.heightMm * p)) - 1;
            shelfUses[static_cast<std::size_t>(id)].push_back({h.layer, at, at + 1});
        }
    }
    if (!marks.empty())
        for (int r = 0; r < sheet.height; ++r)
            for (int c = 0; c < sheet.width; ++c) {
                const int id = sheet.at(c, r);
                if (id < 0 || static_cast<std::size_t>(id) >= shelfUses.size() || shelfUses[static_cast<std::size_t>(id)].empty()) continue;
                const std::vector<ShelfUse>& uses = shelfUses[static_cast<std::size_t>(id)];
                const int ra = rowAbove[static_cast<std::size_t>(id)];
                const int far = ra >= 0 && ra < front.height ? front.at(c, ra) : 0;
                const auto under = std::find_if(uses.begin(), uses.end(), [&](const ShelfUse& u) { return u.held == far; });
                claim(c, r, under != uses.end() ? under->shelf : uses.front().shoulder);
            }

    // A strip's sheet region: its layer's front-view pixels outside its own silhouette (layers.labels) running up from the last row, moved by v = y − d.
    const LabelMap& own = layout.layers.labels;
    const bool haveOwn = own.width == front.width && own.height == front.height;
    for (const LayerHold& h : card.holds) {
        if ((h.kind != HoldKind::GroundStrip && h.kind != HoldKind::SupportStrip) || !haveOwn) continue;
        if (h.layer < 1 || static_cast<std::size_t>(h.layer) > layout.layers.layers.size()) continue;
        const int dpx = static_cast<int>(std::lround(layout.layers.layers[static_cast<std::size_t>(h.layer - 1)].distanceMm * p));
        LayoutView::HoldMark strip;
        strip.kind = h.kind == HoldKind::SupportStrip ? MarkKind::SupportStrip : MarkKind::GroundStrip;
        strip.heldLayer = h.layer;
        strip.hiddenMm2 = h.hiddenMm2;
        const int at = static_cast<int>(marks.size());
        marks.push_back(strip);
        markPatch.push_back(-1);
        std::set<int> hides;
        for (int c = 0; c < front.width; ++c)
            for (int y = front.height - 1; y >= 0 && front.at(c, y) == h.layer && own.at(c, y) != h.layer; --y) {
                if (own.at(c, y) > 0) hides.insert(own.at(c, y));
                const int r = y + dpx;
                const Patch* patch = r < sheet.height ? patchAt(sheet.at(c, r)) : nullptr;
                if (patch && patch->kind == PatchKind::Layer && patch->layer == h.layer) claim(c, r, at);
            }
        marks.back().hides.assign(hides.begin(), hides.end());
    }
    if (marks.empty()) return;

    const double W = layout.card.widthMm, H = layout.card.heightMm;
    for (const ex::PixelRect& r : ex::patchRects(raster))
        if (r.patch >= 0)
            marks[static_cast<std::size_t>(r.patch)].region.addRect(
                QRectF(r.c0 / p - W / 2, r.r0 / p - H / 2, (r.c1 - r.c0) / p, (r.r1 - r.r0) / p));
    std::vector<LayoutView::HoldMark> kept;
    for (std::size_t i = 0; i < marks.size(); ++i) {
        if (marks[i].region.isEmpty()) continue;  // a shelf without a shoulder, a strip the sheet lost
        marks[i].region = marks[i].region.simplified();
        kept.push_back(std::move(marks[i]));
        out.markPatch.push_back(markPatch[i]);
    }
    marks = std::move(kept);
}

} // namespace

std::shared_ptr<const LayoutPicture> layoutPictureOf(const CardResult& card)
{
    auto out = std::make_shared<LayoutPicture>();
    const SheetLayout& layout = card.layout;
    const double W = layout.card.widthMm, H = layout.card.heightMm, p = layout.card.pxPerMm;
    out->sheetRect = QRectF(-W / 2, -H / 2, W, H);

    // Patch shapes from the sheet raster, pixel rectangles merged per patch.
    std::vector<QPainterPath> shapes(layout.patches.size());
    for (const ex::PixelRect& r : ex::patchRects(layout.sheet)) {
        const auto i = static_cast<std::size_t>(r.patch);
        if (r.patch < 0 || i >= shapes.size()) continue;
        shapes[i].addRect(QRectF(r.c0 / p - W / 2, r.r0 / p - H / 2, (r.c1 - r.c0) / p, (r.r1 - r.r0) / p));
    }
    for (const Patch& patch : layout.patches)
        if ((patch.kind == PatchKind::Layer || patch.kind == PatchKind::Connection)
            && static_cast<std::size_t>(patch.id) < shapes.size())
            out->cardRect |= shapes[static_cast<std::size_t>(patch.id)].boundingRect();

    double sMin = 0, sMax = 0;
    bool anyScore = false;
    for (const Connection& c : layout.connections) {
        sMin = anyScore ? std::min(sMin, c.score) : c.score;
        sMax = anyScore ? std::max(sMax, c.score) : c.score;
        anyScore = true;
    }

    const auto shades = ex::patchShades(layout);
    for (const Patch& patch : layout.patches) {
        const auto i = static_cast<std::size_t>(patch.id);
        if (i >= shapes.size() || shapes[i].isEmpty()) continue;
        QColor fill = i < shades.size() && shades[i] ? toQColor(*shades[i]) : QColor(Qt::white);
        if (patch.kind == PatchKind::Layer) {
            out->layerShapes[patch.layer].addPath(shapes[i]);
        } else if (patch.kind == PatchKind::Connection && patch.connection >= 0 &&
                   static_cast<std::size_t>(patch.connection) < layout.connections.size()) {
            const Connection& c = layout.connections[static_cast<std::size_t>(patch.connection)];
            const double t = sMax > sMin ? (c.score - sMin) / (sMax - sMin) : 1.0;
            fill = paleTint(LayoutView::scoreColour(t));
        }
        out->patches.push_back({patch.id, shapes[i], fill});
    }
    for (const auto& [layer, path] : out->layerShapes) out->simplifiedLayers[layer] = path.simplified();

    holdMarksOf(card, *out);

    const std::shared_ptr<const CardOutline> fitted = card.outline ? card.outline : std::make_shared<const CardOutline>(outlineOf(layout));
    const CardOutline& outline = *fitted;
    for (const CutPath& c : outline.cuts) {
        if (c.segments.empty()) continue;
        out->cuts.moveTo(toScene(c.segments.front().p0));
        for (const CubicSegment& s : c.segments) out->cuts.cubicTo(toScene(s.c0), toScene(s.c1), toScene(s.p1));
        if (c.closed) out->cuts.closeSubpath();
    }
    for (const FoldLine& f : outline.folds) {
        QPainterPath line(toScene(f.a));
        line.lineTo(toScene(f.b));
        out->folds.push_back({line, f.kind == FoldKind::Mountain, f.a.v});
    }
    return out;
}

void LayoutView::setCard(const CardResult& card)
{
    setCard(card, layoutPictureOf(card));
}

void LayoutView::setCard(const CardResult& card, std::shared_ptr<const LayoutPicture> picture)
{
    // Off its scene while the items are replaced: the view is then drawn once with them (SceneUpdates.h).
    replaceSceneItems(this, [&] {
        scene_->clear();
        selection_ = nullptr;
        userZoomed_ = false;
        picture_ = picture ? std::move(picture) : layoutPictureOf(card);
        const LayoutPicture& pic = *picture_;
        const SheetLayout& layout = card.layout;
        const double W = layout.card.widthMm, H = layout.card.heightMm;
        sheetRect_ = pic.sheetRect;
        cardRect_ = pic.cardRect;
        marks_ = pic.marks;

        auto* paper = scene_->addRect(sheetRect_, QPen(Qt::NoPen), QBrush(Qt::white));
        paper->setZValue(0);

        // The tooltips are made here, not with the picture: they follow the language and the length unit.
        std::vector<QString> patchTips(layout.patches.size());
        for (const LayoutPicture::PatchShape& shape : pic.patches) {
            const Patch& patch = layout.patches[static_cast<std::size_t>(shape.patch)];
            QString tip;
            if (patch.kind == PatchKind::Layer) {
                tip = tr("Layer %1, %2 in front of the backdrop").arg(patch.layer).arg(lengthText(patch.distanceMm, unit_));
            } else if (patch.kind == PatchKind::Connection && patch.connection >= 0 &&
                       static_cast<std::size_t>(patch.connection) < layout.connections.size()) {
                const Connection& c = layout.connections[static_cast<std::size_t>(patch.connection)];
                const QString kind = c.kind == ConnectionKind::Horizontal ? tr("horizontal") : tr("vertical");
                tip = tr("score %1, width %2, %3").arg(c.score, 0, 'f', 2).arg(lengthText(c.widthMm, unit_)).arg(kind);
                if (c.reinforcement) tip += tr(" (reinforcement)");
                tip += tr("\nconnects layer %1 to %2")
                           .arg(c.source)
                           .arg(c.target == 0 ? tr("the backdrop") : tr("layer %1").arg(c.target));
            } else if (patch.kind == PatchKind::Backdrop) {
                tip = tr("Backdrop");
            } else if (patch.kind == PatchKind::Ground) {
                tip = tr("Ground");
            }
            auto* item = scene_->addPath(shape.path, QPen(Qt::NoPen), QBrush(shape.fill));
            item->setZValue(1);
            item->setToolTip(tip);
            patchTips[static_cast<std::size_t>(shape.patch)] = tip;
        }

        // Unstable layers: a red hatch and outline on top, the stability verdict in the tooltip.
        std::map<int, const LayerStability*> stabilityOf;
        for (const LayerStability& s : card.stability.layers) stabilityOf[s.layer] = &s;
        for (const auto& [layer, path] : pic.simplifiedLayers) {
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
            auto* item = scene_->addPath(path, outline, hatch);
            item->setZValue(2);
            item->setToolTip(tip);
        }

        addHoldMarks(patchTips);

        addStroke(scene_, pic.cuts, linePen(toQColor(ex::kCutColour), {}), 3, tr("Cut"));
        for (const LayoutPicture::FoldStroke& f : pic.folds) {
            const QPen pen = f.mountain ? linePen(mountainColour(), ex::kMountainDash) : linePen(valleyColour(), ex::kValleyDash);
            addStroke(scene_, f.line, pen, 4,
                      (f.mountain ? tr("Mountain fold") : tr("Valley fold")) + tr(" at v = %1").arg(lengthText(f.vMm, unit_)));
        }

        auto* border = scene_->addRect(sheetRect_, linePen(toQColor(ex::kOutlineColour), {}), Qt::NoBrush);
        border->setZValue(5);

        scene_->setSceneRect(sheetRect_.adjusted(-W * 0.5, -H * 0.5, W * 0.5, H * 0.5));
    });
    fitToSheet();
    placeLegend();
    const int keep = selectedLayer_;
    selectedLayer_ = 0;
    selectLayer(keep);  // the same layer id after a rerun, if it still exists
}

void LayoutView::addHoldMarks(const std::vector<QString>& patchTips)
{
    const std::vector<int>& markPatch = picture_->markPatch;
    for (std::size_t i = 0; i < marks_.size(); ++i) {
        const HoldMark& m = marks_[i];
        const int under = markPatch[i];
        QString tip = markTip(m, unit_) + tr("\nClick to select layer %1").arg(m.heldLayer);
        if (under >= 0 && static_cast<std::size_t>(under) < patchTips.size() && !patchTips[static_cast<std::size_t>(under)].isEmpty())
            tip += QStringLiteral("\n\n") + patchTips[static_cast<std::size_t>(under)];
        auto* item = new MarkItem(m.region, markColour(m.kind), hatchOf(m.kind));
        item->setZValue(kMarkZ);
        item->setData(kMarkKey, static_cast<int>(i));
        item->setToolTip(tip);
        scene_->addItem(item);
        if (m.kind != MarkKind::SupportStrip && m.kind != MarkKind::GroundStrip) continue;
        // A strip is a few mm wide (a ground strip may be one row tall): its label sits beside it, level with its middle.
        const QString text = m.kind == MarkKind::GroundStrip ? tr("ground strip of layer %1").arg(m.heldLayer)
                             : m.hides.empty()               ? tr("hides part of a deeper layer")
                             : m.hides.size() == 1           ? tr("hides part of layer %1").arg(m.hides.front())
                                                             : tr("hides part of %1").arg(layerList(m.hides));
        auto* tag = new TagItem(text, markColour(m.kind));
        const QRectF box = m.region.boundingRect();
        tag->setPos(box.right(), box.center().y());
        tag->setZValue(kMarkZ + 3);  // over the cuts and folds, so it stays readable
        tag->setData(kMarkKey, static_cast<int>(i));
        tag->setToolTip(tip);
        scene_->addItem(tag);
    }
}

int LayoutView::markIndexAt(QPointF scenePos) const
{
    for (QGraphicsItem* item : scene_->items(scenePos, Qt::IntersectsItemShape, Qt::DescendingOrder, viewportTransform())) {
        const QVariant mark = item->data(kMarkKey);
        if (mark.isValid() && mark.toInt() >= 0 && static_cast<std::size_t>(mark.toInt()) < marks_.size()) return mark.toInt();
    }
    return -1;
}

LayoutView::HoldMark LayoutView::markAt(double xMm, double vMm) const
{
    const int i = markIndexAt(scenePointOf(xMm, vMm));
    return i < 0 ? HoldMark{} : marks_[static_cast<std::size_t>(i)];
}

void LayoutView::selectLayer(int layer)
{
    if (selection_) {
        scene_->removeItem(selection_);
        delete selection_;
        selection_ = nullptr;
    }
    const std::map<int, QPainterPath>& shapes = picture_->simplifiedLayers;
    const auto it = shapes.find(layer);
    selectedLayer_ = it == shapes.end() ? 0 : layer;
    if (!selectedLayer_) return;
    QPen pen(selectionColour(), 3.0);
    pen.setCosmetic(true);
    QColor fill = selectionColour();
    fill.setAlphaF(0.22f);
    selection_ = scene_->addPath(it->second, pen, QBrush(fill));
    selection_->setZValue(6);
    selection_->setAcceptedMouseButtons(Qt::NoButton);
    QPainterPath holding;  // the shelf or strip that holds it: outlined, its hatch left readable
    for (const HoldMark& m : marks_)
        if (m.heldLayer == layer) holding.addPath(m.region);
    if (!holding.isEmpty()) {
        auto* marks = new QGraphicsPathItem(holding, selection_);
        marks->setPen(pen);
        marks->setAcceptedMouseButtons(Qt::NoButton);
    }
}

int LayoutView::layerAt(QPointF scenePos) const
{
    for (const auto& [layer, path] : picture_->layerShapes)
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
    const QPointF at = mapToScene(event->position().toPoint());
    const int mark = markIndexAt(at);  // a shelf, shoulder or strip selects the layer it holds
    const int layer = mark >= 0 ? marks_[static_cast<std::size_t>(mark)].heldLayer : layerAt(at);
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
    placeLegend();  // after the fit: whether it covers the card depends on where the card is drawn
}

} // namespace origamic::ui
