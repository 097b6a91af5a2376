// The 3D pop-up preview on the bundled bunny's card, rendered for real (Xvfb + Mesa): each angle
// draws paper in the layers' colours, the picture changes as the card opens, the controls and Play
// drive the angle, a drag orbits, and showMotion wiggles the patches it is given.

#include "SampleScene.h"
#include "views/PopupPreview.h"
#include "HandLayouts.h"
#include "ImageChecks.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "vtk/VtkOpenGLWidget.h"

#include <algorithm>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QImage>
#include <QPushButton>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <cmath>
#include <set>

using origamic::CardResult;
using origamic::PatchKind;
using origamic::ui::PopupPreview;
using origamic::ui::VtkOpenGLWidget;
using namespace origamic::test;

namespace {

// Matte panels: a lit pixel is its base colour times ambient + diffuse·cos, within [0.45, 1].
bool litShadeOf(QRgb p, const QColor& base)
{
    const double r = base.red(), g = base.green(), b = base.blue();
    const double k = (qRed(p) * r + qGreen(p) * g + qBlue(p) * b) / (r * r + g * g + b * b);
    if (k < 0.42 || k > 1.02) return false;
    return std::abs(qRed(p) - k * r) <= 3.5 && std::abs(qGreen(p) - k * g) <= 3.5 && std::abs(qBlue(p) - k * b) <= 3.5;
}

/// True when some lit shade of the paper, or a grey of the background gradient, is also a lit
/// shade of `c`: such a tint cannot be told from them in a picture, so counting it would count them.
bool paperLike(const QColor& c)
{
    const QColor paper = PopupPreview::paperColour();
    for (double k = 0.45; k <= 1.0; k += 0.01) {
        const QRgb shade = qRgb(int(paper.red() * k + 0.5), int(paper.green() * k + 0.5), int(paper.blue() * k + 0.5));
        if (litShadeOf(shade, c)) return true;
    }
    for (int g = 40; g <= 255; ++g)
        if (litShadeOf(qRgb(g, g, g), c)) return true;
    return false;
}

struct ColourCount {
    int matching = 0;    // pixels that are a lit shade of some colour in the set
    int coloursSeen = 0; // colours of the set with at least 30 such pixels
};

ColourCount countShades(const QImage& image, const QList<QColor>& colours)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    std::vector<int> per(colours.size(), 0);
    ColourCount out;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            for (int i = 0; i < colours.size(); ++i)
                if (litShadeOf(row[x], colours[i])) {
                    ++per[std::size_t(i)];
                    ++out.matching;
                    break;
                }
    }
    for (int n : per)
        out.coloursSeen += n >= 30 ? 1 : 0;
    return out;
}

} // namespace

class PopupPreviewTest : public QObject {
    Q_OBJECT

    CardResult card;
    PopupPreview* view = nullptr;
    VtkOpenGLWidget* gl = nullptr;
    QList<QColor> layerColours;

private slots:
    void initTestCase()
    {
        const origamic::Scene scene = origamic::test::bunnySideScene();
        origamic::PipelineParams params = origamic::test::oneCutParams();
        card = origamic::generateCard(scene, params);
        QVERIFY2(card.rigid(), card.failure.c_str());
        view = new PopupPreview;
        gl = view->vtkWidget();
        view->setCard(card);
        view->resize(900, 700);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
        settle();
        QVERIFY2(gl->renderCount() > 0, "VTK never rendered in paintGL");
        std::set<QRgb> seen;
        for (const origamic::Patch& p : card.layout.patches)
            if ((p.kind == PatchKind::Layer || p.kind == PatchKind::Connection) &&
                seen.insert(view->patchColour(p.id).rgb()).second
                // A tint the paper itself is a lit shade of would count the paper as that layer.
                && !paperLike(view->patchColour(p.id)))
                layerColours << view->patchColour(p.id);
        // Layers in their depth colours, connections in lighter tints of them (as the layout view).
        QVERIFY2(layerColours.size() >= 2, "the bunny's card should show a layer and a connection colour at least");
    }

    void cleanupTestCase() { delete view; }

    void stepsTheOpeningAngle()
    {
        QImage shots[4];
        const double angles[4] = {0, 45, 90, 180};
        for (int i = 0; i < 4; ++i) {
            view->setAngle(angles[i]);
            QCOMPARE(view->angle(), angles[i]);
            settle();
            shots[i] = gl->grabScene();
            QVERIFY(!shots[i].isNull());
            QVERIFY2(distinctColours(shots[i]) > 40, qPrintable(QString::number(distinctColours(shots[i]))));
            // Paper covers a good share of the view at every angle.
            const ColourCount paper = countShades(shots[i], {PopupPreview::paperColour()});
            QVERIFY2(paper.matching > shots[i].width() * shots[i].height() / 25,
                     qPrintable(QStringLiteral("%1°: %2 paper pixels").arg(angles[i]).arg(paper.matching)));
            saveShot(shots[i], QStringLiteral("popup-preview-%1.png").arg(int(angles[i])));
        }
        // Closed, the ground hides the layers; opened, they stand in their colours.
        for (int i = 1; i < 4; ++i) {
            const ColourCount layers = countShades(shots[i], layerColours);
            // At 45° the ground hides the thin connections; the layer still shows.
            QVERIFY2(layers.coloursSeen >= (i == 1 ? 1 : 2) && layers.matching > 1500,
                     qPrintable(QStringLiteral("%1°: %2 layer pixels, %3 colours")
                                    .arg(angles[i])
                                    .arg(layers.matching)
                                    .arg(layers.coloursSeen)));
        }
        const int closed = countShades(shots[0], layerColours).matching, open = countShades(shots[2], layerColours).matching;
        QVERIFY2(closed < open / 4, qPrintable(QStringLiteral("layer pixels closed %1, open %2").arg(closed).arg(open)));
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                QVERIFY2(differingPixels(shots[i], shots[j]) > shots[i].width() * shots[i].height() / 20,
                         qPrintable(QStringLiteral("%1° and %2° look alike").arg(angles[i]).arg(angles[j])));
        view->setAngle(90);
        settle();
        saveShot(view->grab().toImage(), "popup-preview.png");
    }

    void controlsDriveTheAngle()
    {
        auto* slider = view->findChild<QSlider*>("openingSlider");
        auto* spin = view->findChild<QDoubleSpinBox*>("openingAngle");
        QVERIFY(slider && spin);
        QSignalSpy spy(view, &PopupPreview::angleChanged);
        slider->setValue(450);
        QCOMPARE(view->angle(), 45.0);
        QCOMPARE(spin->value(), 45.0);
        spin->setValue(120);
        QCOMPARE(view->angle(), 120.0);
        QCOMPARE(slider->value(), 1200);
        QCOMPARE(spy.count(), 2);
        view->setAngle(500); // clamped
        QCOMPARE(view->angle(), 180.0);
        view->setAngle(std::nan("")); // ignored
        QCOMPARE(view->angle(), 180.0);
        view->setAngle(90);
    }

    void playOpensAndClosesWithoutBlocking()
    {
        view->setAngle(10);
        auto* play = view->findChild<QPushButton*>("playButton");
        QVERIFY(play);
        play->click();
        QVERIFY(view->playing());
        // A failed check below must not leave the card playing into the next test.
        const auto stop = qScopeGuard([this] { view->setPlaying(false); view->setAngle(90); });
        const double start = view->angle();
        QElapsedTimer clock;
        clock.start();
        QTest::qWait(400); // the event loop runs: the timer moves the card meanwhile
        // The speed is per second, not per frame: a loaded machine's few frames still move it.
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(view->angle() - start) > 5, 5000);
        QVERIFY2(std::abs(view->angle() - start) <= clock.elapsed() * 0.06 + 15 + 1e-9,
                 qPrintable(QStringLiteral("%1° → %2° in %3 ms").arg(start).arg(view->angle()).arg(clock.elapsed())));
        play->click();
        QVERIFY(!view->playing());
        const double stopped = view->angle();
        QTest::qWait(150);
        QCOMPARE(view->angle(), stopped);
        view->setAngle(90);
    }

    void dragOrbitsTheCamera()
    {
        view->setAngle(90);
        settle();
        const QImage before = gl->grabScene();
        const QPoint p0(gl->width() / 2, gl->height() / 2);
        QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p0);
        QTest::mouseMove(gl, p0 + QPoint(40, 0));
        QTest::mouseMove(gl, p0 + QPoint(80, 10));
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(80, 10));
        settle();
        QCOMPARE(view->angle(), 90.0);
        QVERIFY(differingPixels(before, gl->grabScene()) > 2000);
        view->setCard(card); // back to the default camera
        settle();
    }

    void handCardShowsEveryDepth()
    {
        // Two layers at two depths (a rigid staircase): both depth colours stand in the picture.
        CardResult hand;
        hand.layout = origamic::test::supportedStaircaseCard();
        hand.stability = origamic::assessStability(hand.layout);
        view->setCard(hand);
        view->setAngle(90);
        settle();
        QList<QColor> depths;
        std::set<QRgb> seen;
        for (const origamic::Patch& p : hand.layout.patches)
            if (p.kind == PatchKind::Layer && seen.insert(view->patchColour(p.id).rgb()).second)
                depths << view->patchColour(p.id);
        QCOMPARE(depths.size(), 2);
        const QImage shot = gl->grabScene();
        const ColourCount c = countShades(shot, depths);
        QVERIFY2(c.coloursSeen == 2, qPrintable(QString::number(c.coloursSeen)));
        saveShot(shot, "popup-preview-staircase.png");
        view->setCard(card);
        settle();
    }

    void showMotionWigglesThePatches()
    {
        int layerPatch = -1;
        for (const origamic::Patch& p : card.layout.patches)
            if (p.kind == PatchKind::Layer &&
                (layerPatch < 0 || p.pixelCount > card.layout.patches[std::size_t(layerPatch)].pixelCount))
                layerPatch = p.id;
        QVERIFY(layerPatch >= 2);
        const QColor before = view->patchColour(layerPatch);
        view->setAngle(30);
        view->showMotion({layerPatch, 100000}); // an unknown id is ignored
        QCOMPARE(view->motionPatches(), std::vector<int>{layerPatch});
        QCOMPARE(view->angle(), 90.0); // modes move the working pose
        QCOMPARE(view->patchColour(layerPatch), PopupPreview::motionColour());
        QTest::qWait(120);
        settle();
        const QImage a = gl->grabScene();
        QVERIFY(countShades(a, {PopupPreview::motionColour()}).matching > 200);
        // Waited for, not slept on: a loaded machine draws fewer frames, the patch still moves.
        QTRY_VERIFY2_WITH_TIMEOUT(differingPixels(a, gl->grabScene()) > 100, "the highlighted patch does not move", 5000);
        saveShot(a, "popup-preview-motion.png");
        view->showMotion({});
        QVERIFY(view->motionPatches().empty());
        QVERIFY(!view->playing());
        QCOMPARE(view->patchColour(layerPatch), before);
        settle();
        QCOMPARE(countShades(gl->grabScene(), {PopupPreview::motionColour()}).matching, 0);
    }

    void aSelectedLayerAndWhatHoldsItAreHighlighted()
    {
        // A layer the refinement stands on a shelf, if the card has one, else the largest layer.
        int layer = 0;
        for (const origamic::LayerHold& h : card.holds)
            if (h.kind == origamic::HoldKind::Shelf) layer = h.layer;
        if (!layer) layer = card.holds.front().layer;
        view->setAngle(90);
        view->highlightLayer(layer);
        QCOMPARE(view->highlightedLayer(), layer);
        std::vector<int> own;
        for (const origamic::Patch& p : card.layout.patches)
            if (p.kind == PatchKind::Layer && p.layer == layer) own.push_back(p.id);
        QCOMPARE(view->highlightedPatches(), own);
        QVERIFY(!view->holdingPatches().empty());
        // Every holding patch is horizontal and hinged to one of the layer's panels by a fold.
        for (int id : view->holdingPatches()) {
            QVERIFY(!card.layout.patches[std::size_t(id)].vertical());
            QVERIFY(std::any_of(card.layout.folds.begin(), card.layout.folds.end(), [&](const origamic::Fold& f) {
                return f.horizontalPatch == id && std::find(own.begin(), own.end(), f.verticalPatch) != own.end();
            }));
            QCOMPARE(view->patchColour(id), PopupPreview::holdColour());
        }
        for (int id : own) QCOMPARE(view->patchColour(id), PopupPreview::selectionColour());
        const auto shelf = std::find_if(card.holds.begin(), card.holds.end(), [&](const origamic::LayerHold& h) {
            return h.layer == layer && h.kind == origamic::HoldKind::Shelf;
        });
        if (shelf != card.holds.end()) {  // the shelf it stands on is among what holds it
            bool found = false;
            for (int id : view->holdingPatches()) {
                const origamic::Patch& p = card.layout.patches[std::size_t(id)];
                found = found || (p.kind == PatchKind::Connection
                                  && card.layout.connections[std::size_t(p.connection)].source == shelf->onLayer);
            }
            QVERIFY2(found, "the shelf's connection is not highlighted");
        }
        settle();
        const QImage shot = gl->grabScene();
        QVERIFY(countShades(shot, {PopupPreview::selectionColour()}).matching > 200);
        QVERIFY(countShades(shot, {PopupPreview::holdColour()}).matching > 20);
        saveShot(shot, "popup-preview-hold.png");
        view->highlightLayer(0);
        QVERIFY(view->highlightedPatches().empty());
        for (int id : own) QVERIFY(view->patchColour(id) != PopupPreview::selectionColour());
        settle();
        QCOMPARE(countShades(gl->grabScene(), {PopupPreview::selectionColour()}).matching, 0);
    }

    void aSharedCardIsHeldNotCopiedAndDrawnTheSame()
    {
        // The studio hands the preview the runner's finished card; the preview keeps it, not a copy.
        settle();
        const QImage copied = gl->grabScene();
        auto shared = std::make_shared<const origamic::CardResult>(card);
        view->setCard(shared);
        QCOMPARE(shared.use_count(), 2L);
        settle();
        QCOMPARE(differingPixels(copied, gl->grabScene()), 0);
        view->setCard(std::shared_ptr<const origamic::CardResult>());
        QCOMPARE(shared.use_count(), 1L);
        view->highlightLayer(card.holds.front().layer);
        QVERIFY2(view->highlightedPatches().empty(), "a cleared preview still has the card's patches");
        view->setCard(card);
        settle();
    }

    // A new card reuses the last card's panel actors and makes only the ones it lacks: a card with
    // fewer panels, then one with more, is drawn as a fresh preview draws it (no panel of the other card left over).
    void aCardAfterAnotherIsDrawnAsAFreshPreviewDrawsIt()
    {
        CardResult hand;
        hand.layout = origamic::test::supportedStaircaseCard();
        hand.stability = origamic::assessStability(hand.layout);
        QVERIFY(hand.layout.patches.size() < card.layout.patches.size());
        const auto freshShot = [&](const CardResult& c) {
            PopupPreview fresh;
            fresh.setCard(c);
            fresh.setAngle(90);
            fresh.resize(view->size());
            fresh.show();
            [&] { QVERIFY(QTest::qWaitForWindowExposed(&fresh)); }();
            settle();
            return fresh.vtkWidget()->grabScene();
        };
        view->setAngle(90);
        view->setCard(card);
        settle();
        view->setCard(hand);  // fewer panels: the bunny's others must go
        settle();
        QCOMPARE(differingPixels(gl->grabScene(), freshShot(hand)), 0);
        view->setCard(card);  // more panels: the kept ones take the bunny's arrays, the rest are new
        settle();
        QCOMPARE(differingPixels(gl->grabScene(), freshShot(card)), 0);
    }

    void showMotionFollowsTheLinkageMode()
    {
        // A layer held only by connections to the backdrop slides up and down (GEOMETRY.md): its
        // linkage mode moves it, and the preview shows that motion.
        CardResult sliding;
        sliding.layout = origamic::test::slidingCard();
        sliding.stability = origamic::assessStability(sliding.layout);
        QVERIFY(!sliding.stability.rigid);
        const std::vector<int> moving = sliding.stability.linkage.moving;
        QVERIFY(!moving.empty());
        view->setCard(sliding);
        view->showMotion(moving);
        QCOMPARE(view->motionPatches().size(), moving.size());
        QTest::qWait(100);
        settle();
        const QImage a = gl->grabScene();
        QVERIFY(countShades(a, {PopupPreview::motionColour()}).matching > 500);
        QTRY_VERIFY2_WITH_TIMEOUT(differingPixels(a, gl->grabScene()) > 200, "the sliding layers do not move", 5000);
        saveShot(a, "popup-preview-sliding.png");
        view->showMotion({});
        view->setCard(card);
        settle();
    }
};

QTEST_MAIN(PopupPreviewTest)
#include "PopupPreviewTest.moc"
