// The segment canvas and the layout view on a real card of the bundled bunny, painted on the
// offscreen platform: clicks select neighbouring segments and M asks for a merge by card points,
// hover explains a segment, and both grabbed pictures carry real content (segment and fold colours).

#include "SampleScene.h"
#include "ImageChecks.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "views/CardPictures.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/SegmentCanvas.h"

#include <QDir>
#include <QImage>
#include <QSet>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <thread>

using origamic::CardResult;
using origamic::MergeGroup;
using origamic::Vec2;
using origamic::ui::LayoutView;
using origamic::ui::SegmentCanvas;
using namespace origamic::test;

namespace {

// Red-ish: red channel clearly dominant; blue-ish: blue channel clearly dominant.
int countDominant(const QImage& image, int channel)
{
    const QImage img = rgb(image);
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const int r = qRed(row[x]), g = qGreen(row[x]), b = qBlue(row[x]);
            if (channel == 0) n += r > 140 && g < 90 && b < 90;
            else n += b > 140 && r < 90 && b - g > 60;
        }
    }
    return n;
}

// A sheet pixel of `patch` whose surroundings (radius r pixels) are all that patch, if any.
bool interiorPixel(const origamic::LabelMap& sheet, int patch, int r, int& cx, int& cy)
{
    for (int y = r; y + r < sheet.height; ++y)
        for (int x = r; x + r < sheet.width; ++x) {
            bool ok = true;
            for (int dy = -r; ok && dy <= r; ++dy)
                for (int dx = -r; ok && dx <= r; ++dx) ok = sheet.at(x + dx, y + dy) == patch;
            if (ok) {
                cx = x, cy = y;
                return true;
            }
        }
    return false;
}

// Counts the paint events a widget gets.
class PaintCounter : public QObject {
public:
    explicit PaintCounter(QWidget* widget) { widget->installEventFilter(this); }
    int count = 0;

protected:
    bool eventFilter(QObject*, QEvent* event) override
    {
        if (event->type() == QEvent::Paint) ++count;
        return false;
    }
};

} // namespace

class ViewsTest : public QObject {
    Q_OBJECT

    CardResult card;

private slots:
    void initTestCase()
    {
        const origamic::Scene scene = origamic::test::bunnySideScene();
        origamic::PipelineParams params = origamic::test::oneCutParams();
        card = origamic::generateCard(scene, params);
        QVERIFY(card.shape.segmentInfo.size() >= 3);
        QVERIFY(!card.layout.folds.empty());
    }

    void canvasMergesTwoNeighbours()
    {
        const origamic::LabelMap& seg = card.shape.segments;
        // The neighbouring pair with the largest smaller segment: both easy to hit with a click.
        std::set<std::pair<int, int>> pairs;
        for (int y = 0; y < seg.height; ++y)
            for (int x = 0; x + 1 < seg.width; ++x) {
                const int a = seg.at(x, y), b = seg.at(x + 1, y);
                if (a > 0 && b > 0 && a != b) pairs.insert(std::minmax(a, b));
            }
        QVERIFY(!pairs.empty());
        auto size = [&](int l) { return card.shape.segmentInfo[std::size_t(l - 1)].pixelCount; };
        const auto best = *std::max_element(pairs.begin(), pairs.end(), [&](auto p, auto q) {
            return std::min(size(p.first), size(p.second)) < std::min(size(q.first), size(q.second));
        });

        SegmentCanvas canvas;
        canvas.resize(900, 620);
        canvas.setResult(card.shape, card.layout.card);
        canvas.show();
        QVERIFY(QTest::qWaitForWindowExposed(&canvas));

        MergeGroup received;
        int emitted = 0;
        connect(&canvas, &SegmentCanvas::mergeRequested, this, [&](const MergeGroup& g) {
            received = g;
            ++emitted;
        });

        const Vec2 a = card.shape.segmentInfo[std::size_t(best.first - 1)].anchorMm;
        const Vec2 b = card.shape.segmentInfo[std::size_t(best.second - 1)].anchorMm;
        const QPoint pa = canvas.widgetPointOf(a), pb = canvas.widgetPointOf(b);
        QCOMPARE(canvas.labelAt(pa), best.first);
        QCOMPARE(canvas.labelAt(pb), best.second);

        // Hover explains the segment under the mouse.
        QTest::mouseMove(&canvas, pa);
        QTRY_VERIFY(canvas.hoverText().contains(QStringLiteral("mm²")));

        // Escape drops a selection.
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, pa);
        QCOMPARE(canvas.selectedLabels(), QList<int>{best.first});
        QTest::keyClick(&canvas, Qt::Key_Escape);
        QVERIFY(canvas.selectedLabels().isEmpty());

        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, pa);
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::ShiftModifier, pb);
        QCOMPARE(canvas.selectedLabels(), (QList<int>{best.first, best.second}));
        const QImage selected = canvas.grab().toImage();
        saveShot(selected, QStringLiteral("segment-canvas.png"), QStringLiteral(ORIGAMIC_DOCS_IMAGES));

        QTest::keyClick(&canvas, Qt::Key_M);
        QCOMPARE(emitted, 1);
        QCOMPARE(int(received.size()), 2);
        std::set<int> hit;
        const origamic::CardSpec& spec = card.layout.card;
        for (const Vec2& p : received) {
            const Vec2 px = spec.cardToPixel(p.x, p.y);
            const int c = int(std::lround(px.x)), r = int(std::lround(px.y));
            QVERIFY(seg.contains(c, r));
            hit.insert(seg.at(c, r));
        }
        QCOMPARE(hit, (std::set<int>{best.first, best.second}));
        QVERIFY(canvas.selectedLabels().isEmpty());

        // The picture: many colours, and the two segments in their own colours.
        const QImage img = canvas.grab().toImage();
        QVERIFY2(distinctColours(img) > 10, qPrintable(QString::number(distinctColours(img))));
        for (int l : {best.first, best.second})
            QVERIFY(countNear(img, SegmentCanvas::segmentColour(l, true), 2) +
                        countNear(img, SegmentCanvas::segmentColour(l, false), 2) > 50);
    }

    void shiftClickIgnoresDistantSegments()
    {
        SegmentCanvas canvas;
        canvas.resize(900, 620);
        canvas.setResult(card.shape, card.layout.card);
        canvas.show();
        QVERIFY(QTest::qWaitForWindowExposed(&canvas));
        // Find a segment that does not touch segment 1 and click both.
        const origamic::LabelMap& seg = card.shape.segments;
        std::set<int> touching{1};
        for (int y = 0; y < seg.height; ++y)
            for (int x = 0; x < seg.width; ++x) {
                if (seg.at(x, y) != 1) continue;
                for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                    if (seg.contains(x + dx, y + dy)) touching.insert(seg.at(x + dx, y + dy));
            }
        int far = 0;
        for (const auto& s : card.shape.segmentInfo)
            if (!touching.count(s.label) && canvas.labelAt(canvas.widgetPointOf(s.anchorMm)) == s.label) far = s.label;
        if (far == 0) QSKIP("every segment touches segment 1");
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, canvas.widgetPointOf(card.shape.segmentInfo[0].anchorMm));
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::ShiftModifier,
                          canvas.widgetPointOf(card.shape.segmentInfo[std::size_t(far - 1)].anchorMm));
        QCOMPARE(canvas.selectedLabels(), QList<int>{1});
    }

    void layoutViewDrawsTheSheet()
    {
        LayoutView view;
        view.resize(800, 1000);
        view.setCard(card);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.fitToSheet();
        const QImage img = view.grab().toImage();
        saveShot(img, QStringLiteral("layout-view.png"), QStringLiteral(ORIGAMIC_DOCS_IMAGES));
        QVERIFY2(distinctColours(img) > 20, qPrintable(QString::number(distinctColours(img))));
        bool haveMountain = false, haveValley = false;
        for (const auto& f : card.layout.folds) (f.kind == origamic::FoldKind::Mountain ? haveMountain : haveValley) = true;
        QVERIFY(haveValley);
        const int red = countDominant(img, 0), blue = countDominant(img, 2);
        if (haveMountain) QVERIFY2(red > 30, qPrintable(QString::number(red)));
        QVERIFY2(blue > 30, qPrintable(QString::number(blue)));

        // A connection's tooltip gives its score, width and kind.
        const origamic::LabelMap& sheet = card.layout.sheet;
        const double p = card.layout.card.pxPerMm;
        bool checked = false;
        for (const auto& patch : card.layout.patches) {
            int x = 0, y = 0;
            if (patch.kind != origamic::PatchKind::Connection || !interiorPixel(sheet, patch.id, 2, x, y)) continue;
            const QString tip = view.toolTipAt(card.layout.xOfColumnLeft(x) + 0.5 / p, card.layout.vOfRowTop(y) - 0.5 / p);
            QVERIFY2(tip.startsWith(QStringLiteral("score ")) && tip.contains(QStringLiteral(" mm, ")), qPrintable(tip));
            // In inches, as the unit setting can say: the same width in inches, no millimetre left.
            view.setLengthUnit(origamic::ui::LengthUnit::Inches);
            view.setCard(card);
            const QString inches = view.toolTipAt(card.layout.xOfColumnLeft(x) + 0.5 / p, card.layout.vOfRowTop(y) - 0.5 / p);
            const double widthMm = card.layout.connections[std::size_t(patch.connection)].widthMm;
            QVERIFY2(inches.contains(QStringLiteral("width %1 in, ").arg(widthMm / 25.4, 0, 'f', 2)), qPrintable(inches));
            QVERIFY2(!inches.contains(QStringLiteral("mm")), qPrintable(inches));
            view.setLengthUnit(origamic::ui::LengthUnit::Millimetres);
            view.setCard(card);
            checked = true;
            break;
        }
        QVERIFY(checked);
    }

    void picturesMadeOnAnotherThreadDrawTheSame()
    {
        // Issue 14: the runner's worker makes the views' pictures; swapped in on the GUI thread they must
        // draw exactly what the views draw when they make the pictures themselves (setResult, setCard).
        std::shared_ptr<const origamic::ui::SegmentPicture> segments;
        std::shared_ptr<const origamic::ui::LayoutPicture> layout;
        std::thread::id madeOn;
        std::thread worker([&] {
            segments = origamic::ui::segmentPictureOf(card.shape, card.layout.card);
            layout = origamic::ui::layoutPictureOf(card);
            madeOn = std::this_thread::get_id();
        });
        worker.join();
        QVERIFY(segments && layout && madeOn != std::this_thread::get_id());

        SegmentCanvas swapped, made;
        for (SegmentCanvas* c : {&swapped, &made}) c->resize(900, 620);
        swapped.setPicture(segments);
        made.setResult(card.shape, card.layout.card);
        QCOMPARE(swapped.zoom(), made.zoom());
        const QImage a = swapped.grab().toImage(), b = made.grab().toImage();
        QVERIFY(countNear(a, SegmentCanvas::segmentColour(1, true), 0) + countNear(a, SegmentCanvas::segmentColour(1, false), 0) > 100);
        QCOMPARE(differingPixels(a, b), 0);
        const QPoint at = made.widgetPointOf(card.shape.segmentInfo.front().anchorMm);
        QCOMPARE(swapped.labelAt(at), made.labelAt(at));
        QVERIFY(made.labelAt(at) > 0);

        LayoutView shown, own;
        for (LayoutView* v : {&shown, &own}) v->resize(800, 1000);
        shown.setCard(card, layout);
        own.setCard(card);
        const QImage c = shown.grab().toImage(), d = own.grab().toImage();
        QVERIFY(countNear(c, LayoutView::mountainColour(), 30) + countNear(c, LayoutView::valleyColour(), 30) > 30);
        QCOMPARE(differingPixels(c, d), 0);
        QCOMPARE(shown.holdMarks().size(), own.holdMarks().size());
        // The tooltips are made on the GUI thread, in the unit asked for: a picture made before keeps up.
        for (LayoutView* v : {&shown, &own}) {
            v->setLengthUnit(origamic::ui::LengthUnit::Inches);
        }
        shown.setCard(card, layout);
        own.setCard(card);
        bool compared = false;
        for (const auto& patch : card.layout.patches) {
            int x = 0, y = 0;
            if (patch.kind != origamic::PatchKind::Layer || !interiorPixel(card.layout.sheet, patch.id, 2, x, y)) continue;
            const double p = card.layout.card.pxPerMm;
            const double xMm = card.layout.xOfColumnLeft(x) + 0.5 / p, vMm = card.layout.vOfRowTop(y) - 0.5 / p;
            QVERIFY2(shown.toolTipAt(xMm, vMm).contains(QStringLiteral(" in in front")), qPrintable(shown.toolTipAt(xMm, vMm)));
            QCOMPARE(shown.toolTipAt(xMm, vMm), own.toolTipAt(xMm, vMm));
            compared = true;
            break;
        }
        QVERIFY(compared);
    }

    void layoutViewMarksUnstableLayers()
    {
        // The final card is rigid; pretend one layer is not to see the highlight and its reason.
        CardResult shaky = card;
        QVERIFY(!shaky.stability.layers.empty());
        auto& s = shaky.stability.layers.front();
        s.rigid = false;
        s.reason = "test: its only connection lets it swing";
        s.movingPatches = {42};
        LayoutView view;
        view.resize(800, 1000);
        view.setCard(shaky);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QImage img = view.grab().toImage();
        QVERIFY(countNear(img, LayoutView::unstableColour(), 30) > 30);

        int x = 0, y = 0;
        bool found = false;
        for (const auto& patch : shaky.layout.patches)
            if (patch.kind == origamic::PatchKind::Layer && patch.layer == s.layer &&
                interiorPixel(shaky.layout.sheet, patch.id, 2, x, y)) {
                found = true;
                break;
            }
        QVERIFY(found);
        const double p = shaky.layout.card.pxPerMm;
        const QString tip = view.toolTipAt(shaky.layout.xOfColumnLeft(x) + 0.5 / p, shaky.layout.vOfRowTop(y) - 0.5 / p);
        QVERIFY2(tip.contains(QStringLiteral("swing")) && tip.contains(QStringLiteral("42")), qPrintable(tip));
    }

    // A new card is painted once even when a paint comes before the scene's queued repaints (a
    // repaint() elsewhere in the window flushes every dirty widget): those repaints are handed over
    // at once, so nothing is left for them to draw again.
    void aNewCardIsPaintedOnce()
    {
        const auto shared = std::make_shared<const CardResult>(card);
        const auto pictures = origamic::ui::picturesOf(card);
        LayoutView layout;
        origamic::ui::LayerGraphView graph;
        for (QWidget* view : {static_cast<QWidget*>(&layout), static_cast<QWidget*>(&graph)}) {
            view->resize(700, 500);
            view->show();
        }
        QVERIFY(QTest::qWaitForWindowExposed(&layout));
        QVERIFY(QTest::qWaitForWindowExposed(&graph));
        PaintCounter layoutPaints(layout.viewport()), graphPaints(graph.viewport());
        // The first card may bring the graph's scroll bars, and with them a smaller viewport to paint again.
        for (int run = 0; run < 3; ++run) {
            QCoreApplication::processEvents();
            layoutPaints.count = graphPaints.count = 0;
            layout.setCard(card, pictures->layout);
            graph.setCard(shared, pictures->graph);
            layout.repaint();
            graph.repaint();
            QCoreApplication::processEvents();
            QCoreApplication::processEvents();
            if (run == 0) continue;
            QCOMPARE(layoutPaints.count, 1);
            QCOMPARE(graphPaints.count, 1);
        }
    }
};

QTEST_MAIN(ViewsTest)
#include "ViewsTest.moc"
