// The layout view's hold marks on real cards of the bundled bunny: shelves, their shoulders, ground
// and support strips lie where CardResult::holds says (found here from the folds, not the view's
// own reading of the rasters), a click on one selects the layer it holds, hover names it, and the
// legend lists every kind.

#include "SampleScene.h"
#include "ImageChecks.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "views/LayoutView.h"

#include <QFrame>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

#include <functional>
#include <memory>
#include <optional>

using origamic::CardResult;
using origamic::HoldKind;
using origamic::LayerHold;
using origamic::PatchKind;
using origamic::ui::LayoutView;
using MarkKind = origamic::ui::LayoutView::MarkKind;
using namespace origamic::test;

namespace {

CardResult bunnyCard(double pxPerMm)
{
    const origamic::Scene scene = origamic::test::bunnySideScene();
    origamic::PipelineParams params = origamic::test::oneCutParams();
    params.card.pxPerMm = pxPerMm;
    return origamic::generateCard(scene, params);
}

struct SheetPoint {
    double x = 0, v = 0;
};

// A point just below (side −1) or above (+1) the middle of a fold between a vertical patch that
// `verticalOk` accepts and a horizontal patch `horizontalOk` accepts; with `columnOk`, only beside the
// fold's sheet columns it accepts.
template <typename VerticalOk, typename HorizontalOk>
std::optional<SheetPoint> besideFold(const CardResult& card, VerticalOk verticalOk, HorizontalOk horizontalOk, int side,
                                     int* horizontalPatch = nullptr, const std::function<bool(int)>& columnOk = {})
{
    const auto& layout = card.layout;
    const double p = layout.card.pxPerMm;
    const double off = 0.5 / p;  // half a pixel: inside the row beside the fold (a strip may be one row tall)
    for (const auto& f : layout.folds) {
        const auto& v = layout.patches[std::size_t(f.verticalPatch)];
        const auto& h = layout.patches[std::size_t(f.horizontalPatch)];
        if (!verticalOk(v) || !horizontalOk(h) || f.x1Mm - f.x0Mm < 1.0) continue;
        double x = (f.x0Mm + f.x1Mm) / 2;
        if (columnOk) {  // the middle of the fold's columns columnOk accepts
            std::vector<int> cols;
            for (int c = int(std::lround((f.x0Mm + layout.card.widthMm / 2) * p)); c < int(std::lround((f.x1Mm + layout.card.widthMm / 2) * p)); ++c)
                if (columnOk(c)) cols.push_back(c);
            if (cols.empty()) continue;
            x = layout.xOfColumnLeft(cols[cols.size() / 2]) + off;
        }
        if (horizontalPatch) *horizontalPatch = h.id;
        return SheetPoint{x, f.vMm + side * off};
    }
    return std::nullopt;
}

// Where the holds say each mark is: under the held layer on its shelf, beside it on the shoulder
// (below the shelf's valley fold into the backdrop), at the bottom of a strip (above its fold on the ground).
std::optional<SheetPoint> expectedPoint(const CardResult& card, const LayerHold& h, MarkKind kind)
{
    const auto& layout = card.layout;
    const auto layerPatch = [&](int layer) { return [=](const origamic::Patch& p) { return p.kind == PatchKind::Layer && p.layer == layer; }; };
    if (kind == MarkKind::Shelf || kind == MarkKind::Shoulder) {
        int shelfPatch = -1;
        const auto shelfOfOnLayer = [&](const origamic::Patch& p) {
            return p.kind == PatchKind::Connection && layout.connections[std::size_t(p.connection)].source == h.onLayer;
        };
        const auto under = besideFold(card, layerPatch(h.layer), shelfOfOnLayer, -1, &shelfPatch);
        if (kind == MarkKind::Shelf || !under) return under;
        return besideFold(card, [](const origamic::Patch& p) { return p.kind == PatchKind::Backdrop; },
                          [&](const origamic::Patch& p) { return p.id == shelfPatch; }, -1);
    }
    // A strip's fold on the ground, not one where the layer's own silhouette stands (layers.labels).
    const auto& own = layout.layers.labels;
    const auto stripColumn = [&](int c) { return layout.front.at(c, layout.front.height - 1) == h.layer && own.at(c, own.height - 1) != h.layer; };
    return besideFold(card, layerPatch(h.layer), [](const origamic::Patch& p) { return p.kind == PatchKind::Ground; }, +1, nullptr,
                      stripColumn);
}

MarkKind markOf(HoldKind kind)
{
    switch (kind) {
    case HoldKind::Shelf: return MarkKind::Shelf;
    case HoldKind::GroundStrip: return MarkKind::GroundStrip;
    case HoldKind::SupportStrip: return MarkKind::SupportStrip;
    default: return MarkKind::None;
    }
}

} // namespace

class LayoutHoldsTest : public QObject {
    Q_OBJECT

    CardResult card;
    std::unique_ptr<LayoutView> view_;  // shown on `card` before each test

    void click(LayoutView& view, SheetPoint at)
    {
        const QPoint pos = view.mapFromScene(LayoutView::scenePointOf(at.x, at.v));
        QTest::mouseClick(view.viewport(), Qt::LeftButton, Qt::NoModifier, pos);
    }

private slots:
    void initTestCase()
    {
        card = bunnyCard(5);
        QVERIFY(card.rigid());
        QVERIFY(!card.holds.empty());
    }

    void init()
    {
        view_ = std::make_unique<LayoutView>();
        view_->resize(900, 1000);
        view_->setCard(card);
        view_->show();
        QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    }

    void cleanup() { view_.reset(); }

    void marksLieWhereTheHoldsSay()
    {
        LayoutView& view = *view_;
        int shelves = 0, shoulders = 0, supports = 0, grounds = 0;
        for (const LayerHold& h : card.holds) {
            const MarkKind kind = markOf(h.kind);
            if (kind == MarkKind::None) continue;
            const auto at = expectedPoint(card, h, kind);
            QVERIFY2(at, qPrintable(QStringLiteral("no fold for the hold of layer %1").arg(h.layer)));
            const LayoutView::HoldMark m = view.markAt(at->x, at->v);
            QVERIFY2(m.kind == kind, qPrintable(QStringLiteral("layer %1 at (%2, %3): mark %4")
                                                    .arg(h.layer).arg(at->x).arg(at->v).arg(int(m.kind))));
            QCOMPARE(m.heldLayer, h.layer);
            // Hover a millimetre from the fold (its line has a tooltip of its own); a ground strip
            // may be one row tall, so its tooltip is looked for on the view's items.
            const double away = kind == MarkKind::Shelf ? -1.0 : 1.0;
            QString tip = view.toolTipAt(at->x, at->v + away);
            if (kind == MarkKind::GroundStrip)
                for (QGraphicsItem* item : view.scene()->items())
                    if (item->toolTip().startsWith(QStringLiteral("Ground strip of layer %1").arg(h.layer))) tip = item->toolTip();
            if (kind == MarkKind::Shelf) {
                ++shelves;
                QCOMPARE(m.shelfOf, h.onLayer);
                QVERIFY2(tip.contains(QStringLiteral("Shelf of layer %1 holding layer %2").arg(h.onLayer).arg(h.layer)), qPrintable(tip));
                if (h.shoulder) {
                    const auto side = expectedPoint(card, h, MarkKind::Shoulder);
                    QVERIFY(side);
                    const LayoutView::HoldMark s = view.markAt(side->x, side->v);
                    QCOMPARE(int(s.kind), int(MarkKind::Shoulder));
                    QCOMPARE(s.heldLayer, h.layer);
                    QVERIFY(!s.into.empty());
                    QVERIFY(view.toolTipAt(side->x, side->v - 1.0).startsWith(QStringLiteral("Shoulder of layer %1").arg(h.onLayer)));
                    ++shoulders;
                }
            } else if (kind == MarkKind::SupportStrip) {
                ++supports;
                QVERIFY(!m.hides.empty());
                for (int hidden : m.hides) QVERIFY(hidden != h.layer);
                const QString want = QStringLiteral("Support strip of layer %1, hides %2 mm² of ").arg(h.layer).arg(h.hiddenMm2, 0, 'f', 1);
                QVERIFY2(tip.startsWith(want), qPrintable(tip));
            } else {
                ++grounds;
                QVERIFY2(tip.startsWith(QStringLiteral("Ground strip of layer %1").arg(h.layer)), qPrintable(tip));
            }
        }
        // The default bunny card (GEOMETRY.md's shapes, all three): a shelf with a shoulder, a support and a ground strip.
        QVERIFY(shelves >= 1);
        QVERIFY(shoulders >= 1);
        QVERIFY(supports >= 1);
        QVERIFY(grounds >= 1);
        // No mark where no hold is: the view's marks are exactly the holds' kinds.
        for (const LayoutView::HoldMark& m : view.holdMarks()) {
            const auto h = std::find_if(card.holds.begin(), card.holds.end(), [&](const LayerHold& x) { return x.layer == m.heldLayer; });
            QVERIFY(h != card.holds.end());
            QCOMPARE(int(markOf(h->kind)), int(m.kind == MarkKind::Shoulder ? MarkKind::Shelf : m.kind));
            QVERIFY(!m.region.isEmpty());
        }
    }

    void clickSelectsTheHeldLayer()
    {
        LayoutView& view = *view_;
        QSignalSpy spy(&view, &LayoutView::layerSelected);
        const SheetPoint paper{card.layout.card.widthMm / 2 - 3, card.layout.card.heightMm / 2 - 3};  // top right: bare backdrop
        int checked = 0;
        for (const LayerHold& h : card.holds) {
            const MarkKind kind = markOf(h.kind);
            if (kind == MarkKind::None) continue;
            std::vector<MarkKind> kinds{kind};
            if (kind == MarkKind::Shelf && h.shoulder) kinds.push_back(MarkKind::Shoulder);
            for (MarkKind k : kinds) {
                const auto at = expectedPoint(card, h, k);
                QVERIFY(at);
                click(view, paper);  // off every layer first, so the next click changes the selection
                QCOMPARE(view.selectedLayer(), 0);
                spy.clear();
                click(view, *at);
                QCOMPARE(spy.count(), 1);
                QCOMPARE(spy.takeFirst().at(0).toInt(), h.layer);
                QCOMPARE(view.selectedLayer(), h.layer);
                ++checked;
            }
        }
        QVERIFY(checked >= 4);
    }

    void legendListsTheMarks()
    {
        LayoutView& view = *view_;
        const QStringList entries = view.legendEntries();
        for (MarkKind k : {MarkKind::Shelf, MarkKind::Shoulder, MarkKind::GroundStrip, MarkKind::SupportStrip}) {
            const QString name = LayoutView::markName(k);
            QVERIFY(!name.isEmpty());
            QVERIFY2(std::any_of(entries.begin(), entries.end(), [&](const QString& e) { return e.startsWith(name + ':'); }),
                     qPrintable(name));
        }
        for (const char* existing : {"Cut", "Mountain fold", "Valley fold"}) QVERIFY(entries.contains(QString::fromLatin1(existing)));
        QVERIFY(view.legend()->isVisible());
        view.legendButton()->click();
        QVERIFY(!view.legend()->isVisible());
        view.legendButton()->click();
        QVERIFY(view.legend()->isVisible());
        // The legend sits in the corner, over the bare backdrop, not over the card's marks.
        const QRect box = view.legend()->geometry();
        for (const LayoutView::HoldMark& m : view.holdMarks())
            QVERIFY(!box.intersects(view.mapFromScene(m.region.boundingRect()).boundingRect()));
    }

    void inASmallViewTheLegendFoldsAwayUntilAsked()
    {
        // A laptop's narrow centre column: the open legend would cover the card's layers.
        LayoutView small;
        small.resize(360, 420);
        small.setCard(card);
        small.show();
        QVERIFY(QTest::qWaitForWindowExposed(&small));
        QVERIFY2(!small.legend()->isVisible(), "the legend covers the card instead of folding to its button");
        QVERIFY(small.legendButton()->isVisible());
        QVERIFY(!small.legendButton()->isChecked());
        // Asked for, it shows, and a resize no longer folds it: the user's choice stands.
        small.legendButton()->click();
        QVERIFY(small.legend()->isVisible());
        small.resize(350, 410);
        QTest::qWait(20);
        QVERIFY(small.legend()->isVisible());
        // In a large view the legend opens by itself, clear of the card.
        LayoutView large;
        large.resize(900, 1000);
        large.setCard(card);
        large.show();
        QVERIFY(QTest::qWaitForWindowExposed(&large));
        QVERIFY(large.legend()->isVisible());
    }

    void screenshot()
    {
        LayoutView& view = *view_;
        const auto shelf = std::find_if(card.holds.begin(), card.holds.end(), [](const LayerHold& h) { return h.kind == HoldKind::Shelf; });
        QVERIFY(shelf != card.holds.end());
        view.selectLayer(shelf->layer);  // the shelf's layer outlined with its shelf
        QRectF marked;  // the layers and their marks, with room below for the legend
        for (const LayoutView::HoldMark& m : view.holdMarks()) marked |= m.region.boundingRect();
        for (QGraphicsItem* item : view.scene()->items())
            if (item->toolTip().startsWith(QStringLiteral("Layer "))) marked |= item->boundingRect();
        view.fitInView(marked.adjusted(-8, -8, 8, 40), Qt::KeepAspectRatio);
        settle();
        const QImage img = view.grab().toImage();
        saveShot(img, QStringLiteral("layout-holds.png"), QStringLiteral(ORIGAMIC_DOCS_IMAGES));
        for (MarkKind k : {MarkKind::Shelf, MarkKind::Shoulder, MarkKind::GroundStrip, MarkKind::SupportStrip})
            QVERIFY2(countNear(img, LayoutView::markColour(k), 40) > 20, qPrintable(LayoutView::markName(k)));
    }

    void coarseCardHasAShelf()
    {
        const CardResult coarse = bunnyCard(2);
        LayoutView& view = *view_;
        view.setCard(coarse);
        int shelves = 0;
        for (const LayerHold& h : coarse.holds) {
            if (h.kind != HoldKind::Shelf) continue;
            const auto at = expectedPoint(coarse, h, MarkKind::Shelf);
            QVERIFY(at);
            const LayoutView::HoldMark m = view.markAt(at->x, at->v);
            QCOMPARE(int(m.kind), int(MarkKind::Shelf));
            QCOMPARE(m.heldLayer, h.layer);
            ++shelves;
        }
        QVERIFY(shelves >= 1);
    }
};

QTEST_MAIN(LayoutHoldsTest)
#include "LayoutHoldsTest.moc"
