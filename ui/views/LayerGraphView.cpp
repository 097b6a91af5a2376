#include "views/LayerGraphView.h"

#include "locale/Lengths.h"
#include "locale/Plurals.h"
#include "refinement/Refinement.h"
#include "views/SceneUpdates.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QLocale>
#include <QMenu>
#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace origamic::ui {

namespace {

using Kind = LayerGraphModel::NodeKind;

constexpr double kLayerNodeHeight = 112;
constexpr double kEndNodeHeight = 62;
constexpr double kHeaderHeight = 24;
constexpr double kDummyHeight = 12;
constexpr double kNodeGap = 26;
constexpr double kCorner = 6;

const QColor kCanvas(33, 35, 39);
const QColor kGridMinor(40, 43, 48);
const QColor kGridMajor(48, 52, 58);
const QColor kBody(52, 56, 62);
const QColor kBodyEnd(44, 47, 53);
const QColor kText(222, 226, 232);
const QColor kTextDim(150, 157, 168);
const QColor kEdge(132, 140, 152);
const QColor kHighlight(255, 170, 60);
const QColor kRigid(63, 185, 80);
const QColor kNotRigid(240, 82, 73);
const QColor kAllowed(63, 185, 80, 40);
const QColor kRefused(240, 82, 73, 40);
const QColor kRigidHint(63, 185, 80, 30);  // a rank where a dragged layer would stay rigid
const QColor kMovesHint(240, 82, 73, 30);  // one where it would move

double heightOf(Kind kind) { return kind == Kind::Layer ? kLayerNodeHeight : kEndNodeHeight; }

QFont uiFont(double pixelSize, bool bold = false)
{
    QFont f;
    f.setPixelSize(int(std::lround(pixelSize)));
    f.setBold(bold);
    return f;
}

/// A bold font of `pixelSize`, shrunk until `text` fits in `width` (the far-out numbers and ranks).
QFont fittedFont(const QString& text, double pixelSize, double width)
{
    QFont font = uiFont(pixelSize, true);
    const double wide = QFontMetricsF(font).horizontalAdvance(text);
    if (wide > width) font.setPixelSize(std::max(1, int(font.pixelSize() * width / wide)));
    return font;
}

QString ruleText(PaperRule rule)
{
    switch (rule) {
    case PaperRule::GroundAndBackdrop: return LayerGraphView::tr("rule 1 · ground and backdrop");
    case PaperRule::GroundOrBackdropAndStable: return LayerGraphView::tr("rule 2 · ground or backdrop + stable");
    case PaperRule::TwoStableLayers: return LayerGraphView::tr("rule 3 · two stable layers");
    case PaperRule::None: break;
    }
    return LayerGraphView::tr("no paper rule");
}

// A tick or a cross in a disc: green when rigid, red when it moves, grey when unknown.
void paintBadge(QPainter* p, const QPointF& c, double r, LayerGraphModel::Rigidity rigidity)
{
    const QColor fill = rigidity == LayerGraphModel::Rigidity::Rigid      ? kRigid
                        : rigidity == LayerGraphModel::Rigidity::NotRigid ? kNotRigid
                                                                          : kTextDim;
    p->setPen(QPen(fill.darker(140), 1));
    p->setBrush(fill);
    p->drawEllipse(c, r, r);
    QPen mark(Qt::white, r * 0.28, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    p->setPen(mark);
    p->setBrush(Qt::NoBrush);
    if (rigidity == LayerGraphModel::Rigidity::Rigid) {
        QPainterPath tick(c + QPointF(-r * 0.45, 0.02 * r));
        tick.lineTo(c + QPointF(-r * 0.1, r * 0.38));
        tick.lineTo(c + QPointF(r * 0.48, -r * 0.35));
        p->drawPath(tick);
    } else if (rigidity == LayerGraphModel::Rigidity::NotRigid) {
        const double k = r * 0.38;
        p->drawLine(c + QPointF(-k, -k), c + QPointF(k, k));
        p->drawLine(c + QPointF(-k, k), c + QPointF(k, -k));
    } else {
        p->setFont(uiFont(std::max(double(LayerGraphView::kSmallestTextPx), r * 1.4), true));
        p->drawText(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r), Qt::AlignCenter, QStringLiteral("?"));
    }
}

} // namespace

// ---- node ----------------------------------------------------------------------------------------

class LayerGraphNodeItem : public QGraphicsItem {
public:
    LayerGraphNodeItem(LayerGraphView* view, const LayerGraphModel::Node& node, int rankCount)
        : view_(view), node_(node), rankCount_(rankCount), height_(heightOf(node.kind))
    {
        setFlag(ItemIsSelectable, true);
        setAcceptHoverEvents(true);
        setZValue(2);
        setCursor(node.kind == Kind::Layer ? Qt::SizeHorCursor : Qt::ArrowCursor);
    }

    int id() const { return node_.id; }
    double height() const { return height_; }
    QRectF boundingRect() const override
    {
        return QRectF(-LayerGraphView::kNodeWidth / 2 - 4, -height_ / 2 - 4, LayerGraphView::kNodeWidth + 8,
                      height_ + 8);
    }
    QPainterPath shape() const override
    {
        QPainterPath p;
        p.addRoundedRect(body(), kCorner, kCorner);
        return p;
    }
    QRectF body() const
    {
        return QRectF(-LayerGraphView::kNodeWidth / 2, -height_ / 2, LayerGraphView::kNodeWidth, height_);
    }
    /// Zoomed far out (Fit all on a big graph) words cannot be read: the layer's number and its
    /// rigidity badge, drawn large enough to read, stand for the node.
    void paintFarOut(QPainter* p, const QRectF& b, double lod, bool layer) const
    {
        const QString name = layer                        ? QString::number(node_.id)
                             : node_.kind == Kind::Ground ? LayerGraphView::tr("Ground")
                                                          : LayerGraphView::tr("Backdrop");
        const double badge = layer ? std::min(b.height() * 0.3, 7.0 / lod) : 0.0;
        const QRectF room = b.adjusted(b.width() * 0.05, 0, -(b.width() * 0.05 + 2.2 * badge), 0);
        p->setFont(fittedFont(name, std::min(b.height() * 0.95, 12.0 / lod), room.width()));  // digits fill the box before text can read
        p->setPen(kText);
        p->drawText(room, Qt::AlignCenter, name);
        if (layer) paintBadge(p, QPointF(b.right() - b.width() * 0.05 - badge, b.center().y()), badge, node_.rigidity);
    }
    QPointF inPort() const { return pos() + QPointF(-LayerGraphView::kNodeWidth / 2, 0); }
    QPointF outPort() const { return pos() + QPointF(LayerGraphView::kNodeWidth / 2, 0); }
    double homeX = 0; ///< Centre x of its column, where a refused drag returns it.

    void paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget*) override
    {
        const QRectF b = body();
        const bool selected = isSelected();
        const bool layer = node_.kind == Kind::Layer;
        const double lod = option->levelOfDetailFromTransform(p->worldTransform());
        // Soft shadow, body, header stripe in the rank's colour.
        p->setPen(Qt::NoPen);
        p->setBrush(QColor(0, 0, 0, 70));
        p->drawRoundedRect(b.translated(2, 3), kCorner, kCorner);
        p->setBrush(layer ? kBody : kBodyEnd);
        p->drawRoundedRect(b, kCorner, kCorner);
        QColor header = layer ? LayerGraphModel::depthColour(node_.rank, rankCount_)
                              : (node_.kind == Kind::Ground ? QColor(122, 100, 70) : QColor(70, 92, 122));
        QPainterPath head;
        head.addRoundedRect(QRectF(b.left(), b.top(), b.width(), kHeaderHeight + kCorner), kCorner, kCorner);
        QPainterPath clip;
        clip.addRect(QRectF(b.left(), b.top(), b.width(), kHeaderHeight));
        p->setBrush(layer ? header.darker(115) : header);
        p->drawPath(head.intersected(clip));
        p->setPen(selected ? QPen(kHighlight, 2.4) : QPen(QColor(18, 19, 22), 1.2));
        p->setBrush(Qt::NoBrush);
        p->drawRoundedRect(b, kCorner, kCorner);
        if (13 * lod < 8) return paintFarOut(p, b, lod, layer);  // the title would be under 8 px on screen

        // Ports where edges enter (left) and leave (right).
        p->setPen(QPen(QColor(18, 19, 22), 1));
        p->setBrush(kEdge.lighter(115));
        if (node_.kind != Kind::Ground) p->drawEllipse(QPointF(b.left(), 0), 4.5, 4.5);
        if (node_.kind != Kind::Backdrop) p->drawEllipse(QPointF(b.right(), 0), 4.5, 4.5);

        const QRectF title(b.left() + 9, b.top(), b.width() - 40, kHeaderHeight);
        p->setFont(uiFont(13, true));
        p->setPen(layer ? QColor(20, 20, 24) : kText);
        if (layer) p->setPen(header.lightness() > 150 ? QColor(24, 24, 28) : QColor(240, 240, 240));
        const QString name = layer                        ? LayerGraphView::tr("Layer %1").arg(node_.id)
                             : node_.kind == Kind::Ground ? LayerGraphView::tr("Ground")
                                                          : LayerGraphView::tr("Backdrop");
        p->drawText(title, Qt::AlignVCenter | Qt::AlignLeft, name);
        if (layer) {
            p->setFont(uiFont(LayerGraphView::kSmallestTextPx));
            p->drawText(QRectF(b.right() - 78, b.top(), 48, kHeaderHeight), Qt::AlignVCenter | Qt::AlignRight,
                        LayerGraphView::tr("r%1").arg(node_.rank));
            paintBadge(p, QPointF(b.right() - 15, b.top() + kHeaderHeight / 2), 8, node_.rigidity);
        }

        const double top = b.top() + kHeaderHeight;
        if (!layer) {
            p->setFont(uiFont(LayerGraphView::kSmallestTextPx));
            p->setPen(kTextDim);
            const int held = int(node_.kind == Kind::Ground ? view_->model()->children(node_.id).size()
                                                            : view_->model()->parents(node_.id).size());
            const QString line = node_.kind == Kind::Ground
                ? LayerGraphView::tr("holds %n layer(s) from below", nullptr, held)
                : LayerGraphView::tr("holds %n layer(s) from behind", nullptr, held);
            p->drawText(QRectF(b.left() + 10, top + 4, b.width() - 20, b.height() - kHeaderHeight - 8),
                        Qt::AlignLeft | Qt::AlignVCenter,
                        line + QLatin1Char('\n') +
                            (node_.kind == Kind::Ground ? LayerGraphView::tr("horizontal, fixed")
                                                        : LayerGraphView::tr("vertical, fixed · %1").arg(lengthText(0, view_->lengthUnit()))));
            return;
        }
        // Thumbnail well.
        const QRectF well(b.left() + 8, top + 6, 58, 56);
        p->setPen(Qt::NoPen);
        p->setBrush(QColor(30, 32, 36));
        p->drawRoundedRect(well, 3, 3);
        if (!node_.thumbnail.isNull()) {
            QSizeF s = node_.thumbnail.size();
            s.scale(well.size() - QSizeF(4, 4), Qt::KeepAspectRatio);
            const QRectF target(well.center() - QPointF(s.width() / 2, s.height() / 2), s);
            p->setRenderHint(QPainter::SmoothPixmapTransform, true);
            p->drawImage(target, node_.thumbnail);
        }
        const double tx = well.right() + 10, tw = b.right() - 8 - tx;
        p->setPen(kText);
        p->setFont(uiFont(12.5, true));
        p->drawText(QRectF(tx, top + 6, tw, 18), Qt::AlignLeft | Qt::AlignVCenter,
                    LayerGraphView::tr("depth %1").arg(lengthText(node_.distanceMm, view_->lengthUnit())));
        p->setFont(uiFont(LayerGraphView::kSmallestTextPx));
        p->setPen(kTextDim);
        p->drawText(QRectF(tx, top + 25, tw, 16), Qt::AlignLeft | Qt::AlignVCenter,
                    LayerGraphView::tr("area %1").arg(areaText(node_.areaMm2, view_->lengthUnit())));
        QString verdict = LayerGraphView::tr("stability not assessed");
        QColor verdictColour = kTextDim;
        if (node_.rigidity == LayerGraphModel::Rigidity::Rigid) {
            verdict = node_.paperStable ? ruleText(node_.paperRule) : LayerGraphView::tr("rigid by the linkage");
            verdictColour = kRigid.lighter(120);
        } else if (node_.rigidity == LayerGraphModel::Rigidity::NotRigid) {
            verdict = node_.paperStable ? LayerGraphView::tr("moves, though %1").arg(ruleText(node_.paperRule))
                                        : LayerGraphView::tr("not rigid · no rule holds it");
            verdictColour = kNotRigid.lighter(115);
        }
        // What holds it in the card (a glyph, then the words), after the card layer it went into.
        QString held = node_.holdText;
        if (node_.request != HoldRequest::Kind::None)  // the user's choice, and whether the card is built so
            held = node_.holdChosen ? LayerGraphView::tr("%1 (your choice)").arg(held)
                                    : LayerGraphView::tr("%1 (your choice did not hold)").arg(held);
        if (node_.cardLayer != node_.id && node_.cardLayer > 0)
            held = held.isEmpty() ? LayerGraphView::tr("in card layer %1").arg(node_.cardLayer)
                                  : LayerGraphView::tr("in card layer %1, %2").arg(node_.cardLayer).arg(held);
        if (!held.isEmpty()) {
            const QRectF line(tx, top + 42, tw, 16);
            const double gx = line.left() + 5, gy = line.center().y();
            p->save();
            p->setPen(QPen(kTextDim, 1.4));
            switch (node_.hold) {  // ground: a base line; strips: a post; shelf: a step; else none
            case HoldKind::Ground: p->drawLine(QPointF(gx - 5, gy + 5), QPointF(gx + 5, gy + 5)); break;
            case HoldKind::GroundStrip:
            case HoldKind::SupportStrip:
                p->drawLine(QPointF(gx, gy - 5), QPointF(gx, gy + 5));
                p->drawLine(QPointF(gx - 5, gy + 5), QPointF(gx + 5, gy + 5));
                break;
            case HoldKind::Shelf:
                p->drawPolyline(QPolygonF({QPointF(gx - 5, gy + 5), QPointF(gx - 5, gy), QPointF(gx + 5, gy),
                                           QPointF(gx + 5, gy - 5)}));
                break;
            default: break;
            }
            p->restore();
            p->drawText(line.adjusted(14, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter,
                        p->fontMetrics().elidedText(held, Qt::ElideRight, int(line.width() - 14)));
        }
        // The verdict gets the node's full width: the rule's words are the point of it.
        const QRectF strip(b.left() + 1, b.bottom() - 24, b.width() - 2, 23);
        p->setPen(QPen(QColor(30, 32, 36), 1));
        p->drawLine(strip.topLeft(), strip.topRight());
        p->setPen(verdictColour);
        p->drawText(strip.adjusted(9, 0, -8, 0), Qt::AlignLeft | Qt::AlignVCenter,
                    p->fontMetrics().elidedText(verdict, Qt::ElideRight, int(strip.width() - 17)));
    }

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override
    {
        if (change == ItemSelectedHasChanged) update();
        return QGraphicsItem::itemChange(change, value);
    }
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override
    {
        QGraphicsItem::mousePressEvent(event); // Selection, with Ctrl adding to it.
        pressX_ = event->scenePos().x();
        startX_ = pos().x();
        dragging_ = false;
        event->accept();
    }
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override
    {
        // Only the grabbed layer moves, and only sideways: a column is a depth, the height means nothing.
        if (node_.kind != Kind::Layer || !(event->buttons() & Qt::LeftButton)) return;
        const double dx = event->scenePos().x() - pressX_;
        if (!dragging_ && std::abs(dx) < 4) return;
        dragging_ = true;
        setZValue(5);
        setPos(startX_ + dx, pos().y());
        view_->nodeDragged(node_.id, pos().x());
    }
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override
    {
        QGraphicsItem::mouseReleaseEvent(event);
        if (!dragging_) return;
        dragging_ = false;
        setZValue(2);
        view_->nodeDropped(node_.id, pos().x()); // One request per drag, on release.
    }

private:
    LayerGraphView* view_;
    LayerGraphModel::Node node_;
    int rankCount_;
    double height_;
    double pressX_ = 0, startX_ = 0;
    bool dragging_ = false;
};

// ---- edge ----------------------------------------------------------------------------------------

class LayerGraphEdgeItem : public QGraphicsItem {
public:
    LayerGraphEdgeItem(const LayerGraphNodeItem* from, const LayerGraphNodeItem* to, std::vector<QPointF> via)
        : from_(from), to_(to), via_(std::move(via))
    {
        setZValue(1);
        setAcceptHoverEvents(true);
        refresh();
    }
    int from() const { return from_->id(); }
    int to() const { return to_->id(); }
    void setHighlighted(bool on)
    {
        highlighted_ = on;
        setZValue(on ? 1.5 : 1);
        update();
    }
    /// Redraws after a node moved; `direct` skips the dummies, which belong to the old columns.
    void refresh(bool direct = false)
    {
        prepareGeometryChange();
        const QPointF a = from_->outPort(), b = to_->inPort();
        // Through every dummy: straight across the column, S-curves between columns.
        std::vector<QPointF> pts{a};
        for (const QPointF& v : direct ? std::vector<QPointF>{} : via_) {
            pts.emplace_back(v.x() - LayerGraphView::kNodeWidth / 2, v.y());
            pts.emplace_back(v.x() + LayerGraphView::kNodeWidth / 2, v.y());
        }
        pts.push_back(b - QPointF(9, 0)); // Leave room for the arrowhead.
        path_ = QPainterPath(pts.front());
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const QPointF& p = pts[i - 1];
            const QPointF& q = pts[i];
            if (i % 2 == 0 && i + 1 < pts.size()) { // From a dummy's entry to its exit: across the column.
                path_.lineTo(q);
                continue;
            }
            const double dx = std::max(30.0, std::abs(q.x() - p.x()) * 0.5);
            path_.cubicTo(p + QPointF(dx, 0), q - QPointF(dx, 0), q);
        }
        tip_ = b;
        hit_ = QPainterPath();  // stroked when first asked for (a hover, a click): not for every new edge
        bounds_ = path_.boundingRect().united(QRectF(b - QPointF(12, 7), QSizeF(14, 14))).adjusted(-4, -4, 4, 4);
    }
    QRectF boundingRect() const override { return bounds_; }
    QPainterPath shape() const override
    {
        if (hit_.isEmpty()) {
            QPainterPathStroker stroker;
            stroker.setWidth(8);
            hit_ = stroker.createStroke(path_);
        }
        return hit_;
    }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        QColor c = highlighted_ ? kHighlight : kEdge;
        if (!highlighted_ && from_->id() == LayerGraphModel::ground()) c = QColor(150, 130, 100);
        p->setPen(QPen(c, highlighted_ ? 2.4 : 1.6, Qt::SolidLine, Qt::RoundCap));
        p->setBrush(Qt::NoBrush);
        p->drawPath(path_);
        QPainterPath arrow(tip_);
        arrow.lineTo(tip_ + QPointF(-11, -5.5));
        arrow.lineTo(tip_ + QPointF(-11, 5.5));
        arrow.closeSubpath();
        p->setPen(Qt::NoPen);
        p->setBrush(c);
        p->drawPath(arrow);
    }

private:
    const LayerGraphNodeItem* from_;
    const LayerGraphNodeItem* to_;
    std::vector<QPointF> via_;
    QPainterPath path_;
    mutable QPainterPath hit_;
    QPointF tip_;
    QRectF bounds_;
    bool highlighted_ = false;
};

// ---- view ----------------------------------------------------------------------------------------

LayerGraphView::LayerGraphView(QWidget* parent)
    : QGraphicsView(parent), model_(new LayerGraphModel(this)), scene_(new QGraphicsScene(this))
{
    setScene(scene_);
    setRenderHint(QPainter::Antialiasing, true);
    setRenderHint(QPainter::TextAntialiasing, true);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate); // The column highlight spans the view.
    // A graph of many ranks is shown at a readable zoom and scrolled, not shrunk until nothing reads.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setFrameShape(QFrame::NoFrame);
    setMinimumSize(240, 180);
    setFocusPolicy(Qt::StrongFocus);
    const auto action = [this](const QString& text, const char* name, const QList<QKeySequence>& keys,
                               const std::function<void()>& slot) {
        auto* a = new QAction(text, this);
        a->setObjectName(QLatin1String(name));
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);  // the other views keep their own keys
        connect(a, &QAction::triggered, this, slot);
        addAction(a);
        return a;
    };
    zoomIn_ = action(tr("Zoom in"), "graphZoomIn", {QKeySequence::ZoomIn, QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)},
                     [this] { zoomBy(1.25); });
    zoomOut_ = action(tr("Zoom out"), "graphZoomOut", {QKeySequence::ZoomOut, QKeySequence(Qt::Key_Minus)},
                      [this] { zoomBy(1 / 1.25); });
    fitAll_ = action(tr("Fit all"), "graphFitAll", {QKeySequence(Qt::Key_F)}, [this] { fitToGraph(); });
    fitSelection_ = action(tr("Fit selection"), "graphFitSelection", {QKeySequence(Qt::SHIFT | Qt::Key_F)},
                           [this] { fitToSelection(); });
    connect(model_, &LayerGraphModel::graphReset, this, &LayerGraphView::rebuild);
    connect(scene_, &QGraphicsScene::selectionChanged, this, &LayerGraphView::onSelectionChanged);
}

// The scene dies with the view's children and deselects its items on the way: no slot may see that.
LayerGraphView::~LayerGraphView() { disconnect(scene_, nullptr, this, nullptr); }

void LayerGraphView::setLengthUnit(LengthUnit unit)
{
    if (unit == unit_) return;
    unit_ = unit;
    scene_->update();
    viewport()->update();
}

struct GraphPicture {
    LayerGraphModel::Graph graph;
    LayeredLayout drawing;  ///< Of graph's nodes, as LayerGraphView::rebuild lays them out.
    /// Per node, when forecastsMade: the hold forecast its tooltip and menu show (made for the layers
    /// that were not rigid, first or last, and hold their card layer's pixels).
    std::vector<std::optional<HoldForecast>> forecasts;
    bool forecastsMade = false;
    LayoutParams forecastParams;  ///< The connection parameters they were made with.
};

namespace {

LayeredLayout drawingOf(const std::vector<LayerGraphModel::Node>& nodes, const std::vector<LayerGraphModel::Edge>& graphEdges)
{
    std::vector<int> column;
    std::vector<double> height;
    for (const LayerGraphModel::Node& n : nodes) {
        column.push_back(n.rank + 1);  // LayerGraphModel::column
        height.push_back(heightOf(n.kind));
    }
    std::vector<std::pair<int, int>> edges;
    for (const auto& e : graphEdges) edges.emplace_back(e.from, e.to);
    return layoutLayered(column, edges, height, kDummyHeight, kNodeGap);
}

// The card layers under a node, in its restsOn order: the shelves a forecast tries.
std::vector<int> shelvesOf(const LayerGraphModel::Node& nd, const std::vector<LayerGraphModel::Node>& nodes)
{
    std::vector<int> shelves;
    for (int lower : nd.restsOn)
        shelves.push_back(lower >= 0 && static_cast<std::size_t>(lower) < nodes.size() ? nodes[static_cast<std::size_t>(lower)].cardLayer : 0);
    return shelves;
}

} // namespace

std::shared_ptr<const GraphPicture> graphPictureOf(const CardResult& card, const LayoutParams* forecastParams)
{
    auto out = std::make_shared<GraphPicture>();
    out->graph = LayerGraphModel::graphOf(card);
    out->drawing = drawingOf(out->graph.nodes, out->graph.edges);
    if (forecastParams) {
        // The nodes whose tooltips carry a forecast (nodeToolTip): each re-lays the card out, far too slow for the GUI thread.
        const std::vector<LayerGraphModel::Node>& nodes = out->graph.nodes;
        out->forecasts.resize(nodes.size());
        for (const LayerGraphModel::Node& nd : nodes) {
            if (nd.kind != Kind::Layer || nd.cardLayer <= 0 || LayerGraphModel::nodeOfCardLayer(nodes, nd.cardLayer) != nd.id) continue;
            if (nd.initialRigidity != LayerGraphModel::Rigidity::NotRigid && nd.rigidity != LayerGraphModel::Rigidity::NotRigid) continue;
            out->forecasts[static_cast<std::size_t>(nd.id)] = forecastHolds(card.layout, nd.cardLayer, shelvesOf(nd, nodes), *forecastParams);
        }
        out->forecastsMade = true;
        out->forecastParams = *forecastParams;
    }
    return out;
}

void LayerGraphView::setCard(const CardResult& card)
{
    card_.reset();
    picture_.reset();
    hintNode_ = -1;
    forecastNode_ = -1;
    model_->setCard(card);
}

void LayerGraphView::setCard(std::shared_ptr<const CardResult> card)
{
    if (!card) return;
    setCard(card, graphPictureOf(*card));
}

void LayerGraphView::setCard(std::shared_ptr<const CardResult> card, std::shared_ptr<const GraphPicture> picture)
{
    if (!card) return;
    if (!picture) picture = graphPictureOf(*card);
    // The card first: the tooltips made while the graph is rebuilt forecast on it, not on the last one.
    card_ = std::move(card);
    picture_ = std::move(picture);
    hintNode_ = -1;
    forecastNode_ = -1;
    givenDrawing_ = &picture_->drawing;
    model_->setGraph(picture_->graph, &card_->holds);  // graphReset: rebuild draws the picture's drawing
    givenDrawing_ = nullptr;
}

void LayerGraphView::setLayoutParams(const LayoutParams& params)
{
    layoutParams_ = params;
    forecastNode_ = -1;
}

bool LayerGraphView::hasForecast(int node) const
{
    const LayerGraphModel::Node* nd = model_->node(node);
    // Only a layer that is a card layer of its own: a merged one has no patches of its own to hold.
    return card_ && nd && model_->isLayer(node) && nd->cardLayer > 0 && model_->nodeOfCardLayer(nd->cardLayer) == node;
}

HoldForecast LayerGraphView::holdForecast(int node) const
{
    if (node == forecastNode_) return forecast_;
    // Made with the picture under the same parameters: the worker re-laid the card out, not the GUI thread.
    if (picture_ && picture_->forecastsMade && picture_->forecastParams == layoutParams_ && node >= 0
        && static_cast<std::size_t>(node) < picture_->forecasts.size() && picture_->forecasts[static_cast<std::size_t>(node)])
        return *picture_->forecasts[static_cast<std::size_t>(node)];
    HoldForecast f;
    const LayerGraphModel::Node* nd = model_->node(node);
    if (hasForecast(node)) f = forecastHolds(card_->layout, nd->cardLayer, shelvesOf(*nd, model_->nodes()), layoutParams_);
    forecastNode_ = node;
    forecast_ = f;
    return f;
}

std::vector<int> LayerGraphView::rigidityHints(int node)
{
    if (node == hintNode_) return hints_;
    std::vector<int> hints(static_cast<std::size_t>(model_->columnCount()), -1);
    const LayerGraphModel::Node* nd = model_->node(node);
    // Only a layer that is a card layer of its own: a merged one has no patches of its own to move.
    if (card_ && nd && model_->isLayer(node) && nd->cardLayer > 0 && model_->nodeOfCardLayer(nd->cardLayer) == node) {
        std::vector<double> distances;
        std::vector<int> columns;
        for (int c = 1; c + 1 < model_->columnCount(); ++c)
            if (c != model_->column(node)) {
                distances.push_back(model_->distanceOfRank(c - 1));
                columns.push_back(c);
            }
        const std::vector<char> rigid = rigidAtDistances(card_->layout, nd->cardLayer, distances);
        for (std::size_t i = 0; i < columns.size(); ++i) hints[static_cast<std::size_t>(columns[i])] = rigid[i] ? 1 : 0;
    }
    hintNode_ = node;
    hints_ = hints;
    return hints;
}

void LayerGraphView::setLayers(const LayerSet& set, const StabilityReport* stability)
{
    picture_.reset();
    model_->setLayers(set, stability);
}

double LayerGraphView::columnX(int column) { return column * kColumnPitch; }

int LayerGraphView::columnAt(double sceneX) const
{
    const int c = int(std::lround(sceneX / kColumnPitch));
    return std::clamp(c, 0, std::max(0, model_->columnCount() - 1));
}

void LayerGraphView::rebuild()
{
    // Off its scene while the items are replaced: the view is then drawn once with them (SceneUpdates.h).
    replaceSceneItems(this, [&] {
        syncing_ = true;
        scene_->clear();
        nodeItems_.clear();
        edgeItems_.clear();
        selection_.clear();
        syncing_ = false;
        framing_ = Framing::Readable;
        const auto& nodes = model_->nodes();
        // A picture's graph comes with its drawing; any other graph of the model is laid out here.
        layout_ = givenDrawing_ ? *givenDrawing_ : drawingOf(nodes, model_->edges());

        for (const auto& n : nodes) {
            auto* item = new LayerGraphNodeItem(this, n, model_->rankCount());
            const double x = columnX(layout_.column[static_cast<std::size_t>(n.id)]);
            item->homeX = x;
            item->setPos(x, layout_.position[static_cast<std::size_t>(n.id)]);
            item->setToolTip(nodeToolTip(n.id));
            scene_->addItem(item);
            nodeItems_.push_back(item);
        }
        for (const LayeredLayout::Route& r : layout_.routes) {
            std::vector<QPointF> via;
            const int c0 = layout_.column[static_cast<std::size_t>(r.from)];
            for (std::size_t i = 0; i < r.positions.size(); ++i) via.emplace_back(columnX(c0 + 1 + int(i)), r.positions[i]);
            auto* edge = new LayerGraphEdgeItem(nodeItems_[static_cast<std::size_t>(r.from)],
                                                nodeItems_[static_cast<std::size_t>(r.to)], std::move(via));
            const int border = [&] {
                for (const auto& e : model_->edges())
                    if (e.from == r.from && e.to == r.to) return e.sharedBorderPx;
                return 0;
            }();
            edge->setToolTip(
                tr("%1 → %2: shared border %3 px").arg(model_->nodeName(r.from), model_->nodeName(r.to)).arg(border));
            scene_->addItem(edge);
            edgeItems_.push_back(edge);
        }
        graphRect_ = scene_->itemsBoundingRect();
        if (graphRect_.isEmpty()) graphRect_ = QRectF(-100, -100, 200, 200);
        graphRect_ = graphRect_.adjusted(0, -56, 0, 0);  // room above for the column headings
        // Scroll bars span the graph and no more: they show only when the readable zoom needs them.
        scene_->setSceneRect(framedRect());
    });
    frameReadably();
}

QPointF LayerGraphView::nodeCentre(int node) const
{
    if (node < 0 || node >= int(nodeItems_.size())) return {};
    return nodeItems_[static_cast<std::size_t>(node)]->pos();
}

QRectF LayerGraphView::nodeRect(int node) const
{
    if (node < 0 || node >= int(nodeItems_.size())) return {};
    const auto* item = nodeItems_[static_cast<std::size_t>(node)];
    return item->body().translated(item->pos());
}

QString LayerGraphView::nodeToolTip(int node) const
{
    const LayerGraphModel::Node* n = model_->node(node);
    if (!n) return {};
    if (n->kind == Kind::Ground)
        return tr("Ground: the card's lower half, lying flat; layers that reach it stand on it.");
    if (n->kind == Kind::Backdrop)
        return tr("Backdrop: the card's upper half, standing; every layer is in front of it.");
    QString tip = tr("Layer %1: %2 in front of the backdrop (rank %3 of %4), area %5, mean depth %6")
                      .arg(n->id)
                      .arg(lengthText(n->distanceMm, unit_))
                      .arg(n->rank)
                      .arg(model_->rankCount())
                      .arg(areaText(n->areaMm2, unit_))
                      .arg(n->meanDepth, 0, 'f', 3);
    if (n->rigidity == LayerGraphModel::Rigidity::Unknown) return tip + tr("\nStability not assessed.");
    tip += n->rigidity == LayerGraphModel::Rigidity::Rigid ? tr("\nRigid: %1").arg(n->reason)
                                                           : tr("\nNot rigid: %1").arg(n->reason);
    tip += n->paperStable ? tr("\nStable by the paper's %1").arg(ruleText(n->paperRule))
                          : tr("\nNone of the paper's three rules makes it stable");
    if (n->initialRigidity == LayerGraphModel::Rigidity::NotRigid)
        tip += tr("\nBefore the refinement it was not rigid: %1").arg(n->initialReason);
    if ((n->initialRigidity == LayerGraphModel::Rigidity::NotRigid || n->rigidity == LayerGraphModel::Rigidity::NotRigid)
        && hasForecast(node)) {
        const HoldForecast f = holdForecast(node);
        QStringList would;
        for (std::size_t i = 0; i < n->restsOn.size() && i < f.onShelf.size(); ++i)
            if (f.onShelf[i]) would << tr("standing on %1's shelf").arg(model_->nodeName(n->restsOn[i]));
        if (f.byStrip) would << tr("a support strip at its own x");
        tip += would.isEmpty() ? tr("\nForecast on this card: neither a shelf under it nor a strip would hold it by itself.")
                               : tr("\nForecast on this card, these would hold it: %1").arg(QLocale().createSeparatedList(would));
    }
    if (n->cardLayer != n->id && n->cardLayer > 0)
        tip += tr("\nThe refinement made it part of the card's layer %1.").arg(n->cardLayer);
    if (!n->holdText.isEmpty()) tip += tr("\nHeld in the card: %1").arg(n->holdText);
    if (n->request == HoldRequest::Kind::Shelf)
        tip += n->holdChosen ? tr("\nYou chose a shelf for it; the card is built so.")
                             : tr("\nYou chose a shelf for it, but the card does not hold it that way.");
    else if (n->request == HoldRequest::Kind::Strip)
        tip += n->holdChosen ? tr("\nYou chose a support strip for it; the card is built so.")
                             : tr("\nYou chose a support strip for it, but the card does not hold it that way.");
    return tip;
}

void LayerGraphView::selectLayer(int layer)
{
    syncing_ = true;
    scene_->clearSelection();
    selection_.clear();
    if (layer > 0 && layer < int(nodeItems_.size())) {
        auto* item = nodeItems_[static_cast<std::size_t>(layer)];
        item->setSelected(true);
        selection_.push_back(layer);
        ensureVisible(item, 40, 40);
    }
    syncing_ = false;
    refreshHighlights();
}

void LayerGraphView::onSelectionChanged()
{
    if (syncing_) return;
    std::vector<int> now;
    for (auto* item : nodeItems_)
        if (item->isSelected()) now.push_back(item->id());
    // Keep the order of selection: survivors first as they were, newcomers after.
    std::vector<int> ordered;
    for (int id : selection_)
        if (std::find(now.begin(), now.end(), id) != now.end()) ordered.push_back(id);
    for (int id : now)
        if (std::find(ordered.begin(), ordered.end(), id) == ordered.end()) ordered.push_back(id);
    selection_ = ordered;
    refreshHighlights();
    if (selection_.empty())
        emit layerSelected(0);
    else if (selection_.size() == 1 && model_->isLayer(selection_.front()))
        emit layerSelected(selection_.front());
}

void LayerGraphView::refreshHighlights()
{
    for (auto* e : edgeItems_) {
        const bool on = std::find_if(selection_.begin(), selection_.end(),
                                     [&](int id) { return id == e->from() || id == e->to(); }) != selection_.end();
        e->setHighlighted(on);
    }
}

void LayerGraphView::updateEdges(int node, bool direct)
{
    for (auto* e : edgeItems_)
        if (e->from() == node || e->to() == node) e->refresh(direct);
}

void LayerGraphView::nodeDragged(int node, double sceneX)
{
    updateEdges(node, true);
    const int c = columnAt(sceneX);
    const int was = dragColumn_;
    dragColumn_ = c;
    dragAllowed_ = c == model_->column(node) || bool(model_->moveToRank(node, c - 1));
    if (was < 0) rigidityHints(node);  // once per drag: the columns' colours while it lasts
    if (c != was) {
        viewport()->update();
        const int hint = c < static_cast<int>(hints_.size()) ? hints_[static_cast<std::size_t>(c)] : -1;
        if (hint >= 0 && dragAllowed_)
            emit statusMessage(hint ? tr("At rank %1 %2 would stay rigid (judged on the last layout).").arg(c - 1).arg(model_->nodeName(node))
                                    : tr("At rank %1 %2 would move: the refinement would have to repair or merge it.")
                                          .arg(c - 1)
                                          .arg(model_->nodeName(node)));
    }
}

void LayerGraphView::nodeDropped(int node, double sceneX)
{
    dragColumn_ = -1;
    viewport()->update();
    auto* item = nodeItems_[static_cast<std::size_t>(node)];
    const int c = columnAt(sceneX);
    const auto snap = [&](double x, bool direct) {
        item->setPos(x, item->pos().y());
        updateEdges(node, direct);
    };
    if (c == model_->column(node)) {
        snap(item->homeX, false);
        return;
    }
    const LayerGraphModel::EditCheck check = model_->moveToRank(node, c - 1);
    if (!check) {
        snap(item->homeX, false);
        emit statusMessage(check.reason);
        return;
    }
    // Snapped to its new column until the rerun redraws the graph.
    snap(columnX(c), true);
    emit editRequested(check.edit);
}

bool LayerGraphView::requestMove(int node, int rank)
{
    const LayerGraphModel::EditCheck check = model_->moveToRank(node, rank);
    if (!check) {
        emit statusMessage(check.reason);
        return false;
    }
    emit editRequested(check.edit);
    return true;
}

bool LayerGraphView::requestDelete(int node, bool removeFromCard)
{
    const LayerGraphModel::EditCheck check = model_->deleteLayer(node, removeFromCard);
    if (!check) {
        emit statusMessage(check.reason);
        return false;
    }
    emit editRequested(check.edit);
    return true;
}

bool LayerGraphView::requestMerge(int a, int b)
{
    const LayerGraphModel::EditCheck check = model_->mergeLayers(a, b);
    if (!check) {
        emit statusMessage(check.reason);
        return false;
    }
    emit editRequested(check.edit);
    return true;
}

bool LayerGraphView::requestEdit(const LayerGraphModel::EditCheck& check)
{
    if (!check) {
        emit statusMessage(check.reason);
        return false;
    }
    emit editRequested(check.edit);
    return true;
}

void LayerGraphView::addHoldMenu(QMenu& menu, int node)
{
    // The refinement's repairs, offered by hand (GEOMETRY.md "What holds a layer…"): each one a
    // graph edit, so it undoes, saves and replays like the others.
    QMenu* hold = menu.addMenu(tr("Hold this layer"));
    hold->setToolTipsVisible(true);
    const LayerGraphModel::Node* nd = model_->node(node);
    const auto add = [&](QMenu* into, const QString& text, const LayerGraphModel::EditCheck& check, const QString& tip) {
        QAction* a = into->addAction(text, this, [this, check] { requestEdit(check); });
        a->setEnabled(check.accepted);
        a->setToolTip(check.accepted ? tip : check.reason);
        return a;
    };
    // Each repair marked with what it would do, forecast on the last card (no rerun).
    const bool forecast = hasForecast(node);
    const HoldForecast f = holdForecast(node);
    const auto marked = [&](const QString& text, bool holds) {
        return forecast ? (holds ? tr("%1 (would hold it)") : tr("%1 (would not hold it)")).arg(text) : text;
    };
    for (std::size_t i = 0; i < nd->restsOn.size(); ++i) {
        const int lower = nd->restsOn[i];
        add(hold, marked(tr("Stand on %1's shelf").arg(model_->nodeName(lower)), i < f.onShelf.size() && f.onShelf[i]),
            model_->holdOnShelf(node, lower),
            tr("Puts this layer behind %1 and lays out %1's top connection as a shelf that runs back to the "
               "backdrop beside it.")
                .arg(model_->nodeName(lower)));
    }
    if (nd->restsOn.empty()) {
        QAction* none = hold->addAction(tr("Stand on a shelf (no layer under it)"));
        none->setEnabled(false);
    }
    const QString strip = tr("Add a support strip here");
    add(hold, forecast && !f.stripFits ? tr("%1 (no column for it)").arg(strip) : marked(strip, f.byStrip), model_->holdByStrip(node),
        tr("A narrow strip at this layer's distance from its bottom edge down to the ground, in front of "
           "whatever is deeper."));
    QMenu* merge = hold->addMenu(tr("Merge into"));
    merge->setToolTipsVisible(true);
    for (int other = 1; other <= model_->layerCount(); ++other)
        if (other != node && model_->neighbours(node, other))
            add(merge, model_->nodeName(other), model_->mergeLayers(node, other), tr("The two layers become one."));
    merge->setEnabled(!merge->isEmpty());
    hold->addSeparator();
    add(hold, tr("Leave it to the program"), model_->holdAuto(node),
        tr("Drops your choice of what holds this layer and your move of its rank."));
}

void LayerGraphView::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (selection_.size() == 1)
            requestDelete(selection_.front());
        else
            emit statusMessage(tr("Select one layer to delete."));
        event->accept();
        return;
    case Qt::Key_M:
        // The layer selected second joins the one selected first.
        if (selection_.size() == 2)
            requestMerge(selection_[1], selection_[0]);
        else
            emit statusMessage(tr("Select two neighbouring layers (Ctrl+click) to merge them."));
        event->accept();
        return;
    default: break;
    }
    QGraphicsView::keyPressEvent(event);
}

void LayerGraphView::contextMenuEvent(QContextMenuEvent* event)
{
    int node = -1;
    for (QGraphicsItem* item : items(event->pos()))
        if (auto* n = dynamic_cast<LayerGraphNodeItem*>(item)) {
            node = n->id();
            break;
        }
    QMenu menu(this);
    if (node >= 0 && model_->isLayer(node)) {
        if (std::find(selection_.begin(), selection_.end(), node) == selection_.end()) {
            selectLayer(node);
            emit layerSelected(node); // A right click selects as a left click does.
        }
        const auto del = model_->deleteLayer(node);
        QAction* a = menu.addAction(tr("Delete layer"), this, [this, node] { requestDelete(node); });
        a->setEnabled(del.accepted);
        a->setToolTip(del.reason);
        menu.addAction(tr("Remove layer from card"), this, [this, node] { requestDelete(node, true); });
        const int other = selection_.size() == 2 ? (selection_[0] == node ? selection_[1] : selection_[0]) : 0;
        QAction* m = menu.addAction(other ? tr("Merge layers") : tr("Merge layers (select two)"), this,
                                    [this, node, other] { requestMerge(node, other); });
        m->setEnabled(other != 0 && model_->mergeLayers(node, other).accepted);
        QMenu* ranks = menu.addMenu(tr("Move to rank"));
        for (int r = 0; r < model_->rankCount(); ++r) {
            const auto check = model_->moveToRank(node, r);
            QAction* act = ranks->addAction(tr("rank %1 (%2)").arg(r).arg(lengthText(model_->distanceOfRank(r), unit_)),
                                            this, [this, node, r] { requestMove(node, r); });
            act->setEnabled(check.accepted);
        }
        addHoldMenu(menu, node);
        menu.setToolTipsVisible(true);
        menu.addSeparator();
    }
    fitSelection_->setEnabled(!selection_.empty());
    menu.addActions({zoomIn_, zoomOut_, fitAll_, fitSelection_});
    menu.exec(event->globalPos());
}

void LayerGraphView::drawBackground(QPainter* painter, const QRectF& rect)
{
    painter->fillRect(rect, kCanvas);
    // A grid, as node editors have, then the depth columns with headings.
    const auto grid = [&](double step, const QColor& colour) {
        painter->setPen(QPen(colour, 0));
        for (double x = std::floor(rect.left() / step) * step; x < rect.right(); x += step)
            painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
        for (double y = std::floor(rect.top() / step) * step; y < rect.bottom(); y += step)
            painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    };
    grid(24, kGridMinor);
    grid(120, kGridMajor);
    if (nodeItems_.empty()) return;
    const double top = graphRect_.top(), bottom = graphRect_.bottom() + 20;
    const double lod = painter->worldTransform().m11();
    const bool farOut = 12 * lod < 8;  // the headings' words would be under 8 px on screen
    for (int c = 0; c < model_->columnCount(); ++c) {
        const double x = columnX(c);
        const QRectF band(x - kColumnPitch / 2 + 6, top - 8, kColumnPitch - 12, bottom - top + 8);
        QColor fill = c % 2 ? QColor(255, 255, 255, 7) : QColor(255, 255, 255, 13);
        if (dragColumn_ >= 0 && hintNode_ >= 0 && c < static_cast<int>(hints_.size()) && hints_[static_cast<std::size_t>(c)] >= 0)
            fill = hints_[static_cast<std::size_t>(c)] ? kRigidHint : kMovesHint;  // every rank, while dragging
        if (c == dragColumn_) fill = dragAllowed_ && (c >= static_cast<int>(hints_.size()) || hints_[static_cast<std::size_t>(c)] != 0)
                                         ? kAllowed
                                         : kRefused;
        painter->setPen(Qt::NoPen);
        painter->setBrush(fill);
        painter->drawRoundedRect(band, 8, 8);
        if (farOut) {
            // The rank alone, as large as the room above the nodes and the band's width allow (as paintFarOut).
            const QString name = c == 0 ? tr("Ground") : c == model_->columnCount() - 1 ? tr("Backdrop") : tr("r%1").arg(c - 1);
            const QRectF room(band.left() + band.width() * 0.05, top - 24, band.width() * 0.9, 76);
            painter->setPen(kText);
            painter->setFont(fittedFont(name, std::min(room.height() * 0.8, 12.0 / lod), room.width()));
            painter->drawText(room, Qt::AlignCenter, name);
            continue;
        }
        QString head, sub;
        if (c == 0) {
            head = tr("GROUND");
            sub = tr("horizontal");
        } else if (c == model_->columnCount() - 1) {
            head = tr("BACKDROP");
            sub = lengthText(0, unit_);
        } else {
            head = tr("RANK %1").arg(c - 1);
            sub = lengthText(model_->distanceOfRank(c - 1), unit_);
        }
        painter->setPen(kText);
        painter->setFont(uiFont(12, true));
        painter->drawText(QRectF(band.left(), top, band.width(), 20), Qt::AlignCenter, head);
        painter->setPen(kTextDim);
        painter->setFont(uiFont(kSmallestTextPx));
        painter->drawText(QRectF(band.left(), top + 18, band.width(), 18), Qt::AlignCenter, sub);
    }
}

QRectF LayerGraphView::framedRect() const { return graphRect_.adjusted(-24, -28, 24, 20); }

double LayerGraphView::zoom() const { return transform().m11(); }

double LayerGraphView::readableZoom() const
{
    const double ninePointPx = 9.0 * logicalDpiY() / 72.0;
    return ninePointPx / kSmallestTextPx;
}

void LayerGraphView::setZoom(double zoom) { setTransform(QTransform::fromScale(zoom, zoom)); }

void LayerGraphView::frameReadably()
{
    if (graphRect_.isEmpty()) return;
    framing_ = Framing::Readable;
    const QRectF all = framedRect();
    const double fit = std::min(viewport()->width() / all.width(), viewport()->height() / all.height());
    // Fitted when that reads; never below the readable zoom, nor blown up past 1:1 (text is drawn for it).
    const double readable = readableZoom();
    const double z = std::clamp(fit, readable, std::max(1.0, readable));
    setZoom(z);
    // Too big for the view: start where the graph starts, at the ground's column and the ground node.
    const double halfW = viewport()->width() / (2 * z), halfH = viewport()->height() / (2 * z);
    const double groundY = nodeItems_.empty() ? all.center().y() : nodeItems_[LayerGraphModel::ground()]->pos().y();
    centerOn(QPointF(std::min(all.center().x(), all.left() + halfW),
                     all.height() * z <= viewport()->height() ? all.center().y() : std::max(groundY, all.top() + halfH)));
}

void LayerGraphView::fitToGraph()
{
    if (graphRect_.isEmpty()) return;
    framing_ = Framing::All;
    fitInView(framedRect(), Qt::KeepAspectRatio);
    // Never blow a small graph up past 1:1; text is drawn for that scale.
    if (zoom() > 1.0) {
        setZoom(1.0);
        centerOn(graphRect_.center());
    }
}

void LayerGraphView::fitToSelection()
{
    QRectF area;
    for (int node : selection_)
        if (node >= 0 && node < int(nodeItems_.size()))
            area = area.united(nodeItems_[static_cast<std::size_t>(node)]->sceneBoundingRect());
    if (area.isEmpty()) return fitToGraph();
    framing_ = Framing::User;
    area.adjust(-40, -40, 40, 40);
    const double fit = std::min(viewport()->width() / area.width(), viewport()->height() / area.height());
    setZoom(std::min(fit, std::max(1.0, readableZoom())));
    centerOn(area.center());
}

void LayerGraphView::zoomBy(double factor)
{
    const double z = zoom();
    if ((factor > 1 && z > 4) || (factor < 1 && z < 0.05)) return;
    framing_ = Framing::User;
    scale(factor, factor);
}

void LayerGraphView::wheelEvent(QWheelEvent* event)
{
    // Ctrl+wheel zooms about the pointer (the transformation anchor); the plain wheel scrolls.
    if (!(event->modifiers() & Qt::ControlModifier)) return QGraphicsView::wheelEvent(event);
    zoomBy(std::pow(1.0015, event->angleDelta().y()));
    event->accept();
}

void LayerGraphView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (framing_ == Framing::Readable) frameReadably();
    else if (framing_ == Framing::All) fitToGraph();
}

} // namespace origamic::ui
