// The views under the pseudo locale: every label, group title, tooltip, scene tooltip, hover text and
// status message of the model & light view, the segment canvas and the layout view carries the ⟦…⟧
// markers, so none escaped translation. The failure lists the texts that did, with where they are.

#include "PseudoLocale.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "views/LayoutView.h"
#include "views/ModelLightView.h"
#include "views/SegmentCanvas.h"
#include "document/PipelineRunner.h"
#include "window/MainWindow.h"

#include <algorithm>

#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using origamic::CardResult;
using origamic::test::isMarked;
using origamic::test::PseudoLocale;
using origamic::test::unmarkedTexts;
using origamic::ui::LayoutView;
using origamic::ui::ModelLightScene;
using origamic::ui::ModelLightView;
using origamic::ui::SegmentCanvas;

namespace {

QByteArray listed(const QStringList& texts)
{
    return ("escaped translation:\n  " + texts.join(QStringLiteral("\n  "))).toUtf8();
}

} // namespace

class ViewsPseudoLocaleTest : public QObject {
    Q_OBJECT

    std::unique_ptr<PseudoLocale> pseudo;
    CardResult card;

private slots:
    void initTestCase()
    {
        pseudo = std::make_unique<PseudoLocale>();
        QVERIFY2(pseudo->loaded(), qPrintable("cannot load " + origamic::test::pseudoTranslationFile()));
        // The rule itself: marked, nested, units-only and user data pass; plain words do not.
        QVERIFY(isMarked(QStringLiteral("⟦Layer 3, ⟦rigid⟧⟧")));
        QVERIFY(isMarked(QStringLiteral("12.5 mm")));
        QVERIFY(isMarked(QStringLiteral("150x200")));
        QVERIFY(isMarked(QStringLiteral("bunny.obj"), {QStringLiteral("bunny.obj")}));
        QVERIFY(!isMarked(QStringLiteral("Depth: ⟦3 mm⟧")));
        QVERIFY(!isMarked(QStringLiteral("⟦first line⟧\nsecond line")));

        origamic::Scene scene;
        scene.models.push_back({origamic::loadMesh(ORIGAMIC_SAMPLE_MODEL), {}});
        card = origamic::generateCard(scene, origamic::PipelineParams{});
        QVERIFY(card.shape.segmentInfo.size() >= 3);
    }

    void modelLightView()
    {
        ModelLightView view;
        ModelLightScene scene;
        scene.mesh = std::make_shared<const origamic::Mesh>(origamic::loadMesh(ORIGAMIC_SAMPLE_MODEL));
        view.setScene(scene);
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QStringList bad = unmarkedTexts(&view);
        QVERIFY2(bad.isEmpty(), listed(bad).constData());
    }

    void layoutView()
    {
        LayoutView view;
        view.resize(600, 800);
        view.setCard(card);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        // A point of the frontmost layer's sheet patch (GEOMETRY.md, v = y − d), which no layer claims before it.
        const auto front = std::max_element(card.layout.layers.layers.begin(), card.layout.layers.layers.end(),
                                            [](const auto& a, const auto& b) { return a.distanceMm < b.distanceMm; });
        QVERIFY(front != card.layout.layers.layers.end());
        QVERIFY(!view.toolTipAt(front->anchorMm.x, front->anchorMm.y - front->distanceMm).isNull());
        const QStringList bad = unmarkedTexts(&view);
        QVERIFY2(bad.isEmpty(), listed(bad).constData());
    }

    void segmentCanvas()
    {
        SegmentCanvas canvas;
        canvas.resize(900, 620);
        canvas.setResult(card.shape, card.layout.card);
        canvas.show();
        QVERIFY(QTest::qWaitForWindowExposed(&canvas));
        QStringList bad = unmarkedTexts(&canvas);
        QSignalSpy status(&canvas, &SegmentCanvas::statusMessage);

        // Hover over a segment, merge with one selected (refused), then a shift-click on a far segment.
        const auto& segments = card.shape.segmentInfo;
        const QPoint first = canvas.widgetPointOf(segments.front().anchorMm);
        QTest::mouseMove(&canvas, first);
        QTRY_VERIFY(!canvas.hoverText().isEmpty());
        if (!isMarked(canvas.hoverText())) bad << QStringLiteral("hoverText: \"%1\"").arg(canvas.hoverText());
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, first);
        canvas.mergeSelected();
        for (std::size_t i = 1; i < segments.size(); ++i)
            QTest::mouseClick(&canvas, Qt::LeftButton, Qt::ShiftModifier, canvas.widgetPointOf(segments[i].anchorMm));
        QVERIFY2(status.count() >= 2, qPrintable(QString::number(status.count())));
        for (const QList<QVariant>& args : status) {
            const QString text = args.front().toString();
            if (!text.isEmpty() && !isMarked(text)) bad << QStringLiteral("statusMessage: \"%1\"").arg(text);
        }
        QVERIFY2(bad.isEmpty(), listed(bad).constData());
    }

    void mainWindow()
    {
        // The whole window: menus, docks, parameters, the graph editor, the teaching panel, the preview.
        QStandardPaths::setTestModeEnabled(true);  // recent files and recovery copies out of the user's way
        QSettings().clear();                        // and none left by an earlier run
        origamic::ui::StudioDocument doc;
        origamic::ui::PipelineRunner runner;
        origamic::ui::MainWindow window(&doc, &runner);
        window.setPrompt([](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Discard; });
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL)));
        QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy() && window.shownResult(), 120000);
        QTest::qWait(100);
        // The model's file name and path are the user's data, the axis names symbols, not texts of ours.
        const QStringList bad = unmarkedTexts(&window, {QStringLiteral("1  bunny.obj"), QStringLiteral("bunny.obj"),
                                                        QStringLiteral(ORIGAMIC_SAMPLE_MODEL), QStringLiteral("y "),
                                                        QStringLiteral("z ")});
        QVERIFY2(bad.isEmpty(), listed(bad).constData());
    }

    void cleanupTestCase() { pseudo.reset(); }
};

QTEST_MAIN(ViewsPseudoLocaleTest)
#include "ViewsPseudoLocaleTest.moc"
