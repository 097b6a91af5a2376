// The model & light view on the bundled bunny, rendered for real (Xvfb + Mesa): the picture is not
// blank, the bi-level colours follow the light and k, a second frame differs from the first (both
// in grabbed frames and on the X screen), and mouse drags rotate the model or move the light.

#include "ImageChecks.h"
#include "mesh/Clustering.h"
#include "mesh/Mesh.h"
#include "views/ModelLightView.h"
#include "vtk/VtkOpenGLWidget.h"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QImage>
#include <QScreen>
#include <QWheelEvent>
#include <QSet>
#include <QSignalSpy>
#include <QTest>

#include <cstdlib>

using origamic::ui::ModelLightScene;
using origamic::ui::ModelLightView;
using origamic::ui::VtkOpenGLWidget;
using namespace origamic::test;

using namespace origamic::test;

namespace {

struct ShadeStats {
    int lit = 0, dark = 0;
    double litMeanX = 0, litMeanY = 0, darkMeanX = 0, darkMeanY = 0;
    double litShare() const { return lit + dark > 0 ? double(lit) / (lit + dark) : 0; }
};

ShadeStats shadeStats(const QImage& image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    ShadeStats s;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            if (near(row[x], ModelLightView::litColor(), 6)) {
                ++s.lit;
                s.litMeanX += x;
                s.litMeanY += y;
            } else if (near(row[x], ModelLightView::darkColor(), 6)) {
                ++s.dark;
                s.darkMeanX += x;
                s.darkMeanY += y;
            }
        }
    }
    if (s.lit) s.litMeanX /= s.lit, s.litMeanY /= s.lit;
    if (s.dark) s.darkMeanX /= s.dark, s.darkMeanY /= s.dark;
    return s;
}

// What the X server shows for the GL widget: proves Qt composes each new frame, not just the first.
QImage screenImage(QWidget* w)
{
    const QPoint topLeft = w->mapTo(w->window(), QPoint(0, 0));
    return w->screen()->grabWindow(w->window()->winId(), topLeft.x(), topLeft.y(), w->width(), w->height()).toImage();
}

} // namespace

class ModelLightViewTest : public QObject {
    Q_OBJECT

    origamic::Mesh bunny;
    ModelLightView* view = nullptr;
    VtkOpenGLWidget* gl = nullptr;

private slots:
    void initTestCase()
    {
        bunny = origamic::loadMesh(ORIGAMIC_SAMPLE_MODEL);
        QCOMPARE(bunny.positions.size(), std::size_t(1839));
        view = new ModelLightView;
        gl = view->vtkWidget();
        ModelLightScene scene;
        scene.mesh = std::make_shared<const origamic::Mesh>(bunny);
        view->setScene(scene);
        view->resize(640, 480);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
        settle();
        QVERIFY2(gl->renderCount() > 0, "VTK never rendered in paintGL");
    }

    void cleanupTestCase() { delete view; }

    void pictureIsNotBlank()
    {
        const QImage img = gl->grabScene();
        QVERIFY(!img.isNull());
        QVERIFY2(distinctColours(img) > 50, qPrintable(QString::number(distinctColours(img))));
        const ShadeStats s = shadeStats(img);
        // The fitted bunny covers a good part of the view.
        QVERIFY2(s.lit + s.dark > img.width() * img.height() / 20, qPrintable(QString::number(s.lit + s.dark)));
        QVERIFY(s.lit > 0);
        QVERIFY(s.dark > 0);
        saveShot(view->grab().toImage(), "model-light-view.png");
    }

    void thresholdDrivesLitShare()
    {
        view->setLight(0, 0, 1);  // from the viewer: every visible surface faces the light
        view->setThreshold(0.0);
        settle();
        const QImage first = gl->grabScene();
        const QImage firstOnScreen = screenImage(gl);
        const ShadeStats a = shadeStats(first);
        QVERIFY2(a.litShare() > 0.9, qPrintable(QString::number(a.litShare())));

        view->setThreshold(0.95);
        settle();
        const QImage second = gl->grabScene();
        const QImage secondOnScreen = screenImage(gl);
        const ShadeStats b = shadeStats(second);
        QVERIFY2(b.litShare() < 0.35, qPrintable(QString::number(b.litShare())));
        QCOMPARE(a.lit + a.dark, b.lit + b.dark);  // same silhouette, only the split moved
        QVERIFY(differingPixels(first, second) > 1000);
        // The X screen follows too: the widget is not frozen on its first frame.
        QVERIFY2(differingPixels(firstOnScreen, secondOnScreen) > 1000,
                 qPrintable(QString::number(differingPixels(firstOnScreen, secondOnScreen))));
        QCOMPARE(shadeStats(secondOnScreen).lit, b.lit);
        saveShot(first, "model-light-view-k0.png");
        saveShot(second, "model-light-view-k095.png");
    }

    void lightDirectionMatchesCardAxes()
    {
        view->setThreshold(0.5);
        view->setLight(-1, 0, 0.3);  // from the left
        const ShadeStats left = shadeStats(gl->grabScene());
        QVERIFY(left.lit > 0 && left.dark > 0);
        QVERIFY2(left.litMeanX < left.darkMeanX, "light from -x must light the left side");
        view->setLight(0, 1, 0.3);  // from above
        const ShadeStats above = shadeStats(gl->grabScene());
        QVERIFY2(above.litMeanY < above.darkMeanY, "light from +y must light the top (image rows grow down)");
        view->setLight(-0.45, 0.75, 0.5);
    }

    void dragRotatesModel()
    {
        view->setRotation(0, 0, 0);
        QSignalSpy spy(view, &ModelLightView::rotationChanged);
        const int before = gl->renderCount();
        const QImage start = gl->grabScene();
        const QPoint p0(gl->width() / 2 + 40, gl->height() - 30);  // below the model, off the sun
        QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p0);
        QTest::mouseMove(gl, p0 + QPoint(25, 0));
        QTest::mouseMove(gl, p0 + QPoint(50, 0));
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(50, 0));
        QVERIFY(spy.count() >= 1);
        QCOMPARE(view->rotation().x, 0.0);
        QVERIFY2(std::abs(view->rotation().y - 20.0) < 1e-9, qPrintable(QString::number(view->rotation().y)));
        const QList<QVariant> last = spy.takeLast();
        QCOMPARE(last.at(1).toDouble(), view->rotation().y);
        settle();
        QVERIFY(gl->renderCount() > before);
        QVERIFY(differingPixels(start, gl->grabScene()) > 200);
        auto* rotY = view->findChild<QDoubleSpinBox*>("rotationY");
        QVERIFY(rotY);
        QCOMPARE(rotY->value(), 20.0);
        view->setRotation(0, 0, 0);
    }

    void shiftDragMovesLight()
    {
        view->setLight(0, 0, 1);
        QSignalSpy spy(view, &ModelLightView::lightChanged);
        const QPoint p0(gl->width() / 2, gl->height() / 2);
        QTest::mousePress(gl, Qt::LeftButton, Qt::ShiftModifier, p0);
        QTest::mouseMove(gl, p0 + QPoint(gl->width() / 3, 0));
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::ShiftModifier, p0 + QPoint(gl->width() / 3, 0));
        QVERIFY(spy.count() >= 1);
        const origamic::Vec3 l = view->light();
        QVERIFY2(l.x > 0.3, qPrintable(QString::number(l.x)));  // dragged to the right: light from the right
        QVERIFY(std::abs(origamic::length(l) - 1) < 1e-9);
        QCOMPARE(view->rotation().y, 0.0);  // the model did not turn
    }

    void fieldsDriveTheView()
    {
        auto* k = view->findChild<QDoubleSpinBox*>("threshold");
        auto* lx = view->findChild<QDoubleSpinBox*>("lightX");
        QVERIFY(k && lx);
        QSignalSpy kSpy(view, &ModelLightView::thresholdChanged);
        k->setValue(0.8);
        QCOMPARE(view->threshold(), 0.8);
        QCOMPARE(kSpy.count(), 1);
        view->setThreshold(0.3);
        QCOMPARE(k->value(), 0.3);  // and the view drives the fields
        view->setLight(0, 0, 1);
        QSignalSpy lSpy(view, &ModelLightView::lightChanged);
        lx->setValue(-1.0);
        QCOMPARE(lSpy.count(), 1);
        QVERIFY(view->light().x < -0.7);
        view->setLight(0, 0, 0);  // ignored
        QVERIFY(view->light().x < -0.7);
    }

    void wheelMovesTheModelAlongDepth()
    {
        QSignalSpy spy(view, &ModelLightView::depthMoved);
        const QPointF at(gl->width() / 2.0, gl->height() / 2.0);
        QWheelEvent forward(at, gl->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                            Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(gl, &forward);
        QWheelEvent backFine(at, gl->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::ShiftModifier,
                             Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(gl, &backFine);
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy.at(0).at(0).toDouble(), 1.0);   // a notch towards the viewer: 1 mm
        QCOMPARE(spy.at(1).at(0).toDouble(), -0.1);  // shift: a tenth, away
    }

    // A drag draws the coarser copies of the model and of the other models, the release the finer
    // ones again; a click without a move keeps the finer picture.
    void aDragDrawsTheCoarserCopies()
    {
        const auto fine = std::make_shared<const origamic::Mesh>(bunny);
        const auto coarse = std::make_shared<const origamic::Mesh>(origamic::clusterVertices(bunny, 1000));
        QVERIFY(coarse->triangles.size() <= 1000 && coarse->triangles.size() > 200);
        ModelLightScene scene;
        scene.mesh = fine;
        scene.dragged = coarse;
        origamic::Mat4 shrink;
        shrink(0, 0) = shrink(1, 1) = shrink(2, 2) = 0.4;
        shrink(0, 3) = 55;
        scene.context.push_back({fine, shrink * origamic::modelToCard(bunny, scene.placement, scene.card), coarse});
        view->setScene(scene);
        view->setLight(-0.45, 0.75, 0.5);
        settle();
        const std::size_t still = 2 * bunny.triangles.size();
        QCOMPARE(view->drawnTriangles(), still);
        const QImage before = gl->grabScene();

        const QPoint p0(gl->width() / 2, gl->height() / 2);
        QTest::mousePress(gl, Qt::LeftButton, Qt::ShiftModifier, p0);
        QCOMPARE(view->drawnTriangles(), still);  // a press alone: no coarser frame
        QTest::mouseMove(gl, p0 + QPoint(gl->width() / 4, 0));
        QCOMPARE(view->drawnTriangles(), 2 * coarse->triangles.size());
        settle();
        const ShadeStats dragged = shadeStats(gl->grabScene());
        QVERIFY2(dragged.lit > 0 && dragged.dark > 0, "the coarse copies are shaded as they are dragged");
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::ShiftModifier, p0 + QPoint(gl->width() / 4, 0));
        QCOMPARE(view->drawnTriangles(), still);

        // The still picture after the drag is the one before it, pixel for pixel, at the same light.
        view->setLight(-0.45, 0.75, 0.5);
        settle();
        QVERIFY2(gl->grabScene() == before, "the finer copies are drawn again after the release");

        QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p0);
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p0);
        QCOMPARE(view->drawnTriangles(), still);

        // A scene of the same mesh with another drag copy drags that copy.
        const auto coarser = std::make_shared<const origamic::Mesh>(origamic::clusterVertices(bunny, 400));
        QVERIFY(coarser->triangles.size() < coarse->triangles.size());
        scene.dragged = coarser;
        view->setScene(scene);
        QTest::mousePress(gl, Qt::LeftButton, Qt::ShiftModifier, p0);
        QTest::mouseMove(gl, p0 + QPoint(gl->width() / 5, 0));
        QCOMPARE(view->drawnTriangles(), coarser->triangles.size() + coarse->triangles.size());
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::ShiftModifier, p0 + QPoint(gl->width() / 5, 0));
        QCOMPARE(view->drawnTriangles(), still);
        ModelLightScene back;
        back.mesh = fine;
        view->setScene(back);
        settle();
    }

    void otherModelsAreShadedByTheSameLight()
    {
        view->setLight(-0.45, 0.75, 0.5);
        view->setThreshold(0.5);
        settle();
        const ShadeStats alone = shadeStats(gl->grabScene());
        // A second bunny at 40 % size beside the first, standing on the ground (scaled about y = 0).
        ModelLightScene scene;
        scene.mesh = std::make_shared<const origamic::Mesh>(bunny);
        origamic::Mat4 shrink;
        shrink(0, 0) = shrink(1, 1) = shrink(2, 2) = 0.4;
        shrink(0, 3) = 55;
        scene.context.push_back({std::make_shared<const origamic::Mesh>(bunny), shrink * origamic::modelToCard(bunny, scene.placement, scene.card)});
        view->setScene(scene);
        settle();
        const ShadeStats both = shadeStats(gl->grabScene());
        // The second bunny shows both shading colours, not a flat grey.
        QVERIFY2(both.lit > alone.lit + alone.lit / 20, qPrintable(QStringLiteral("%1 vs %2").arg(both.lit).arg(alone.lit)));
        QVERIFY2(both.dark > alone.dark + alone.dark / 20, qPrintable(QStringLiteral("%1 vs %2").arg(both.dark).arg(alone.dark)));
        saveShot(view->grab().toImage(), "model-light-view-two-models.png");
        ModelLightScene back;
        back.mesh = std::make_shared<const origamic::Mesh>(bunny);
        view->setScene(back);
        settle();
    }
};

QTEST_MAIN(ModelLightViewTest)
#include "ModelLightViewTest.moc"
