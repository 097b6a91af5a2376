// The layer-graph editor and the teaching panel on the offscreen platform: the model mirrors the
// core's LayerGraph (hand-painted layers and the bundled bunny's real card), the layered drawing
// keeps columns and finds a crossing-free order where one exists, drags / keys / menus ask for
// exactly the edits the core accepts and refuse the rest with a reason, GraphEditCommand undoes
// and redoes the document's edit list, and the teaching panel explains rules and steps.

#include "ImageChecks.h"
#include "SampleScene.h"
#include "commands/GraphEditCommand.h"
#include "graph/LayerGraphModel.h"
#include "graph/LayeredLayout.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "locale/Lengths.h"
#include "views/LayerGraphView.h"
#include "locale/HoldTexts.h"
#include "views/TeachingPanel.h"

#include "PaintedSegments.h"
#include "TestPaths.h"

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QApplication>
#include <QContextMenuEvent>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QScrollBar>
#include <QTest>
#include <QWheelEvent>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

using origamic::CardResult;
using origamic::GraphEdit;
using origamic::HoldForecast;
using origamic::HoldKind;
using origamic::LayerHold;
using origamic::LayerGraph;
using origamic::LayerSet;
using origamic::ui::LayerGraphModel;
using origamic::ui::LayerGraphView;
using origamic::ui::TeachingPanel;

Q_DECLARE_METATYPE(origamic::GraphEdit)

namespace {

void saveShot(const QImage& img, const QString& name)
{
    QString dir = qEnvironmentVariable("ORIGAMIC_UI_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QStringLiteral(ORIGAMIC_DOCS_IMAGES);
    QDir().mkpath(dir);
    QVERIFY2(img.save(dir + "/" + name), qPrintable("cannot write " + dir + "/" + name));
}

int distinctColours(const QImage& image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    QSet<QRgb> seen;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) seen.insert(row[x] & 0xffffff);
    }
    return int(seen.size());
}

// Four painted layers on a 100 x 100 mm card at 2 px/mm (front view 200 x 100 px):
//   1 (depth 0.2) on the ground, 2 (0.5) on top of it, 3 (0.6) beside both on the ground,
//   4 (0.8) on top of 2. Rank mode: ranks 0, 1, 2, 3.
LayerSet paintedLayers(origamic::ShapeResult* shapeOut = nullptr)
{
    origamic::test::SegmentPainter p(origamic::CardSpec{100, 100, 2});
    p.add(40, 60, 80, 100, 0.2);
    p.add(40, 30, 80, 60, 0.5);
    p.add(80, 40, 120, 100, 0.6);
    p.add(40, 10, 80, 30, 0.8);
    const origamic::ShapeResult shape = p.result();
    if (shapeOut) *shapeOut = shape;
    return origamic::buildLayers(shape, origamic::CardSpec{100, 100, 2}, origamic::LayerParams{});
}

void sendMouse(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons held,
               Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent ev(type, QPointF(at), QPointF(w->mapToGlobal(at)), button, held, mods);
    QApplication::sendEvent(w, &ev);
}

// Presses on a node, drags it horizontally in steps to scene x `toX`, releases.
void dragNode(LayerGraphView& view, int node, double toX, const std::function<void()>& beforeRelease = {})
{
    QWidget* vp = view.viewport();
    const QPointF from = view.nodeCentre(node) + QPointF(0, 20);
    const QPoint start = view.mapFromScene(from);
    sendMouse(vp, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 8; ++i) {
        const QPointF at(from.x() + (toX - from.x()) * i / 8.0, from.y());
        sendMouse(vp, QEvent::MouseMove, view.mapFromScene(at), Qt::NoButton, Qt::LeftButton);
    }
    if (beforeRelease) beforeRelease();
    sendMouse(vp, QEvent::MouseButtonRelease, view.mapFromScene(QPointF(toX, from.y())), Qt::LeftButton, Qt::NoButton);
}

// Red minus green of the view's pixel at a scene point: how red the column band there is tinted.
int redness(LayerGraphView& view, const QPointF& scenePoint)
{
    const QImage img = view.viewport()->grab().toImage();
    const QColor c = img.pixelColor(view.mapFromScene(scenePoint));
    return c.red() - c.green();
}

// Shows hand-made layers at a size where every node is easy to hit, all of them at a readable zoom.
bool showLayers(LayerGraphView& view, const LayerSet& set)
{
    view.resize(1800, 640);
    view.setLayers(set);
    view.show();
    return QTest::qWaitForWindowExposed(&view);
}

void clickNode(LayerGraphView& view, int node, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QTest::mouseClick(view.viewport(), Qt::LeftButton, mods, view.mapFromScene(view.nodeCentre(node) + QPointF(0, 20)));
}

// Crossings counted from drawn positions alone: between neighbouring columns, two segments cross
// when their ends swap order.
int crossingsOf(const origamic::ui::LayeredLayout& lay)
{
    struct Seg {
        int column;
        double a, b;
    };
    std::vector<Seg> segs;
    for (const auto& r : lay.routes) {
        std::vector<double> ys{lay.position[std::size_t(r.from)]};
        ys.insert(ys.end(), r.positions.begin(), r.positions.end());
        ys.push_back(lay.position[std::size_t(r.to)]);
        const int c0 = lay.column[std::size_t(r.from)];
        for (std::size_t i = 0; i + 1 < ys.size(); ++i) segs.push_back({c0 + int(i), ys[i], ys[i + 1]});
    }
    int n = 0;
    for (std::size_t i = 0; i < segs.size(); ++i)
        for (std::size_t j = i + 1; j < segs.size(); ++j)
            if (segs[i].column == segs[j].column) n += (segs[i].a - segs[j].a) * (segs[i].b - segs[j].b) < 0;
    return n;
}

/// Opens the node's context menu as a right click does and hands `look` the menu and its "Hold this
/// layer" submenu (popped up beside its item, the item active), then closes both.
void withHoldMenu(LayerGraphView& view, int node, const std::function<void(QMenu&, QMenu&)>& look)
{
    QTimer::singleShot(0, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu) return;
        QMenu* hold = nullptr;
        for (QAction* a : menu->actions())
            if (a->menu() && a->text() == LayerGraphView::tr("Hold this layer")) {
                hold = a->menu();
                menu->setActiveAction(a);
            }
        if (hold) {
            hold->popup(menu->geometry().topRight() + QPoint(-4, menu->actionGeometry(menu->activeAction()).top()));
            QTest::qWait(50);
            look(*menu, *hold);
            hold->close();
        }
        menu->close();
    });
    const QPoint at = view.mapFromScene(view.nodeCentre(node));
    QContextMenuEvent ev(QContextMenuEvent::Mouse, at, view.viewport()->mapToGlobal(at));
    QApplication::sendEvent(view.viewport(), &ev);
}

/// The texts of "Hold this layer" in the node's context menu.
QStringList holdMenuTexts(LayerGraphView& view, int node)
{
    QStringList offered;
    withHoldMenu(view, node, [&](QMenu&, QMenu& hold) {
        for (QAction* h : hold.actions())
            if (!h->isSeparator()) offered << h->text();
    });
    return offered;
}

} // namespace

class LayerGraphTest : public QObject {
    Q_OBJECT

    CardResult bunny;
    CardResult elephant;

private slots:
    void initTestCase()
    {
        qRegisterMetaType<origamic::GraphEdit>();
        const origamic::Scene scene = origamic::test::bunnySideScene();
        origamic::PipelineParams params = origamic::test::oneCutParams();
        params.maxRefinements = 20;
        bunny = origamic::generateCard(scene, params);
        QVERIFY(bunny.initialLayers.layers.size() >= 3);
        // A richer graph for the pictures: the elephant's first layout, before any refinement,
        // with depths on the longest path (several layers share a rank).
        const auto elephantPath = origamic::test::cgalMesh("elephant.off");
        if (!std::filesystem::exists(elephantPath)) {
            qWarning("%s is missing (Debian package libcgal-demo): the pictures show the bunny", elephantPath.c_str());
            elephant = bunny;
            return;
        }
        origamic::Scene rich;
        rich.models.push_back({origamic::loadMesh(elephantPath), {}});
        origamic::PipelineParams richParams;
        richParams.maxRefinements = 0;
        richParams.shape.cannyHigh = 0.1;
        richParams.shape.cannyLow = 0.04;
        richParams.layers.mode = origamic::DepthMode::LongestPath;
        richParams.layers.searchDepthModes = false;
        elephant = origamic::generateCard(rich, richParams);
        QVERIFY(elephant.initialLayers.layers.size() >= 5);
    }

    void modelMirrorsTheCoreGraph()
    {
        const LayerSet set = paintedLayers();
        QCOMPARE(int(set.layers.size()), 4);
        LayerGraphModel model;
        QSignalSpy reset(&model, &LayerGraphModel::graphReset);
        model.setLayers(set);
        QCOMPARE(reset.count(), 1);
        QCOMPARE(int(model.nodes().size()), 6);
        QCOMPARE(model.backdrop(), 5);
        QCOMPARE(model.rankCount(), 4);
        const LayerGraph core(set);
        std::vector<std::pair<int, int>> edges;
        for (const auto& e : model.edges()) {
            edges.emplace_back(e.from, e.to);
            QCOMPARE(e.sharedBorderPx, core.sharedBorder(e.from, e.to));
        }
        QCOMPARE(edges, core.edges());
        // The drawing's facts: ground under 1 and 3, 2 on 1, 4 on 2 only, every layer before the backdrop.
        for (auto e : std::vector<std::pair<int, int>>{{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {4, 5}})
            QVERIFY2(std::find(edges.begin(), edges.end(), e) != edges.end(),
                     qPrintable(QString("%1->%2").arg(e.first).arg(e.second)));
        QVERIFY(!model.neighbours(1, 4));
        QVERIFY(!model.neighbours(3, 4));
        for (const origamic::Layer& l : set.layers) {
            const auto* n = model.node(l.id);
            QCOMPARE(n->rank, l.rank);
            QCOMPARE(model.column(l.id), l.rank + 1);
            QCOMPARE(n->areaMm2, l.pixelCount / 4.0);
            QCOMPARE(origamic::layerAt(set, {n->anchorMm.x(), n->anchorMm.y()}), l.id);
            QVERIFY(!n->thumbnail.isNull());
            QCOMPARE(n->rigidity, LayerGraphModel::Rigidity::Unknown);
        }
        QCOMPARE(model.column(0), 0);
        QCOMPARE(model.column(5), 5);
    }

    void modelChecksEditsLikeTheCore()
    {
        origamic::ShapeResult shape;
        const LayerSet set = paintedLayers(&shape);
        LayerGraphModel model;
        model.setLayers(set);
        // Layer 4 (rank 3) hangs from layer 2 (rank 1): rank 2 keeps the order, 1 clashes, 0 inverts.
        const auto ok = model.moveToRank(4, 2);
        QVERIFY(ok.accepted);
        QCOMPARE(ok.edit.kind, GraphEdit::Kind::MoveToRank);
        QCOMPARE(ok.edit.rank, 2);
        const LayerSet moved = origamic::buildLayers(shape, set.card, origamic::LayerParams{}, {ok.edit});
        QCOMPARE(moved.layers[3].rank, 2); // the core applies it: same layer, new rank, no refusal
        QVERIFY(std::none_of(moved.notes.begin(), moved.notes.end(),
                             [](const auto& n) { return n.message.find("refused") != std::string::npos; }));

        const auto clash = model.moveToRank(4, 1);
        QVERIFY(!clash.accepted);
        QVERIFY2(clash.reason.contains("share rank 1") && clash.reason.contains("layer 2"), qPrintable(clash.reason));
        // The core refuses the same edit, for the same reason.
        GraphEdit e = ok.edit;
        e.rank = 1;
        const LayerSet refused = origamic::buildLayers(shape, set.card, origamic::LayerParams{}, {e});
        QCOMPARE(refused.layers[3].rank, 3);
        const auto invert = model.moveToRank(4, 0);
        QVERIFY(!invert.accepted);
        QVERIFY2(invert.reason.contains("invert"), qPrintable(invert.reason));
        QVERIFY(model.moveToRank(1, 2).reason.contains("layer 2")); // 1 must stay in front of 2
        QVERIFY(model.moveToRank(4, 4).reason.contains("outside 0..3"));
        QVERIFY(!model.moveToRank(0, 1).accepted);
        QVERIFY(!model.moveToRank(5, 1).accepted);

        QVERIFY(!model.deleteLayer(0).accepted);
        QVERIFY(model.deleteLayer(0).reason.contains("ground"));
        QVERIFY(!model.deleteLayer(5).accepted);
        QVERIFY(model.deleteLayer(5).reason.contains("backdrop"));
        const auto del = model.deleteLayer(3);
        QVERIFY(del.accepted);
        QCOMPARE(origamic::layerAt(set, del.edit.anchorMm), 3);

        const auto merge = model.mergeLayers(2, 1);
        QVERIFY(merge.accepted);
        QCOMPARE(origamic::layerAt(set, merge.edit.anchorMm), 2);
        QCOMPARE(origamic::layerAt(set, merge.edit.otherMm), 1);
        const auto far = model.mergeLayers(1, 4);
        QVERIFY(!far.accepted);
        QVERIFY2(far.reason.contains("not neighbours"), qPrintable(far.reason));
        QVERIFY(!model.mergeLayers(0, 1).accepted);
        QVERIFY(!model.mergeLayers(2, 2).accepted);
    }

    void layeredLayoutKeepsColumnsAndUntangles()
    {
        // A tree whose ids are scrambled so the first order crosses: 0 → {1, 2}, 1 → {4, 6}, 2 → {3, 5},
        // plus a long edge 0 → 7 through two columns, and 3, 4, 5, 6 → 7 at the end.
        const std::vector<int> column{0, 1, 1, 2, 2, 2, 2, 3};
        const std::vector<std::pair<int, int>> edges{{0, 1}, {0, 2}, {1, 4}, {1, 6}, {2, 3}, {2, 5},
                                                     {0, 7}, {3, 7}, {4, 7}, {5, 7}, {6, 7}};
        const std::vector<double> heights(column.size(), 10.0);
        const auto lay = origamic::ui::layoutLayered(column, edges, heights, 2.0, 4.0);
        QCOMPARE(lay.column, column);
        QCOMPARE(crossingsOf(lay), 0);
        QCOMPARE(lay.crossings, 0);
        QCOMPARE(int(lay.routes[6].positions.size()), 2);
        // No two nodes of a column overlap.
        for (std::size_t a = 0; a < column.size(); ++a)
            for (std::size_t b = a + 1; b < column.size(); ++b)
                if (column[a] == column[b]) QVERIFY(std::abs(lay.position[a] - lay.position[b]) >= 14.0 - 1e-9);

        // K(3,3)-like pair of columns has crossings whatever the order: reported honestly.
        const auto k33 = origamic::ui::layoutLayered(
            {0, 0, 0, 1, 1, 1}, {{0, 3}, {0, 4}, {0, 5}, {1, 3}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {2, 5}},
            std::vector<double>(6, 10.0), 2.0, 4.0);
        QCOMPARE(k33.crossings, crossingsOf(k33));
        QVERIFY(k33.crossings > 0);
    }

    void viewPutsNodesInRankColumns()
    {
        const LayerSet set = paintedLayers();
        LayerGraphView view;
        QVERIFY(showLayers(view, set));
        for (const auto& n : view.model()->nodes())
            QCOMPARE(view.nodeCentre(n.id).x(), LayerGraphView::columnX(view.model()->column(n.id)));
        QCOMPARE(crossingsOf(view.layeredLayout()), view.layeredLayout().crossings);
        // Nodes never overlap.
        for (const auto& a : view.model()->nodes())
            for (const auto& b : view.model()->nodes())
                if (a.id < b.id) QVERIFY(!view.nodeRect(a.id).intersects(view.nodeRect(b.id)));
    }

    void manyLayersStayReadableAndScroll()
    {
        // Twelve strips stacked from the ground up, each deeper than the one below: twelve ranks.
        origamic::test::SegmentPainter p(origamic::CardSpec{100, 100, 2});
        for (int i = 0; i < 12; ++i) p.add(40, 100 - 8 * (i + 1), 120, 100 - 8 * i, 0.05 + 0.075 * i);
        const LayerSet set = origamic::buildLayers(p.result(), origamic::CardSpec{100, 100, 2}, origamic::LayerParams{});
        LayerGraphView view;
        view.resize(900, 300);  // the dock's share of a laptop screen
        view.setLayers(set);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QCOMPARE(view.model()->layerCount(), 12);
        QVERIFY2(view.model()->columnCount() >= 12, qPrintable(QString::number(view.model()->columnCount())));
        // The smallest node text, as drawn at the view's zoom, in points on this screen.
        const auto textPt = [&] { return LayerGraphView::kSmallestTextPx * view.zoom() * 72.0 / view.logicalDpiY(); };
        QVERIFY2(textPt() >= 9.0 - 1e-9, qPrintable(QString::number(textPt())));
        saveShot(view.grab().toImage(), QStringLiteral("layer-graph-12-layers.png"));
        const QRect node = view.mapFromScene(view.nodeRect(1)).boundingRect();
        QVERIFY2(node.height() >= 100, qPrintable(QString::number(node.height())));
        // Too wide for the dock: a scroll bar reaches the rest, starting from the ground's column.
        QVERIFY(view.horizontalScrollBar()->isVisible());
        QVERIFY(view.horizontalScrollBar()->maximum() > 0);
        QVERIFY(view.viewport()->rect().contains(view.mapFromScene(view.nodeCentre(view.model()->ground()))));
        // The plain wheel scrolls, Ctrl+wheel zooms.
        const double readable = view.zoom();
        const QPoint mid = view.viewport()->rect().center();
        const auto wheel = [&](Qt::KeyboardModifiers mods, int dy) {
            QWheelEvent ev(QPointF(mid), QPointF(view.viewport()->mapToGlobal(mid)), QPoint(), QPoint(0, dy), Qt::NoButton,
                           mods, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view.viewport(), &ev);
        };
        wheel(Qt::NoModifier, -120);
        QCOMPARE(view.zoom(), readable);
        wheel(Qt::ControlModifier, 120);
        QVERIFY(view.zoom() > readable);
        view.zoomOutAction()->trigger();
        view.zoomOutAction()->trigger();
        QVERIFY(view.zoom() < readable);
        // A zoom of the user's own survives a resize; the +/- keys work in the view.
        const double chosen = view.zoom();
        view.resize(1000, 320);
        QCOMPARE(view.zoom(), chosen);
        view.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&view));
        view.setFocus();
        QTest::keyClick(&view, Qt::Key_Plus);
        QVERIFY(view.zoom() > chosen);
        // Fit all: the whole graph in view, an overview whatever its text size.
        view.fitAllAction()->trigger();
        const QRect all = view.mapFromScene(view.nodeRect(view.model()->ground()).united(
                                                view.nodeRect(view.model()->backdrop())))
                              .boundingRect();
        QVERIFY2(view.viewport()->rect().contains(all), qPrintable(QStringLiteral("%1 %2").arg(all.left()).arg(all.right())));
        // So far out the node's words would be under 8 px: its number is drawn instead, large enough to read.
        QVERIFY2(13 * view.zoom() < 8, qPrintable(QString::number(view.zoom())));
        const QImage overview = view.viewport()->grab().toImage();
        saveShot(overview, QStringLiteral("layer-graph-fit-all.png"));
        const QRect seventh = view.mapFromScene(view.nodeRect(7)).boundingRect() & overview.rect();
        QVERIFY2(origamic::test::countNear(overview.copy(seventh), QColor(222, 226, 232), 40) > 12, "the far-out node shows its number");
        // And each column its rank above the nodes, not a heading too small to read.
        double nodesTop = view.nodeRect(view.model()->ground()).top();
        for (const auto& n : view.model()->nodes()) nodesTop = std::min(nodesTop, view.nodeRect(n.id).top());
        const double x = LayerGraphView::columnX(3);
        const QRect heading = view.mapFromScene(QRectF(x - LayerGraphView::kColumnPitch / 2, nodesTop - 84,
                                                       LayerGraphView::kColumnPitch, 80)).boundingRect() & overview.rect();
        QVERIFY2(origamic::test::countNear(overview.copy(heading), QColor(222, 226, 232), 40) > 12, "the far-out column shows its rank");
        // Fit selection: the chosen layer, large enough to read again.
        view.selectLayer(7);
        view.fitSelectionAction()->trigger();
        QVERIFY(view.viewport()->rect().contains(view.mapFromScene(view.nodeRect(7)).boundingRect()));
        QVERIFY2(textPt() >= 9.0 - 1e-9, qPrintable(QString::number(textPt())));
    }

    void dragAsksForMoveToRank()
    {
        const LayerSet set = paintedLayers();
        LayerGraphView view;
        QVERIFY(showLayers(view, set));
        QSignalSpy edits(&view, &LayerGraphView::editRequested);
        QSignalSpy status(&view, &LayerGraphView::statusMessage);

        // Layer 4 from column 4 (rank 3) to column 3 (rank 2): one request, on release, snapped.
        dragNode(view, 4, LayerGraphView::columnX(3) + 30);
        QCOMPARE(edits.count(), 1);
        QCOMPARE(status.count(), 0);
        const GraphEdit e = edits.at(0).at(0).value<GraphEdit>();
        QCOMPARE(e.kind, GraphEdit::Kind::MoveToRank);
        QCOMPARE(e.rank, 2);
        QCOMPARE(origamic::layerAt(set, e.anchorMm), 4);
        QCOMPARE(view.nodeCentre(4).x(), LayerGraphView::columnX(3));

        // Layer 2 to rank 3 would put it behind layers 3 and 4 that it holds: refused, snapped back.
        view.setLayers(set);
        // While dragged over the refusing column, the column glows red; after the drop it does not.
        const QPointF band(LayerGraphView::columnX(4) + 122, view.nodeRect(4).top() - 10);
        int during = 0;
        dragNode(view, 2, LayerGraphView::columnX(4) - 20, [&] { during = redness(view, band); });
        const int after = redness(view, band);
        QVERIFY2(during > after + 15, qPrintable(QString("%1 vs %2").arg(during).arg(after)));
        QCOMPARE(edits.count(), 1);
        QCOMPARE(status.count(), 1);
        QVERIFY2(status.at(0).at(0).toString().contains("invert"), qPrintable(status.at(0).at(0).toString()));
        QCOMPARE(view.nodeCentre(2).x(), LayerGraphView::columnX(2));

        // Dropped back on its own column: nothing asked, nothing said.
        dragNode(view, 3, LayerGraphView::columnX(3) + 40);
        QCOMPARE(edits.count(), 1);
        QCOMPARE(status.count(), 1);
    }

    void keysDeleteAndMerge()
    {
        const LayerSet set = paintedLayers();
        LayerGraphView view;
        QVERIFY(showLayers(view, set));
        QSignalSpy edits(&view, &LayerGraphView::editRequested);
        QSignalSpy status(&view, &LayerGraphView::statusMessage);
        QSignalSpy selected(&view, &LayerGraphView::layerSelected);

        // The ground cannot be deleted.
        clickNode(view, 0);
        QCOMPARE(view.selectedNodes(), std::vector<int>{0});
        QTest::keyClick(&view, Qt::Key_Delete);
        QCOMPARE(edits.count(), 0);
        QCOMPARE(status.count(), 1);
        QVERIFY(status.at(0).at(0).toString().contains("ground"));

        // Layer 1, then Ctrl+layer 2, M: layer 2 joins layer 1.
        clickNode(view, 1);
        QCOMPARE(selected.last().at(0).toInt(), 1);
        clickNode(view, 2, Qt::ControlModifier);
        QCOMPARE(view.selectedNodes(), (std::vector<int>{1, 2}));
        QTest::keyClick(&view, Qt::Key_M);
        QCOMPARE(edits.count(), 1);
        const GraphEdit m = edits.at(0).at(0).value<GraphEdit>();
        QCOMPARE(m.kind, GraphEdit::Kind::Merge);
        QCOMPARE(origamic::layerAt(set, m.anchorMm), 2);
        QCOMPARE(origamic::layerAt(set, m.otherMm), 1);

        // Layers 1 and 4 share no border: refused.
        clickNode(view, 1);
        clickNode(view, 4, Qt::ControlModifier);
        QTest::keyClick(&view, Qt::Key_M);
        QCOMPARE(edits.count(), 1);
        QVERIFY(status.last().at(0).toString().contains("not neighbours"));

        // Delete on a layer asks for a Delete edit of that layer.
        clickNode(view, 3);
        QTest::keyClick(&view, Qt::Key_Delete);
        QCOMPARE(edits.count(), 2);
        const GraphEdit d = edits.at(1).at(0).value<GraphEdit>();
        QCOMPARE(d.kind, GraphEdit::Kind::Delete);
        QCOMPARE(origamic::layerAt(set, d.anchorMm), 3);

        // selectLayer syncs without echoing layerSelected.
        const int before = selected.count();
        view.selectLayer(4);
        QCOMPARE(view.selectedNodes(), std::vector<int>{4});
        QCOMPARE(selected.count(), before);
    }

    void contextMenuOffersTheChecks()
    {
        const LayerSet set = paintedLayers();
        LayerGraphView view;
        QVERIFY(showLayers(view, set));
        QSignalSpy edits(&view, &LayerGraphView::editRequested);
        // Opens the menu on a node; `pick` runs while it is open and returns the action to trigger
        // there (the menu and its actions die when it closes). True when an action was triggered.
        const auto openMenu = [&](int node, std::function<QAction*(QMenu*)> pick) {
            bool triggered = false;
            QTimer::singleShot(0, [&] {
                auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
                if (!menu) return;
                if (QAction* chosen = pick(menu)) {
                    chosen->trigger();
                    triggered = true;
                }
                menu->close();
            });
            const QPoint at = view.mapFromScene(view.nodeCentre(node) + QPointF(0, 20));
            QContextMenuEvent ev(QContextMenuEvent::Mouse, at, view.viewport()->mapToGlobal(at));
            QApplication::sendEvent(view.viewport(), &ev);
            return triggered;
        };
        const auto find = [](QMenu* menu, const QString& text) -> QAction* {
            for (QAction* a : menu->actions())
                if (a->text() == text) return a;
            return nullptr;
        };

        // Layer 4's ranks: 2 is allowed, 0 (in front of layer 2) and 1 (layer 2's own) are not.
        std::map<int, bool> enabled;
        const bool moved = openMenu(4, [&](QMenu* menu) -> QAction* {
            QAction* sub = find(menu, LayerGraphView::tr("Move to rank"));
            if (!sub || !sub->menu()) return nullptr;
            QAction* two = nullptr;
            for (QAction* a : sub->menu()->actions()) {
                enabled[int(enabled.size())] = a->isEnabled();
                if (a->text().startsWith("rank 2")) two = a;
            }
            return two;
        });
        QVERIFY(moved);
        QCOMPARE(enabled, (std::map<int, bool>{{0, false}, {1, false}, {2, true}, {3, false}}));
        QCOMPARE(edits.count(), 1);
        QCOMPARE(edits.at(0).at(0).value<GraphEdit>().rank, 2);
        QCOMPARE(view.selectedNodes(), std::vector<int>{4}); // the right click selected it

        // Layers 1 and 2 selected: "Merge layers" on 2 merges 2 into 1.
        clickNode(view, 1);
        clickNode(view, 2, Qt::ControlModifier);
        QVERIFY(openMenu(2, [&](QMenu* menu) { return find(menu, LayerGraphView::tr("Merge layers")); }));
        QCOMPARE(edits.count(), 2);
        const GraphEdit m = edits.at(1).at(0).value<GraphEdit>();
        QCOMPARE(m.kind, GraphEdit::Kind::Merge);
        QCOMPARE(origamic::layerAt(set, m.anchorMm), 2);
        QCOMPARE(origamic::layerAt(set, m.otherMm), 1);
    }

    void emptyCardDrawsGroundAndBackdrop()
    {
        LayerGraphView view;
        view.resize(600, 400);
        view.setCard(CardResult{});
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QCOMPARE(int(view.model()->nodes().size()), 2);
        QVERIFY(view.model()->edges().empty());
        QVERIFY(!view.model()->deleteLayer(1).accepted);
        QVERIFY(!view.grab().toImage().isNull());
    }

    void commandUndoesAndRedoes()
    {
        std::vector<GraphEdit> edits;
        GraphEdit first;
        first.kind = GraphEdit::Kind::Delete;
        first.anchorMm = {1, 2};
        edits.push_back(first); // an edit made before this one stays put
        int reruns = 0;
        GraphEdit move;
        move.kind = GraphEdit::Kind::MoveToRank;
        move.anchorMm = {12, 30.5};
        move.rank = 2;
        GraphEdit merge;
        merge.kind = GraphEdit::Kind::Merge;
        merge.anchorMm = {3, 4};
        merge.otherMm = {5, 6};
        QUndoStack stack;
        stack.push(new origamic::ui::GraphEditCommand(edits, move, [&] { ++reruns; }));
        QCOMPARE(int(edits.size()), 2);
        QVERIFY(origamic::ui::GraphEditCommand::sameEdit(edits[1], move));
        QCOMPARE(reruns, 1);
        QVERIFY2(stack.text(0).contains("rank 2") && stack.text(0).contains("(12.0, 30.5) mm"),
                 qPrintable(stack.text(0)));
        stack.push(new origamic::ui::GraphEditCommand(edits, merge, [&] { ++reruns; }));
        QCOMPARE(int(edits.size()), 3);
        QVERIFY(stack.text(1).startsWith("Merge"));
        stack.undo();
        QCOMPARE(int(edits.size()), 2);
        QVERIFY(origamic::ui::GraphEditCommand::sameEdit(edits[1], move));
        QCOMPARE(reruns, 3);
        stack.undo();
        QCOMPARE(int(edits.size()), 1);
        QVERIFY(origamic::ui::GraphEditCommand::sameEdit(edits[0], first));
        QCOMPARE(reruns, 4);
        stack.redo();
        stack.redo();
        QCOMPARE(int(edits.size()), 3);
        QVERIFY(origamic::ui::GraphEditCommand::sameEdit(edits[2], merge));
        QCOMPARE(reruns, 6);
    }

    void realCardsGraphAndScreenshot()
    {
        for (const CardResult* card : {&bunny, &elephant}) {
            LayerGraphView view;
            view.resize(1320, 800);
            view.setCard(*card);
            view.show();
            QVERIFY(QTest::qWaitForWindowExposed(&view));
            const LayerGraphModel& model = *view.model();
            const LayerSet& set = card->initialLayers;
            QCOMPARE(model.layerCount(), int(set.layers.size()));
            const LayerGraph core(set);
            std::vector<std::pair<int, int>> edges;
            for (const auto& e : model.edges()) edges.emplace_back(e.from, e.to);
            QCOMPARE(edges, core.edges());
            std::map<int, const origamic::LayerStability*> verdict;
            for (const auto& s : card->stability.layers) verdict[s.layer] = &s;
            for (int id = 1; id <= model.layerCount(); ++id) {
                const auto* n = model.node(id);
                QVERIFY(n->cardLayer >= 1);
                QVERIFY(verdict.count(n->cardLayer));
                QCOMPARE(n->rigidity == LayerGraphModel::Rigidity::Rigid, verdict[n->cardLayer]->rigid);
                QCOMPARE(view.nodeCentre(id).x(), LayerGraphView::columnX(n->rank + 1));
                QVERIFY(view.nodeToolTip(id).contains(QString::fromStdString(verdict[n->cardLayer]->reason)));
                // What holds its card layer, as the refinement's report says, in the node and its tip.
                const auto hold = std::find_if(card->holds.begin(), card->holds.end(),
                                               [&](const origamic::LayerHold& h) { return h.layer == n->cardLayer; });
                QVERIFY(hold != card->holds.end());
                QCOMPARE(int(n->hold), int(hold->kind));
                QCOMPARE(n->holdText, LayerGraphModel::holdSummary(*hold));
                QVERIFY(!n->holdText.isEmpty());
                QVERIFY(view.nodeToolTip(id).contains(n->holdText));
            }
            for (const auto& a : model.nodes())
                for (const auto& b : model.nodes())
                    if (a.id < b.id) QVERIFY(!view.nodeRect(a.id).intersects(view.nodeRect(b.id)));
            QCOMPARE(crossingsOf(view.layeredLayout()), view.layeredLayout().crossings);
            if (card != &elephant) continue;
            // The picture: a not-rigid layer selected, its edges lit.
            int pick = 1;
            for (int id = 1; id <= model.layerCount(); ++id)
                if (model.node(id)->rigidity == LayerGraphModel::Rigidity::NotRigid) pick = id;
            view.selectLayer(pick);
            const QImage shot = view.grab().toImage();
            QVERIFY(distinctColours(shot) > 200);
            saveShot(shot, QStringLiteral("layer-graph.png"));
        }
    }

    void lengthsFollowTheUnitSetting()
    {
        LayerGraphView view;
        view.resize(900, 500);
        view.setCard(bunny);
        const auto* n = view.model()->node(1);
        QVERIFY(n);
        QVERIFY2(view.nodeToolTip(1).contains(QStringLiteral("%1 mm in front").arg(n->distanceMm, 0, 'f', 1)),
                 qPrintable(view.nodeToolTip(1)));
        QVERIFY(view.nodeToolTip(1).contains(QStringLiteral(" mm²")));
        view.setLengthUnit(origamic::ui::LengthUnit::Inches);
        const QString tip = view.nodeToolTip(1);
        QVERIFY2(tip.contains(QStringLiteral("%1 in in front").arg(n->distanceMm / 25.4, 0, 'f', 2)), qPrintable(tip));
        QVERIFY2(tip.contains(QStringLiteral(" in²")) && !tip.contains(QStringLiteral("mm")), qPrintable(tip));
        QCOMPARE(origamic::ui::lengthText(25.4, origamic::ui::LengthUnit::Inches), QStringLiteral("1.00 in"));
        QCOMPARE(origamic::ui::areaText(645.16, origamic::ui::LengthUnit::Inches), QStringLiteral("1.00 in²"));
        QCOMPARE(origamic::ui::areaText(289.4, origamic::ui::LengthUnit::Millimetres), QStringLiteral("289 mm²"));
    }

    void holdMenuPictureShowsTheRepairsOffered()
    {
        // The picture of "Hold this layer" open on a real card's node, as a right click shows it,
        // each repair marked with the forecast on that card.
        LayerGraphView view;
        view.resize(1000, 560);
        view.setCard(std::make_shared<const CardResult>(bunny));
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.fitToGraph();
        const LayerGraphModel& model = *view.model();
        int node = 0;
        for (int id = 1; id <= model.layerCount() && !node; ++id)
            if (!model.node(id)->restsOn.empty() && model.holdByStrip(id) && view.hasForecast(id)) node = id;
        QVERIFY2(node, "no layer of the bunny is a card layer of its own, rests on another and could take a strip");
        view.selectLayer(node);
        const QStringList offered = holdMenuTexts(view, node);
        QImage shot;
        withHoldMenu(view, node, [&](QMenu& menu, QMenu& hold) {
            const QImage graph = view.grab().toImage();
            // Drawn where a wide screen shows them: the submenu right of its item, on a canvas wide
            // enough for its longest entry.
            const QPoint menuAt = view.mapFromGlobal(menu.geometry().topLeft());
            const QPoint holdAt = menuAt + QPoint(menu.width() - 4, menu.actionGeometry(menu.activeAction()).top());
            const QImage holdShot = hold.grab().toImage();
            shot = QImage(std::max(graph.width(), holdAt.x() + holdShot.width() + 8), graph.height(), graph.format());
            shot.fill(graph.pixel(0, 0));
            QPainter p(&shot);
            p.drawImage(0, 0, graph);
            p.drawImage(menuAt, menu.grab().toImage());
            p.drawImage(holdAt, holdShot);
        });
        QVERIFY(!shot.isNull());
        const auto offers = [&](const QString& repair) {
            return std::any_of(offered.begin(), offered.end(), [&](const QString& t) { return t.startsWith(repair + " ("); });
        };
        QVERIFY2(offers(LayerGraphView::tr("Add a support strip here")), qPrintable(offered.join(" | ")));
        QVERIFY(offered.contains(LayerGraphView::tr("Leave it to the program")));
        QVERIFY(offered.contains(LayerGraphView::tr("Merge into")));
        const QString shelf = LayerGraphView::tr("Stand on %1's shelf").arg(model.nodeName(model.node(node)->restsOn.front()));
        QVERIFY2(offers(shelf), qPrintable(offered.join(" | ")));
        saveShot(shot, QStringLiteral("layer-graph-hold-menu.png"));
    }

    void holdMenuMarksWhatTheForecastHolds()
    {
        // Each repair of "Hold this layer" says whether it would hold the layer, forecast on the card
        // shown (core's forecastHolds), and the tooltip of a layer unstable before the refinement
        // names those that would; a strip the forecast says holds does hold it when chosen and rerun.
        LayerGraphView view;
        view.resize(1000, 560);
        view.setCard(std::make_shared<const CardResult>(bunny));
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const LayerGraphModel& model = *view.model();
        const auto shelvesOf = [&](int id) {
            std::vector<int> shelves;
            for (int lower : model.node(id)->restsOn) shelves.push_back(model.node(lower)->cardLayer);
            return shelves;
        };
        int node = 0;
        HoldForecast expected;
        for (int id = 1; id <= model.layerCount() && !node; ++id) {
            const LayerGraphModel::Node* n = model.node(id);
            if (!view.hasForecast(id) || n->restsOn.empty() || n->initialRigidity != LayerGraphModel::Rigidity::NotRigid
                || !model.holdByStrip(id))
                continue;
            expected = origamic::forecastHolds(bunny.layout, n->cardLayer, shelvesOf(id), origamic::LayoutParams{});
            if (expected.byStrip) node = id;
        }
        QVERIFY2(node, "no layer of the bunny was unstable at first, rests on another and would stand on a strip");
        QVERIFY(!view.hasForecast(0) && !view.hasForecast(model.layerCount() + 1));  // the ground and the backdrop
        const LayerGraphModel::Node* n = model.node(node);

        const QStringList offered = holdMenuTexts(view, node);
        const auto marked = [](const QString& text, bool holds) {
            return (holds ? LayerGraphView::tr("%1 (would hold it)") : LayerGraphView::tr("%1 (would not hold it)")).arg(text);
        };
        for (std::size_t i = 0; i < n->restsOn.size(); ++i) {
            const QString shelf = marked(LayerGraphView::tr("Stand on %1's shelf").arg(model.nodeName(n->restsOn[i])),
                                         expected.onShelf[i]);
            QVERIFY2(offered.contains(shelf), qPrintable(shelf + " not in " + offered.join(" | ")));
        }
        QVERIFY2(offered.contains(marked(LayerGraphView::tr("Add a support strip here"), true)), qPrintable(offered.join(" | ")));
        QVERIFY(offered.contains(LayerGraphView::tr("Leave it to the program")));  // not a repair: no mark

        const QString tip = view.nodeToolTip(node);
        QVERIFY2(tip.contains(LayerGraphView::tr("\nBefore the refinement it was not rigid: %1").arg(n->initialReason)), qPrintable(tip));
        QVERIFY2(tip.contains(LayerGraphView::tr("a support strip at its own x")), qPrintable(tip));

        // The rerun with that strip chosen: the layer stands on it, and the card is rigid.
        origamic::PipelineParams params = origamic::test::oneCutParams();
        params.maxRefinements = 20;
        params.edits = {model.holdByStrip(node).edit};
        const CardResult rerun = origamic::generateCard(origamic::test::bunnySideScene(), params);
        QVERIFY2(rerun.rigid(), rerun.failure.c_str());
        const int layer = origamic::layerAt(rerun.layout.layers, {n->anchorMm.x(), n->anchorMm.y()});
        const auto h = std::find_if(rerun.holds.begin(), rerun.holds.end(), [&](const LayerHold& x) { return x.layer == layer; });
        QVERIFY(h != rerun.holds.end());
        QVERIFY2(h->chosen && h->rigid, h->describe().c_str());
        QVERIFY(h->kind == HoldKind::GroundStrip || h->kind == HoldKind::SupportStrip);
    }

    void dragHintsColourEveryRankByRigidity()
    {
        // A real card: while a layer is dragged, each rank column is tinted by whether the last
        // layout, rebuilt with the layer at that rank's distance, keeps it rigid.
        for (const CardResult* card : {&bunny, &elephant}) {
            LayerGraphView view;
            view.resize(1320, 800);
            view.setCard(std::make_shared<const CardResult>(*card));
            view.show();
            QVERIFY(QTest::qWaitForWindowExposed(&view));
            const LayerGraphModel& model = *view.model();
            int node = 0, rigidColumn = -1, movingColumn = -1;
            for (int id = 1; id <= model.layerCount() && !node; ++id) {
                const std::vector<int> hints = view.rigidityHints(id);
                QCOMPARE(hints.front(), -1);  // the ground
                QCOMPARE(hints.back(), -1);   // the backdrop
                QCOMPARE(hints[static_cast<std::size_t>(model.column(id))], -1);  // where it is
                int r = -1, m = -1;
                for (int c = 1; c + 1 < model.columnCount(); ++c) {
                    if (hints[static_cast<std::size_t>(c)] == 1 && r < 0) r = c;
                    if (hints[static_cast<std::size_t>(c)] == 0 && m < 0) m = c;
                }
                if (r >= 0 && m >= 0) {
                    node = id;
                    rigidColumn = r;
                    movingColumn = m;
                }
            }
            if (!node) continue;  // every layer of this card is rigid at every rank, or at none
            view.fitToGraph();  // every column in the picture
            // Off every node, low in each band: how red the two columns are while the drag lasts.
            double below = 0;
            for (int id = 1; id <= model.layerCount(); ++id) below = std::max(below, view.nodeRect(id).bottom());
            const auto bandPoint = [&](int c) { return QPointF(LayerGraphView::columnX(c) + 100, below + 8); };
            int rigidRed = 0, movingRed = 0;
            QImage shot;
            // Released over its own column: a drag that asks for nothing.
            dragNode(view, node, LayerGraphView::columnX(model.column(node)) + 10, [&] {
                rigidRed = redness(view, bandPoint(rigidColumn));
                movingRed = redness(view, bandPoint(movingColumn));
                if (card == &bunny) shot = view.grab().toImage();
            });
            QVERIFY2(movingRed > rigidRed + 10, qPrintable(QString("%1 vs %2").arg(movingRed).arg(rigidRed)));
            if (!shot.isNull()) saveShot(shot, QStringLiteral("layer-graph-drag-hints.png"));
            return;
        }
        QFAIL("neither card has a layer that is rigid at one rank and moves at another");
    }

    void teachingPanelExplainsRules()
    {
        for (const CardResult* card : {&bunny, &elephant}) {
            TeachingPanel panel;
            panel.resize(560, 1060);
            panel.setCard(*card);
            panel.show();
            QVERIFY(QTest::qWaitForWindowExposed(&panel));
            const LayerGraphModel& model = *panel.model();
            int withRule = 0;
            const auto holdingOf = [&](int id) {
                int k = 0;
                for (const auto& c : card->layout.connections)
                    k += c.source == model.node(id)->cardLayer || c.target == model.node(id)->cardLayer;
                return k;
            };
            for (int id = 1; id <= model.layerCount(); ++id) {
                const auto* n = model.node(id);
                panel.selectLayer(id);
                QCOMPARE(panel.selectedLayer(), id);
                if (n->paperStable) {
                    ++withRule;
                    QVERIFY2(panel.ruleVerdict().startsWith(QString("Stable by rule %1.").arg(int(n->paperRule))),
                             qPrintable(panel.ruleVerdict()));
                } else {
                    QVERIFY2(panel.ruleVerdict().startsWith("None of the three rules applies"),
                             qPrintable(panel.ruleVerdict()));
                }
                const bool agree = n->paperStable == (n->rigidity == LayerGraphModel::Rigidity::Rigid);
                QCOMPARE(panel.rigidityVerdict().contains("disagrees"), !agree);
                // What the refinement made of it: the card layer, and what holds that (CardResult::holds).
                if (n->cardLayer > 0) {
                    const auto h = std::find_if(card->holds.begin(), card->holds.end(),
                                                [&](const origamic::LayerHold& x) { return x.layer == n->cardLayer; });
                    QVERIFY(h != card->holds.end());
                    const QString line = QString("In the card it is part of layer %1: %2.").arg(n->cardLayer).arg(origamic::ui::holdText(*h));
                    QVERIFY2(panel.rigidityVerdict().contains(line), qPrintable(panel.rigidityVerdict() + " / " + line));
                }
                QCOMPARE(panel.motionAvailable(),
                         n->rigidity == LayerGraphModel::Rigidity::NotRigid && !n->movingPatches.empty());
                QCOMPARE(panel.connectionRows(), holdingOf(id));
            }
            if (card == &bunny) QVERIFY(withRule > 0);
            if (card != &elephant) continue;
            // The picture: a layer that moves (so "Show motion" shows), with the most connections.
            int pick = 1;
            const auto score = [&](int id) {
                const auto* n = model.node(id);
                const bool rigid = n->rigidity == LayerGraphModel::Rigidity::Rigid;
                return (!rigid && !n->movingPatches.empty() ? 1000 : 0) + 10 * holdingOf(id) +
                       (n->paperStable != rigid ? 5 : 0);
            };
            for (int id = 1; id <= model.layerCount(); ++id)
                if (score(id) > score(pick)) pick = id;
            panel.selectLayer(pick);
            panel.setStep(TeachingPanel::Connections);
            saveShot(panel.grab().toImage(), QStringLiteral("teaching.png"));
        }
    }

    void teachingPanelStepsThroughTheStages()
    {
        TeachingPanel panel;
        panel.resize(520, 900);
        panel.setCard(bunny);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QSignalSpy changed(&panel, &TeachingPanel::stepChanged);
        QCOMPARE(panel.currentStep(), 0);
        QPushButton *next = nullptr, *back = nullptr;
        for (auto* b : panel.findChildren<QPushButton*>()) {
            if (b->text() == TeachingPanel::tr("Next ▶")) next = b;
            if (b->text() == TeachingPanel::tr("◀ Back")) back = b;
        }
        QVERIFY(next && back);
        QVERIFY(!back->isEnabled());
        QSet<QString> titles, texts;
        for (int s = 0; s < panel.stepCount(); ++s) {
            QCOMPARE(panel.currentStep(), s);
            titles.insert(TeachingPanel::stepTitle(s));
            texts.insert(TeachingPanel::stepExplanation(s));
            const QImage img = panel.stepImage(s);
            QVERIFY(!img.isNull());
            QVERIFY2(distinctColours(img) >= 3, qPrintable(QString("step %1").arg(s)));
            QCOMPARE(next->isEnabled(), s + 1 < panel.stepCount());
            if (next->isEnabled())
                QTest::mouseClick(next, Qt::LeftButton);
            else
                panel.next();
        }
        QCOMPARE(panel.currentStep(), panel.stepCount() - 1); // stays on the last
        QCOMPARE(changed.count(), panel.stepCount() - 1);
        QCOMPARE(titles.size(), panel.stepCount());
        QCOMPARE(texts.size(), panel.stepCount());
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(panel.currentStep(), panel.stepCount() - 2);

        // A selected layer is marked on the front-view and sheet steps: exactly its pixels on the layers step.
        const int id = panel.model()->layerCount();
        panel.selectLayer(id);
        const QImage raw = panel.stepImage(TeachingPanel::Layers);
        const QImage marked = panel.highlightedStepImage(TeachingPanel::Layers).convertToFormat(QImage::Format_RGB32);
        const origamic::LabelMap& labels = bunny.initialLayers.labels;
        QCOMPARE(marked.size(), QSize(labels.width, labels.height));
        int tinted = 0, inLayer = 0;
        for (int y = 0; y < labels.height; ++y)
            for (int x = 0; x < labels.width; ++x) {
                const bool mine = labels.at(x, y) == id;
                const bool differs = (marked.pixel(x, y) & 0xffffff) != (raw.pixel(x, y) & 0xffffff);
                inLayer += mine;
                tinted += differs;
                if (differs) QVERIFY(mine);
            }
        QVERIFY(inLayer > 0);
        QCOMPARE(tinted, inLayer);
        int cardPixels = 0;
        for (std::size_t p = 0; p < bunny.layout.patches.size(); ++p)
            if (bunny.layout.patches[p].kind == origamic::PatchKind::Layer &&
                bunny.layout.patches[p].layer == panel.model()->node(id)->cardLayer)
                for (int v : bunny.layout.sheet.pixels) cardPixels += v == int(p);
        const QImage sheetMarked = panel.highlightedStepImage(TeachingPanel::Layout);
        QCOMPARE(sheetMarked.size(), panel.stepImage(TeachingPanel::Layout).size());
        QCOMPARE(sheetMarked != panel.stepImage(TeachingPanel::Layout), cardPixels > 0);
        // Layers step: one colour per rank at least, as many as the layers' ranks.
        QVERIFY(distinctColours(panel.stepImage(TeachingPanel::Layers)) > 3);
    }

    void showMotionNamesTheMovingPatches()
    {
        // A card whose layer 4 the rules call stable but the linkage lets move (patches 7 and 9).
        CardResult card;
        card.initialLayers = paintedLayers();
        card.layout.layers = card.initialLayers;
        for (int id = 1; id <= 4; ++id) {
            origamic::LayerStability s;
            s.layer = id;
            s.rigid = id != 4;
            s.paperStable = true;
            s.paperRule =
                id == 4 ? origamic::PaperRule::GroundOrBackdropAndStable : origamic::PaperRule::GroundAndBackdrop;
            s.movingPatches = id == 4 ? std::vector<int>{7, 9} : std::vector<int>{};
            s.reason = id == 4 ? "moves" : "rigid";
            card.stability.layers.push_back(s);
        }
        TeachingPanel panel;
        panel.setCard(card);
        panel.selectLayer(4);
        QVERIFY(panel.ruleVerdict().startsWith("Stable by rule 2."));
        QVERIFY2(panel.rigidityVerdict().contains("disagrees") && panel.rigidityVerdict().contains("7, 9"),
                 qPrintable(panel.rigidityVerdict()));
        QVERIFY(panel.motionAvailable());
        std::vector<int> asked;
        connect(&panel, &TeachingPanel::showMotionRequested, this, [&](std::vector<int> ids) { asked = ids; });
        QPushButton* button = nullptr;
        for (auto* b : panel.findChildren<QPushButton*>())
            if (b->text() == TeachingPanel::tr("Show motion")) button = b;
        QVERIFY(button);
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(asked, (std::vector<int>{7, 9}));
        panel.selectLayer(1);
        QVERIFY(!panel.motionAvailable());
        QVERIFY(panel.rigidityVerdict().contains("agrees") && !panel.rigidityVerdict().contains("disagrees"));
    }
};

QTEST_MAIN(LayerGraphTest)
#include "LayerGraphTest.moc"
