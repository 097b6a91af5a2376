// The whole studio window under Xvfb, on the bundled bunny: it opens and runs the pipeline, a
// parameter change reruns it and changes the layout view, a segment merge lowers the segment
// count and undo restores it, a slider drag is one undo step, save/open round-trips the project
// exactly, unsaved changes are not lost on close, autosave leaves a recovery copy, export works.

#include "ImageChecks.h"
#include "document/Parameters.h"
#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "graph/LayerGraphModel.h"
#include "output/CardOutline.h"
#include "project/Project.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/ModelLightView.h"
#include "vtk/VtkOpenGLWidget.h"
#include "views/ParametersPanel.h"
#include "views/PopupPreview.h"
#include "views/SegmentCanvas.h"
#include "views/SuggestionsPanel.h"
#include "views/TeachingPanel.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"
#include "window/Studio.h"

#include <QApplication>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <QMenu>
#include <QTimer>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cstring>
#include <memory>
#include <thread>
#include <new>
#include <type_traits>

using namespace origamic;
using namespace origamic::ui;
using namespace origamic::test;

namespace {

constexpr int runTimeoutMs = 120000;

/// Waits until the runner has finished the newest request and the window shows its result.
bool waitForRun(MainWindow& w)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < runTimeoutMs) {
        QTest::qWait(50);
        if (!w.runner()->isBusy() && w.shownResult()) return true;
    }
    return false;
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

    QTemporaryDir tmp;
    StudioDocument* doc = nullptr;
    PipelineRunner* runner = nullptr;
    MainWindow* window = nullptr;
    QStringList prompts;      ///< Titles of every question the window asked.
    QStringList promptTexts;  ///< Their texts.
    QMessageBox::StandardButton answer = QMessageBox::Cancel;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);  // settings and recovery files go to a test location
        QCoreApplication::setOrganizationName(QStringLiteral("OrigamicTest"));
        QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio Test"));
        QSettings().clear();
        QVERIFY(tmp.isValid());
        doc = new StudioDocument;
        // The thesis' segments alone, in the thesis' ranks: these tests are about the window;
        // DepthBandSearch, DepthModeSearch and the stress session run the searches.
        doc->setParameter(*findParameter(QStringLiteral("depth-band")), 0);
        doc->setParameter(*findParameter(QStringLiteral("depth-mode")), 0);
        runner = new PipelineRunner;
        window = new MainWindow(doc, runner);
        window->setPrompt([this](const QString& title, const QString& text, QMessageBox::StandardButtons) {
            prompts << title;
            promptTexts << text;
            return answer;
        });
        window->resize(1400, 900);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        QVERIFY(window->openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL)));
        QVERIFY2(waitForRun(*window), "the first pipeline run did not finish");
    }

    void opensOnTheBunnyWithARigidCard()
    {
        const CardResultPtr r = window->shownResult();
        QVERIFY(r->rigid());
        QVERIFY(!r->layout.patches.empty());
        QVERIFY(window->segmentCount() > 1);
        QVERIFY2(window->timingText().contains(QLatin1String("ms")), qPrintable(window->timingText()));
        QVERIFY(!window->isWindowModified());
        settle();
        const QImage layout = window->layoutView()->grab().toImage();
        QVERIFY(distinctColours(layout) > 8);
        QVERIFY(countNear(layout, LayoutView::mountainColour(), 30) > 20);
        const QImage canvas = window->segmentCanvas()->grab().toImage();
        QVERIFY(distinctColours(canvas) > 4);
        const QImage shot = window->grab().toImage();
        QVERIFY(countNear(shot, ModelLightView::litColor(), 6) > 500);  // the VTK view drew the bunny
        saveShot(shot, QStringLiteral("main-window.png"));
    }

    void automaticDepthBandsShowEachBetterCardWhileTheSearchRuns()
    {
        auto* px = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("px-per-mm")));
        auto* band = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("depth-band")));
        QVERIFY(px && band);
        const int undoBefore = doc->undoStack()->index();
        px->setValue(2);  // quick: five cuts' cards are made
        QVERIFY(waitForRun(*window));
        int layoutsShown = 0;
        const auto counting = connect(runner, &PipelineRunner::stageReady, this, [&](quint64, PipelineStage stage, const CardResultPtr&) {
            layoutsShown += stage == PipelineStage::Layout ? 1 : 0;
        });
        band->setValue(band->minimum());
        QCOMPARE(band->text(), QStringLiteral("Automatic"));
        QVERIFY(doc->params().shape.searchDepthBands);
        QVERIFY(waitForRun(*window));
        disconnect(counting);
        QVERIFY2(layoutsShown >= 2, "the first cut's card is shown before the search ends, then the best");
        const CardResultPtr shown = window->shownResult();
        QVERIFY(!shown->refinementLog.empty());
        QVERIFY2(QString::fromStdString(shown->refinementLog.front()).startsWith(QStringLiteral("segments cut ")),
                 shown->refinementLog.front().c_str());
        bool timed = false;
        for (const QLabel* label : window->statusBar()->findChildren<QLabel*>())
            timed = timed || label->text().contains(QStringLiteral("all cuts tried"));
        QVERIFY2(timed, "the status bar names the search's time");
        while (doc->undoStack()->index() > undoBefore) doc->undoStack()->undo();
        QVERIFY(!doc->params().shape.searchDepthBands);
        QVERIFY(waitForRun(*window));
    }

    void automaticDepthQuantizationKeepsTheBetterModesCard()
    {
        auto* mode = qobject_cast<QComboBox*>(window->parametersPanel()->editorOf(QStringLiteral("depth-mode")));
        QVERIFY(mode);
        QCOMPARE(mode->count(), 4);
        QCOMPARE(mode->itemText(3), QStringLiteral("Automatic"));
        QCOMPARE(mode->currentIndex(), 0);  // init chose Rank; a new document starts at Automatic
        QVERIFY(PipelineParams{}.layers.searchDepthModes);
        const int undoBefore = doc->undoStack()->index();
        mode->setCurrentIndex(3);
        emit mode->activated(3);  // as a user's pick does
        QVERIFY(doc->params().layers.searchDepthModes);
        QVERIFY(waitForRun(*window));
        const CardResultPtr shown = window->shownResult();
        QVERIFY(shown && !shown->refinementLog.empty());
        const QString first = QString::fromStdString(shown->refinementLog.front());
        QVERIFY2(first.startsWith(QStringLiteral("layers quantized 2 ways, the best card kept (")), qPrintable(first));
        QVERIFY2(first.contains(QLatin1String(depthModeName(shown->initialLayers.mode))), qPrintable(first));
        while (doc->undoStack()->index() > undoBefore) doc->undoStack()->undo();
        QVERIFY(!doc->params().layers.searchDepthModes);
        QCOMPARE(mode->currentIndex(), 0);
        QVERIFY(waitForRun(*window));
    }

    void parameterChangeRerunsAndUpdatesTheLayoutView()
    {
        const CardResultPtr before = window->shownResult();
        const QImage pictureBefore = window->layoutView()->grab().toImage();
        auto* kappa = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("kappa")));
        QVERIFY(kappa);
        kappa->setValue(12);
        QCOMPARE(doc->params().layers.kappaMm, 12.0);
        QCOMPARE(doc->undoStack()->count(), 1);
        QVERIFY(window->isWindowModified());
        QVERIFY(waitForRun(*window));
        const CardResultPtr after = window->shownResult();
        QVERIFY(after != before);
        // Only the layout stage reran: the shape stage's segments are the same.
        QCOMPARE(after->shape.segmentInfo.size(), before->shape.segmentInfo.size());
        settle();
        QVERIFY(differingPixels(pictureBefore, window->layoutView()->grab().toImage()) > 200);
        doc->undoStack()->undo();
        QCOMPARE(doc->params().layers.kappaMm, PipelineParams{}.layers.kappaMm);
        QCOMPARE(kappa->value(), PipelineParams{}.layers.kappaMm);  // the panel follows undo
        QVERIFY(waitForRun(*window));
    }

    void aSliderDragIsOneUndoStep()
    {
        auto* spin = window->parametersPanel()->editorOf(QStringLiteral("k"));
        QVERIFY(spin);
        QSlider* slider = nullptr;
        for (QSlider* s : window->parametersPanel()->findChildren<QSlider*>())
            if (s->toolTip() == spin->toolTip()) slider = s;
        QVERIFY(slider);
        const int steps = doc->undoStack()->index();
        slider->setSliderDown(true);
        emit slider->sliderPressed();
        for (int v : {420, 400, 380, 360}) slider->setValue(v);
        slider->setSliderDown(false);
        emit slider->sliderReleased();
        QCOMPARE(doc->undoStack()->index(), steps + 1);
        QCOMPARE(doc->params().shape.k, 0.36);
        QVERIFY(waitForRun(*window));
        doc->undoStack()->undo();
        QCOMPARE(doc->params().shape.k, PipelineParams{}.shape.k);
        QVERIFY(waitForRun(*window));
    }

    void wheelNotchesMoveTheModelInDepthAsOneUndoStep()
    {
        const int steps = doc->undoStack()->index();
        const double z0 = doc->models()[0].placement.offsetMm.z;
        for (int i = 0; i < 3; ++i) emit window->modelLightView()->depthMoved(1.0);  // a quick burst of notches
        QCOMPARE(doc->models()[0].placement.offsetMm.z, z0 + 3.0);
        QCOMPARE(doc->undoStack()->index(), steps + 1);
        QVERIFY(waitForRun(*window));
        doc->undoStack()->undo();
        QCOMPARE(doc->models()[0].placement.offsetMm.z, z0);
        QVERIFY(waitForRun(*window));
    }

    void mergeLowersTheSegmentCountAndUndoRestoresIt()
    {
        const CardResultPtr r = window->shownResult();
        const int before = window->segmentCount();
        QVERIFY(before >= 2);
        // Two segments that share an edge: the first pair of different labels side by side.
        const LabelMap& seg = r->shape.segments;
        int a = 0, b = 0;
        for (int y = 0; y < seg.height && !b; ++y)
            for (int x = 0; x + 1 < seg.width && !b; ++x)
                if (seg.at(x, y) > 0 && seg.at(x + 1, y) > 0 && seg.at(x, y) != seg.at(x + 1, y)) {
                    a = seg.at(x, y);
                    b = seg.at(x + 1, y);
                }
        QVERIFY(a && b);
        SegmentCanvas* canvas = window->segmentCanvas();
        auto anchorOf = [&](int label) {
            for (const Segment& s : r->shape.segmentInfo) if (s.label == label) return s.anchorMm;
            return Vec2{};
        };
        QTest::mouseClick(canvas, Qt::LeftButton, {}, canvas->widgetPointOf(anchorOf(a)));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::ShiftModifier, canvas->widgetPointOf(anchorOf(b)));
        QCOMPARE(canvas->selectedLabels().size(), 2);
        canvas->setFocus();
        QTest::keyClick(canvas, Qt::Key_M);
        QCOMPARE(doc->params().merges.size(), std::size_t(1));
        QVERIFY(waitForRun(*window));
        QVERIFY2(window->segmentCount() < before,
                 qPrintable(QStringLiteral("%1 segments after merging, %2 before").arg(window->segmentCount()).arg(before)));
        doc->undoStack()->undo();
        QVERIFY(doc->params().merges.empty());
        QVERIFY(waitForRun(*window));
        QVERIFY(window->shownResult()->shape.mergeNotes.empty());
        QCOMPARE(window->segmentCount(), before);
        doc->undoStack()->redo();  // keep the merge for the round trip below
        QVERIFY(waitForRun(*window));
    }

    void aGraphEditRerunsAndUndoRestoresTheLayers()
    {
        const CardResultPtr r = window->shownResult();
        const int layers = static_cast<int>(r->initialLayers.layers.size());
        QVERIFY2(layers >= 2, "the bunny's first layering has one layer only");
        LayerGraphView* graph = window->layerGraphView();
        QCOMPARE(graph->model()->layerCount(), layers);
        // Delete the smallest layer that the editor accepts to delete.
        int victim = 0;
        for (const Layer& l : r->initialLayers.layers)
            if (graph->model()->deleteLayer(l.id) && (!victim || l.pixelCount < r->initialLayers.layers[victim - 1].pixelCount))
                victim = l.id;
        QVERIFY(victim);
        QVERIFY(graph->requestDelete(victim));
        QCOMPARE(doc->params().edits.size(), std::size_t(1));
        QVERIFY(waitForRun(*window));
        QCOMPARE(static_cast<int>(window->shownResult()->initialLayers.layers.size()), layers - 1);
        QCOMPARE(graph->model()->layerCount(), layers - 1);  // the editor shows the rerun's graph
        // The status bar times what the edit reran, not the kept projection's and shape's old figures.
        const QString timing = window->timingText();
        QVERIFY2(timing.contains(QLatin1String("layout ")) && timing.endsWith(QLatin1String("projection and shape kept")),
                 qPrintable(timing));
        QVERIFY2(!timing.contains(QRegularExpression(QStringLiteral("(projection|shape) [0-9]"))), qPrintable(timing));
        doc->undoStack()->undo();
        QVERIFY(doc->params().edits.empty());
        QVERIFY(waitForRun(*window));
        QCOMPARE(static_cast<int>(window->shownResult()->initialLayers.layers.size()), layers);
        // Refused edits never reach the document.
        const std::size_t steps = static_cast<std::size_t>(doc->undoStack()->count());
        QVERIFY(!graph->requestDelete(LayerGraphModel::ground()));
        QCOMPARE(static_cast<std::size_t>(doc->undoStack()->count()), steps);
    }

    // A rerun keeps the selection on the layer of the same segments in every view; a layer the
    // rerun deleted is unselected in every view, not left highlighted in one.
    void theSelectionFollowsItsLayerThroughARerun()
    {
        LayerGraphView* graph = window->layerGraphView();
        const auto selectedEverywhere = [&](int node) {
            const int cardLayer = node ? graph->model()->node(node)->cardLayer : 0;
            return (node ? graph->selectedNodes() == std::vector<int>{node} : graph->selectedNodes().empty())
                && window->layoutView()->selectedLayer() == cardLayer && window->teachingPanel()->selectedLayer() == node;
        };
        const auto sortedSegments = [](const Layer& l) {
            std::vector<int> v = l.segments;
            std::sort(v.begin(), v.end());
            return v;
        };
        CardResultPtr r = window->shownResult();
        QVERIFY(r->initialLayers.layers.size() >= 2);
        int biggest = 1, victim = 0;
        for (const Layer& l : r->initialLayers.layers)
            if (l.pixelCount > r->initialLayers.layers[static_cast<std::size_t>(biggest - 1)].pixelCount) biggest = l.id;
        for (const Layer& l : r->initialLayers.layers)
            if (l.id != biggest && graph->model()->deleteLayer(l.id)) victim = l.id;
        QVERIFY(victim);
        const std::vector<int> biggestSegments = sortedSegments(r->initialLayers.layers[static_cast<std::size_t>(biggest - 1)]);

        // A layout parameter reruns the layout: the same layer stays selected in the graph, the layout and the teaching panel.
        const auto click = [&](int node) {  // as a click in the editor: the node selected, then the signal
            graph->selectLayer(node);
            emit graph->layerSelected(node);
        };
        click(biggest);
        QVERIFY(selectedEverywhere(biggest));
        const int undoBefore = doc->undoStack()->index();
        auto* epsilon = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("epsilon")));
        epsilon->setValue(epsilon->value() + 0.05);
        QVERIFY(waitForRun(*window));
        r = window->shownResult();
        QCOMPARE(graph->selectedNodes().size(), std::size_t(1));
        const int kept = graph->selectedNodes().front();
        QCOMPARE(sortedSegments(r->initialLayers.layers[static_cast<std::size_t>(kept - 1)]), biggestSegments);
        QVERIFY2(selectedEverywhere(kept), "the layout view and the teaching panel follow the graph's selection");
        // A search shows the cards of other cuts before its best: the selection leaves with them and
        // comes back with the layer; a finished card without it lets it go.
        const CardResultPtr same = window->shownResult();
        auto otherCut = std::make_shared<CardResult>(*same);
        for (Layer& l : otherCut->initialLayers.layers) l.segments.push_back(-l.id);  // no layer of the same segments
        emit runner->stageReady(0, PipelineStage::Layout, otherCut, nullptr);
        QVERIFY(selectedEverywhere(0));
        emit runner->stageReady(0, PipelineStage::Layout, same, nullptr);
        QVERIFY2(selectedEverywhere(kept), "the best card brings the selection back");
        emit runner->stageReady(0, PipelineStage::Layout, otherCut, nullptr);
        emit runner->finished(0, otherCut, nullptr);
        emit runner->stageReady(0, PipelineStage::Layout, same, nullptr);
        QVERIFY(selectedEverywhere(0));
        emit runner->finished(0, same, nullptr);
        while (doc->undoStack()->index() > undoBefore) doc->undoStack()->undo();
        QVERIFY(waitForRun(*window));

        // The selected layer deleted: nothing is selected in any view afterwards.
        click(victim);
        QVERIFY(selectedEverywhere(victim));
        QVERIFY(window->layoutView()->selectedLayer() != 0);
        QVERIFY(graph->requestDelete(victim));
        QVERIFY(waitForRun(*window));
        QVERIFY2(selectedEverywhere(0), qPrintable(QStringLiteral("layout view still selects layer %1").arg(window->layoutView()->selectedLayer())));
        doc->undoStack()->undo();
        QVERIFY(waitForRun(*window));
        QVERIFY(selectedEverywhere(0));
    }

    void aHoldChoiceFromTheGraphMenuReachesTheCardSavesAndUndoes()
    {
        LayerGraphView* graph = window->layerGraphView();
        LayerGraphModel* model = graph->model();
        int node = 0;  // a layer off the ground, with a column below it for a strip to stand it on
        for (const LayerGraphModel::Node& n : model->nodes())
            if (model->isLayer(n.id) && model->holdByStrip(n.id) && (!graph->hasForecast(n.id) || graph->holdForecast(n.id).stripFits)) {
                node = n.id;
                break;
            }
        QVERIFY2(node, "every layer of the bunny touches the ground or has no column below it");
        const auto joined = [](const std::vector<std::string>& lines) {
            std::string s;
            for (const std::string& l : lines) s += l + "\n";
            return s;
        };
        QVERIFY(joined(window->shownResult()->refinementLog).find("you chose") == std::string::npos);
        const int steps = doc->undoStack()->index();

        // The node's context menu, as a right click opens it: "Hold this layer" › "Add a support strip here".
        QStringList offered;
        bool leaveEnabled = true, triggered = false;
        QTimer::singleShot(200, this, [&] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu) return;
            for (QAction* a : menu->actions())
                if (a->menu() && a->text() == LayerGraphView::tr("Hold this layer"))
                    for (QAction* h : a->menu()->actions()) {
                        offered << h->text();
                        if (h->text() == LayerGraphView::tr("Leave it to the program")) leaveEnabled = h->isEnabled();
                        if (h->text() == LayerGraphView::tr("Add a support strip here") && h->isEnabled()) {
                            h->trigger();
                            triggered = true;
                        }
                    }
            menu->close();
        });
        const QPoint at = graph->mapFromScene(graph->nodeCentre(node));
        QContextMenuEvent click(QContextMenuEvent::Mouse, at, graph->viewport()->mapToGlobal(at));
        QApplication::sendEvent(graph->viewport(), &click);
        QVERIFY2(triggered, qPrintable(offered.join(QStringLiteral(" | "))));
        QVERIFY(!leaveEnabled);  // nothing chosen yet
        QCOMPARE(doc->undoStack()->index(), steps + 1);
        QCOMPARE(doc->params().edits.size(), std::size_t(1));
        QCOMPARE(doc->params().edits[0].kind, GraphEdit::Kind::HoldStrip);
        QVERIFY(waitForRun(*window));
        // The refinement built it first, or says why it could not.
        const std::string log = joined(window->shownResult()->refinementLog);
        QVERIFY2(log.find("strip you chose") != std::string::npos, log.c_str());
        QCOMPARE(model->node(node)->request, HoldRequest::Kind::Strip);
        QVERIFY(model->holdAuto(node));  // now it can be left to the program again

        const QString file = tmp.filePath(QStringLiteral("hold.oaproj"));
        QVERIFY(window->saveProjectAs(file));
        const Project saved = loadProject(file.toStdString());
        QCOMPARE(saved.params.edits.size(), std::size_t(1));
        QCOMPARE(saved.params.edits[0].kind, GraphEdit::Kind::HoldStrip);
        {  // reopened, the project replays the choice: its first run builds the same strip
            StudioDocument doc2;
            PipelineRunner runner2;
            MainWindow other(&doc2, &runner2);
            QVERIFY(other.openFile(file));
            QVERIFY(waitForRun(other));
            const std::string replayed = joined(other.shownResult()->refinementLog);
            QVERIFY2(replayed.find("strip you chose") != std::string::npos, replayed.c_str());
            QCOMPARE(other.shownResult()->layout.front.pixels, window->shownResult()->layout.front.pixels);
            doc2.undoStack()->setClean();
        }

        doc->undoStack()->undo();
        QVERIFY(doc->params().edits.empty());
        QVERIFY(waitForRun(*window));
        QVERIFY(joined(window->shownResult()->refinementLog).find("you chose") == std::string::npos);
        QCOMPARE(model->node(node)->request, HoldRequest::Kind::None);
    }

    void aDragHintOfARigidRankMatchesWhatTheRerunFinds()
    {
        LayerGraphView* graph = window->layerGraphView();
        LayerGraphModel* model = graph->model();
        int node = 0, column = -1, hinted = 0;
        for (const LayerGraphModel::Node& n : model->nodes()) {
            if (!model->isLayer(n.id)) continue;
            const std::vector<int> hints = graph->rigidityHints(n.id);
            QCOMPARE(static_cast<int>(hints.size()), model->columnCount());
            for (int c = 0; c < model->columnCount(); ++c) {
                hinted += hints[static_cast<std::size_t>(c)] >= 0;
                if (!node && hints[static_cast<std::size_t>(c)] == 1 && model->moveToRank(n.id, c - 1)) {
                    node = n.id;
                    column = c;
                }
            }
        }
        QVERIFY2(hinted > 0, "no layer of the bunny got a hint");
        QVERIFY2(node, "no rank the graph allows keeps any layer rigid by the hint");
        const QPointF anchor = model->node(node)->anchorMm;
        QVERIFY(graph->requestMove(node, column - 1));
        QVERIFY(waitForRun(*window));
        // The rerun finds what the hint said: the layer keeps its place in the card, rigid, at that rank.
        const int after = layerAt(window->shownResult()->initialLayers, {anchor.x(), anchor.y()});
        QVERIFY(after > 0);
        const LayerGraphModel::Node* moved = model->node(after);
        QCOMPARE(moved->rank, column - 1);
        QCOMPARE(moved->rigidity, LayerGraphModel::Rigidity::Rigid);
        QVERIFY2(model->nodeOfCardLayer(moved->cardLayer) == after,
                 qPrintable(QStringLiteral("layer %1 went into card layer %2").arg(after).arg(moved->cardLayer)));
        doc->undoStack()->undo();
        QVERIFY(waitForRun(*window));
    }

    void selectingALayerSelectsItInEveryView()
    {
        // The teaching panel is a tab behind the graph: shown, it catches up with the card it skipped.
        auto* teachingDock = window->findChild<QDockWidget*>(QStringLiteral("dockTeaching"));
        QVERIFY(teachingDock);
        teachingDock->raise();
        QTRY_VERIFY(window->teachingPanel()->isVisible());
        // Shown, its pictures come from the worker with the next run's.
        auto* epsilon = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("epsilon")));
        const int undoBefore = doc->undoStack()->index();
        epsilon->setValue(epsilon->value() + 0.05);
        QVERIFY(waitForRun(*window));
        QVERIFY(runner->latestPictures() && runner->latestPictures()->teaching);
        while (doc->undoStack()->index() > undoBefore) doc->undoStack()->undo();
        QVERIFY(waitForRun(*window));
        const CardResultPtr r = window->shownResult();
        const Layer& first = r->initialLayers.layers.front();
        const int cardLayer = window->layerGraphView()->model()->node(first.id)->cardLayer;
        emit window->layerGraphView()->layerSelected(first.id);  // as a click in the editor does
        QCOMPARE(window->layoutView()->selectedLayer(), cardLayer);
        QCOMPARE(window->segmentCanvas()->selectedLabels().size(), static_cast<int>(first.segments.size()));
        QCOMPARE(window->teachingPanel()->selectedLayer(), first.id);
        // And back: a click on the layer in the layout view selects its node.
        window->layerGraphView()->selectLayer(0);
        emit window->layoutView()->layerSelected(cardLayer);
        QCOMPARE(window->layerGraphView()->selectedNodes().size(), std::size_t(1));
        window->segmentCanvas()->clearSelection();
        // The teaching panel's "Show motion" plays in the 3D preview.
        const std::vector<int> patches{2};
        emit window->teachingPanel()->showMotionRequested(patches);
        QCOMPARE(window->popupPreview()->motionPatches(), patches);
        QVERIFY(window->popupPreview()->isVisible());
    }

    void saveAndOpenRoundTripTheProjectExactly()
    {
        auto* epsilon = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("epsilon")));
        epsilon->setValue(0.75);
        QVERIFY(waitForRun(*window));
        const QString first = tmp.filePath(QStringLiteral("bunny.oaproj"));
        QVERIFY(window->saveProjectAs(first));
        QVERIFY(!window->isWindowModified());
        QVERIFY(window->windowTitle().startsWith(QLatin1String("bunny.oaproj")));

        StudioDocument doc2;
        PipelineRunner runner2;
        MainWindow other(&doc2, &runner2);
        QVERIFY(other.openFile(first));
        QCOMPARE(doc2.params().layout.epsilon, 0.75);
        QCOMPARE(doc2.params().merges.size(), doc->params().merges.size());
        QCOMPARE(doc2.models().size(), doc->models().size());
        QCOMPARE(doc2.models()[0].file.bytes, doc->models()[0].file.bytes);
        QCOMPARE(doc2.models()[0].mesh->triangles.size(), doc->models()[0].mesh->triangles.size());
        const QString second = tmp.filePath(QStringLiteral("again.oaproj"));
        QVERIFY(other.saveProjectAs(second));
        QCOMPARE(fileBytes(second), fileBytes(first));  // nothing lost or changed on the way
        QVERIFY(waitForRun(other));
        QCOMPARE(other.segmentCount(), window->segmentCount());
    }

    void aBrokenProjectIsRefusedAndLeftAlone()
    {
        const QString broken = tmp.filePath(QStringLiteral("broken.oaproj"));
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"origamic-project\", \"version\": 1, \"models\": [");
        f.close();
        const QByteArray bytes = fileBytes(broken);
        prompts.clear();
        answer = QMessageBox::Ok;
        const std::size_t models = doc->models().size();
        QVERIFY(!window->openFile(broken));
        QCOMPARE(prompts.size(), 1);  // the user was told
        QCOMPARE(fileBytes(broken), bytes);
        QCOMPARE(doc->models().size(), models);  // the open document is untouched
    }

    void closingWithUnsavedChangesAsksAndCancelKeepsTheWindow()
    {
        auto* kappa = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("kappa")));
        kappa->setValue(8);
        QVERIFY(window->isWindowModified());
        prompts.clear();
        answer = QMessageBox::Cancel;
        QVERIFY(!window->close());
        QCOMPARE(prompts.size(), 1);
        QVERIFY(window->isVisible());
        QVERIFY(waitForRun(*window));
    }

    void autosaveLeavesARecoveryCopyThatOnlyACrashOrphans()
    {
        const QString copy = window->autosaveNow();
        QVERIFY(!copy.isEmpty());
        QVERIFY(QFile::exists(copy));
        QVERIFY(!MainWindow::orphanedRecoveryFiles().contains(copy));  // this studio still owns it
        // A copy without a live owner is what a crashed studio leaves behind.
        const QString orphan = QFileInfo(copy).absolutePath() + QStringLiteral("/autosave-999999999.oaproj");
        QFile::remove(orphan);
        QVERIFY(QFile::copy(copy, orphan));
        QVERIFY(MainWindow::orphanedRecoveryFiles().contains(orphan));
        StudioDocument doc3;
        PipelineRunner runner3;
        MainWindow recovered(&doc3, &runner3);
        QVERIFY(recovered.restoreRecovery(orphan));
        QCOMPARE(doc3.params().layers.kappaMm, 8.0);  // the unsaved edit survived
        QCOMPARE(doc3.filePath(), doc->filePath());     // under the project it was autosaved from
        QVERIFY(doc3.isModified());                     // and not saved there yet
        QVERIFY(recovered.windowTitle().startsWith(QLatin1String("bunny.oaproj")));
        QFile::remove(orphan);
    }

    void aNewerRequestStopsTheStaleRunOnceTheEditsSettle()
    {
        PipelineRunner solo;
        QSignalSpy finished(&solo, &PipelineRunner::finished);
        PipelineInput first = doc->input();
        first.params.card.pxPerMm = 6;  // seconds of work with the cuts searched: it cannot end before the edits settle
        first.params.shape.searchDepthBands = true;
        first.revisions.scene += 1000;
        PipelineInput second = doc->input();
        second.params.layers.kappaMm = 9;
        second.revisions.layout += 1000;  // a different layout input
        const quint64 stale = solo.request(first);
        const quint64 fresh = solo.request(second);
        QVERIFY(fresh > stale);
        QTRY_VERIFY_WITH_TIMEOUT(!solo.isBusy(), runTimeoutMs);
        QTest::qWait(200);  // anything still queued from the stale run would arrive now
        QCOMPARE(finished.size(), 1);
        QCOMPARE(finished.first().first().toULongLong(), fresh);
        QCOMPARE(solo.latest()->layout.layers.layers.empty(), false);
        // The worker fitted the card's outline, so the window only draws it: the same curves a fresh fit gives.
        QVERIFY(solo.latest()->outline != nullptr);
        const CardOutline refit = outlineOf(solo.latest()->layout);
        QCOMPARE(solo.latest()->outline->cuts.size(), refit.cuts.size());
        QCOMPARE(solo.latest()->outline->folds.size(), refit.folds.size());
        QVERIFY(!refit.cuts.empty());
    }

    void theWorkerMakesThePicturesTheViewsSwapIn()
    {
        // Issue 14: a finished run comes with the views' pictures made on the worker thread; swapped in
        // they draw what the views draw when they make the pictures themselves, tooltips and forecasts too.
        PipelineRunner solo;
        QSignalSpy finished(&solo, &PipelineRunner::finished);
        PipelineInput input = doc->input();
        input.revisions.scene += 3000;
        solo.request(input);
        QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), runTimeoutMs);
        const CardResultPtr card = solo.latest();
        const CardPicturesPtr pictures = solo.latestPictures();
        QVERIFY(card && pictures && !card->layout.patches.empty());
        QVERIFY(pictures->segments && pictures->layout && pictures->graph && pictures->preview && pictures->current);
        QVERIFY2(pictures->madeOn != std::this_thread::get_id(), "the pictures were made on the GUI thread");

        SegmentCanvas swappedCanvas, ownCanvas;
        for (SegmentCanvas* c : {&swappedCanvas, &ownCanvas}) c->resize(700, 500);
        swappedCanvas.setPicture(pictures->segments);
        ownCanvas.setResult(card->shape, card->projection.card);
        QCOMPARE(differingPixels(swappedCanvas.grab().toImage(), ownCanvas.grab().toImage()), 0);

        LayoutView swappedLayout, ownLayout;
        for (LayoutView* v : {&swappedLayout, &ownLayout}) v->resize(700, 800);
        swappedLayout.setCard(*card, pictures->layout);
        ownLayout.setCard(*card);
        QCOMPARE(differingPixels(swappedLayout.grab().toImage(), ownLayout.grab().toImage()), 0);

        LayerGraphView swappedGraph, ownGraph;
        for (LayerGraphView* g : {&swappedGraph, &ownGraph}) {
            g->resize(1000, 500);
            g->setLayoutParams(input.params.layout);
        }
        swappedGraph.setCard(card, pictures->graph);
        ownGraph.setCard(card);  // its forecasts re-laid out here, on the GUI thread
        QCOMPARE(differingPixels(swappedGraph.grab().toImage(), ownGraph.grab().toImage()), 0);
        QCOMPARE(swappedGraph.model()->layerCount(), ownGraph.model()->layerCount());
        for (int n = 0; n <= swappedGraph.model()->backdrop(); ++n) QCOMPARE(swappedGraph.nodeToolTip(n), ownGraph.nodeToolTip(n));

        StudioDocument spare;
        SuggestionsPanel swappedPanel(&spare), ownPanel(&spare);
        swappedPanel.setCurrentCard(*pictures->current);
        ownPanel.setCurrentCard(*card);
        const auto current = [](SuggestionsPanel& p) { return p.findChild<QLabel*>(QStringLiteral("currentCardPicture"))->pixmap().toImage(); };
        QVERIFY(!current(ownPanel).isNull());
        QCOMPARE(differingPixels(current(swappedPanel), current(ownPanel)), 0);

        PopupPreview swappedPreview, ownPreview;
        for (PopupPreview* p : {&swappedPreview, &ownPreview}) {
            p->resize(700, 600);
            p->show();
            QVERIFY(QTest::qWaitForWindowExposed(p));
        }
        swappedPreview.setCard(card, pictures->preview);
        ownPreview.setCard(card);
        QCoreApplication::processEvents();
        const QImage a = swappedPreview.vtkWidget()->grabScene(), b = ownPreview.vtkWidget()->grabScene();
        QVERIFY(!a.isNull() && distinctColours(a) > 20);
        QCOMPARE(differingPixels(a, b), 0);

        // The teaching panel's pictures are made only while it is shown (tens of MB at 1024²): then in
        // the worker too, and they draw every step as the panel's own do.
        QVERIFY(!pictures->teaching);
        solo.setTeachingShown(true);
        ++input.revisions.layout;
        finished.clear();
        solo.request(input);
        QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), runTimeoutMs);
        const CardPicturesPtr withTeaching = solo.latestPictures();
        QVERIFY(withTeaching && withTeaching->teaching);
        QVERIFY(withTeaching->madeOn != std::this_thread::get_id());
        TeachingPanel swappedTeaching, ownTeaching;
        swappedTeaching.setCard(*solo.latest(), withTeaching->teaching);
        ownTeaching.setCard(*solo.latest());
        QCOMPARE(swappedTeaching.model()->layerCount(), ownTeaching.model()->layerCount());
        for (int step = 0; step < ownTeaching.stepCount(); ++step) {
            QVERIFY(!ownTeaching.stepImage(step).isNull());
            QCOMPARE(differingPixels(swappedTeaching.stepImage(step), ownTeaching.stepImage(step)), 0);
        }
    }

    void editsFasterThanTheWorkerLetItsRunFinish()
    {
        // Issue 14: coalesce, do not queue. While edits keep coming (a drag's steps, one a frame) the run
        // going on is finished and shown, only the newest edit waits, and it runs next.
        PipelineRunner solo;
        QSignalSpy started(&solo, &PipelineRunner::started);
        QSignalSpy finished(&solo, &PipelineRunner::finished);
        PipelineInput input = doc->input();
        input.revisions.scene += 2000;
        const quint64 first = solo.request(input);
        QElapsedTimer clock;
        clock.start();
        int edits = 0;
        while (finished.isEmpty() && clock.elapsed() < runTimeoutMs) {
            QTest::qWait(16);
            input.params.layers.kappaMm = 5 + 0.01 * (++edits % 100);
            ++input.revisions.layout;
            solo.request(input);
        }
        QVERIFY2(!finished.isEmpty(), "edits that kept coming starved the run going on");
        QCOMPARE(finished.first().first().toULongLong(), first);
        QVERIFY2(edits >= 2, qPrintable(QString::number(edits)));
        const quint64 newest = solo.request(input);
        QTRY_VERIFY_WITH_TIMEOUT(!solo.isBusy(), runTimeoutMs);
        QTest::qWait(200);
        qInfo("%d edits while the first run went on: %d runs started, %d finished", edits,
              static_cast<int>(started.size()), static_cast<int>(finished.size()));
        QCOMPARE(finished.last().first().toULongLong(), newest);
        QVERIFY2(started.size() <= 3, qPrintable(QString::number(started.size())));  // the first, the newest at its end, the last
        QVERIFY2(started.size() - finished.size() <= 1, "more than one run was started and stopped");
    }

    void aLayoutChangeUnderTheCutSearchGivesTheCardAFreshRunGives()
    {
        // The cut search chooses the segments by each cut's card, so κ may choose another cut: after a
        // layout-only edit the card must be the one a fresh run of the same input makes, not one laid
        // out on the cut chosen under the old κ (a saved and reopened project would show another card).
        PipelineInput before = doc->input();
        before.params.shape.searchDepthBands = true;
        before.params.card.pxPerMm = 2;
        before.revisions.scene += 3000;
        PipelineRunner solo;
        solo.request(before);
        QTRY_VERIFY_WITH_TIMEOUT(!solo.isBusy(), runTimeoutMs);
        PipelineInput after = before;
        after.params.layers.kappaMm = 9;
        ++after.revisions.layout;
        solo.request(after);
        QTRY_VERIFY_WITH_TIMEOUT(!solo.isBusy(), runTimeoutMs);
        PipelineRunner fresh;
        fresh.request(after);
        QTRY_VERIFY_WITH_TIMEOUT(!fresh.isBusy(), runTimeoutMs);
        const CardResult& edited = *solo.latest();
        const CardResult& made = *fresh.latest();
        QVERIFY(!made.refinementLog.empty() && !edited.refinementLog.empty());
        QCOMPARE(QString::fromStdString(edited.refinementLog.front()), QString::fromStdString(made.refinementLog.front()));
        QVERIFY2(edited.layout.sheet.pixels == made.layout.sheet.pixels, "the edited card's sheet is not the fresh run's");
        QCOMPARE(edited.layout.layers.layers.size(), made.layout.layers.layers.size());
    }

    void aLightDragQueuesNoRuns()
    {
        // Issue 14: a drag sends a light every frame. The run going on is finished while the drag goes
        // on and only the newest light waits; once the drag stops a run of an older light is stopped
        // for it. So no run but the last in flight is started and dropped, at most one more starts
        // after the drag, and the card shown is the newest request's.
        QVERIFY(waitForRun(*window));
        QSignalSpy started(runner, &PipelineRunner::started);
        QSignalSpy finished(runner, &PipelineRunner::finished);
        // The verdict of each card shown, and whether a newer request was waiting when it came.
        const auto* verdict = window->findChild<QLabel*>(QStringLiteral("cardState"));
        QVERIFY(verdict);
        QList<QPair<bool, QString>> verdicts;
        const QMetaObject::Connection seen = connect(runner, &PipelineRunner::finished, this, [&] {
            verdicts.append({runner->isBusy(), verdict->text()});
        });
        constexpr int frames = 30;
        QWidget* gl = window->modelLightView()->vtkWidget();
        const QPoint from(gl->width() / 3, gl->height() / 2);
        QTest::mousePress(gl, Qt::LeftButton, Qt::ShiftModifier, from);  // Shift+drag moves the light
        const Vec3 lightBefore = doc->params().shape.light;
        QPoint at = from;
        for (int i = 0; i < frames; ++i) {
            at += QPoint(4, (i % 10) - 4);  // the light swings across the viewer's hemisphere, 60 frames a second
            QTest::mouseMove(gl, at);
            if (i == 0)
                QVERIFY2(verdict->text().endsWith(QStringLiteral("(updating…)")),
                         qPrintable(verdict->text() + QStringLiteral(": the card shown is no longer the document's")));
            QTest::qWait(16);
        }
        QTest::mouseRelease(gl, Qt::LeftButton, Qt::ShiftModifier, at);
        QVERIFY2(doc->params().shape.light.x != lightBefore.x || doc->params().shape.light.y != lightBefore.y,
                 "the drag did not move the light");
        const int duringDrag = static_cast<int>(started.size());
        QVERIFY(waitForRun(*window));
        QTest::qWait(200);  // anything still queued would start now
        const int afterDrag = static_cast<int>(started.size()) - duringDrag;
        qInfo("%d light changes: %d runs started during the drag, %d after it, %d finished", frames, duringDrag,
              afterDrag, static_cast<int>(finished.size()));
        QVERIFY2(afterDrag <= 1, qPrintable(QString::number(afterDrag)));
        QVERIFY2(started.size() - finished.size() <= 1,
                 qPrintable(QStringLiteral("%1 runs started, %2 finished").arg(started.size()).arg(finished.size())));
        QVERIFY(!finished.isEmpty());
        disconnect(seen);
        QCOMPARE(verdicts.size(), static_cast<int>(finished.size()));
        for (const auto& [busy, text] : verdicts)
            QVERIFY2(text.endsWith(QStringLiteral("(updating…)")) == busy, qPrintable(text));
        QVERIFY2(!verdicts.last().first && verdict->text().startsWith(QStringLiteral("Rigid card")), qPrintable(verdict->text()));
        const quint64 newest = started.last().first().toULongLong();
        QCOMPARE(finished.last().first().toULongLong(), newest);
        QCOMPARE(runner->lastFinished(), newest);
        QCOMPARE(window->shownResult(), runner->latest());
        const Vec3 light = doc->params().shape.light;
        const Vec3 shownLight = window->modelLightView()->light();
        QVERIFY(std::abs(light.x - shownLight.x) < 1e-9 && std::abs(light.z - shownLight.z) < 1e-9);
    }

    void importAddsAModelAndUndoRemovesIt()
    {
        const QString cow = QStringLiteral(ORIGAMIC_TEST_MESH_DIR) + QStringLiteral("/cow.off");
        const std::size_t before = doc->models().size();
        QVERIFY(window->importModel(cow));
        QCOMPARE(doc->models().size(), before + 1);
        QVERIFY(waitForRun(*window));
        QCOMPARE(window->shownResult()->projection.modelToCard.size(), before + 1);
        doc->undoStack()->undo();
        QCOMPARE(doc->models().size(), before);
        QVERIFY(waitForRun(*window));
        QCOMPARE(window->shownResult()->projection.modelToCard.size(), before);
    }

    void aBadModelFileIsReportedByName()
    {
        const QString bad = tmp.filePath(QStringLiteral("bad.obj"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        f.close();
        prompts.clear();
        answer = QMessageBox::Ok;
        const std::size_t before = doc->models().size();
        QVERIFY(!window->importModel(bad));
        QCOMPARE(prompts.size(), 1);
        QVERIFY2(promptTexts.last().contains(QLatin1String("bad.obj")) && promptTexts.last().contains(QLatin1String("3")),
                 qPrintable(promptTexts.last()));
        QCOMPARE(doc->models().size(), before);
    }

    // The first model into an empty window: the status bar says the card is being made, not that there is no model.
    void aFirstModelIsNotCalledMissingWhileItsCardIsMade()
    {
        Studio studio;
        studio.window()->show();
        const auto* verdict = studio.window()->findChild<QLabel*>(QStringLiteral("cardState"));
        QVERIFY(verdict);
        QVERIFY(studio.window()->openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL)));
        QVERIFY2(!verdict->text().startsWith(QLatin1String("No model")), qPrintable(verdict->text()));
        QVERIFY(waitForRun(*studio.window()));
        QVERIFY2(verdict->text().startsWith(QLatin1String("Rigid card")), qPrintable(verdict->text()));
    }

    void switchingTheLanguageRebuildsTheWindowAndKeepsTheWork()
    {
        Studio studio;
        studio.window()->show();
        QVERIFY(studio.window()->openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL)));
        QVERIFY(waitForRun(*studio.window()));
        auto* kappa = qobject_cast<QDoubleSpinBox*>(studio.window()->parametersPanel()->editorOf(QStringLiteral("kappa")));
        kappa->setValue(7);
        QVERIFY(waitForRun(*studio.window()));
        const CardResultPtr shown = studio.window()->shownResult();
        const QString english = studio.window()->menuBar()->actions().first()->text();
        QCOMPARE(english, QStringLiteral("&File"));
        studio.switchLanguage(QStringLiteral("zh_CN"));
        MainWindow* zh = studio.window();
        const QString chinese = zh->menuBar()->actions().first()->text();
        QVERIFY2(chinese != english && chinese.contains(QStringLiteral("(&F)")), qPrintable(chinese));
        QVERIFY(zh->windowTitle().contains(QStringLiteral("Origamic")));
        QCOMPARE(studio.document()->params().layers.kappaMm, 7.0);  // the work carries over
        QCOMPARE(studio.document()->undoStack()->index(), 1);
        QCOMPARE(zh->shownResult(), shown);  // shown at once, no rerun needed
        // With its verdict in the new language, and export still allowed for a rigid card.
        const auto* verdict = zh->findChild<QLabel*>(QStringLiteral("cardState"));
        QVERIFY(verdict);
        QVERIFY2(!verdict->text().isEmpty(), "the rebuilt window shows no verdict");
        if (shown->rigid()) {
            QVERIFY2(verdict->text().contains(QStringLiteral("刚性")), qPrintable(verdict->text()));
            int exports = 0;
            for (QAction* a : zh->findChildren<QAction*>())
                if (a->objectName().startsWith(QLatin1String("export-"))) {
                    ++exports;
                    QVERIFY2(a->isEnabled(), qPrintable(a->objectName()));
                }
            QCOMPARE(exports, 4);
        }
        saveShot(zh->grab().toImage(), QStringLiteral("main-window-zh_CN.png"));
        // The studio's PDF speaks the window's language.
        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (!pdftotext.isEmpty() && zh->shownResult()->rigid()) {
            const QString pdf = tmp.filePath(QStringLiteral("card-zh_CN.pdf"));
            QVERIFY(zh->exportCard(pdf));
            QProcess text;
            text.start(pdftotext, {pdf, QStringLiteral("-")});
            QVERIFY(text.waitForFinished(30000));
            const QString words = QString::fromUtf8(text.readAllStandardOutput());
            QVERIFY2(words.contains(QCoreApplication::translate("PrintedCard", "Mountain fold"))
                         && words.contains(QStringLiteral("山")),
                     qPrintable(words.left(400)));
        }
        studio.switchLanguage(QStringLiteral("zh_TW"));
        saveShot(studio.window()->grab().toImage(), QStringLiteral("main-window-zh_TW.png"));
        studio.switchLanguage(QString());
        QCOMPARE(studio.window()->menuBar()->actions().first()->text(), english);
        studio.document()->undoStack()->setClean();  // nothing to ask about on close
    }

    void aGraphEditUndoesAfterTheWindowItWasMadeInIsGone()
    {
        // Found by ui.stress_session: a language switch deletes the window and builds another on the same
        // document; the edit's undo command called back into the deleted window and crashed. The first
        // window lives in memory the test owns, overwritten once it is destroyed, so a command still
        // holding it crashes every time, not only when the heap happens to reuse the memory.
        StudioDocument ownDoc;
        PipelineRunner ownRunner;
        auto storage = std::make_unique<std::aligned_storage_t<sizeof(MainWindow), alignof(MainWindow)>>();
        auto* first = new (storage.get()) MainWindow(&ownDoc, &ownRunner);
        QVERIFY(first->openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL)));
        QVERIFY(waitForRun(*first));
        LayerGraphView* graph = first->layerGraphView();
        const int layers = graph->model()->layerCount();
        int victim = 0;
        for (int node = 1; node <= layers && !victim; ++node)
            if (graph->model()->deleteLayer(node)) victim = node;
        QVERIFY(victim);
        QVERIFY(graph->requestDelete(victim));
        QCOMPARE(ownDoc.params().edits.size(), std::size_t(1));
        QVERIFY(waitForRun(*first));
        first->~MainWindow();
        std::memset(static_cast<void*>(storage.get()), 0xff, sizeof(MainWindow));
        MainWindow second(&ownDoc, &ownRunner);
        ownDoc.undoStack()->undo();
        QVERIFY(ownDoc.params().edits.empty());
        QVERIFY(waitForRun(second));
        QCOMPARE(second.layerGraphView()->model()->layerCount(), layers);  // the undo reran the pipeline
        ownDoc.undoStack()->redo();
        QCOMPARE(ownDoc.params().edits.size(), std::size_t(1));
        QVERIFY(waitForRun(second));
        QCOMPARE(second.layerGraphView()->model()->layerCount(), layers - 1);
        ownDoc.undoStack()->setClean();
    }

    void cannyThresholdsStayInOrderSoTheWorkCanAlwaysBeSaved()
    {
        // Found by ui.stress_session: canny-low above canny-high stopped the pipeline and made Save and
        // autosave fail ("--canny-low: must be in [0, --canny-high]"), so the work could not be kept.
        auto* low = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("canny-low")));
        auto* high = qobject_cast<QDoubleSpinBox*>(window->parametersPanel()->editorOf(QStringLiteral("canny-high")));
        QVERIFY(low && high);
        const double low0 = doc->params().shape.cannyLow, high0 = doc->params().shape.cannyHigh;
        const int steps = doc->undoStack()->index();
        high->setValue(0.3);
        low->setValue(0.5);  // above the high threshold: stops at it
        QCOMPARE(doc->params().shape.cannyLow, 0.3);
        QCOMPARE(low->value(), 0.3);  // the panel shows what the document holds
        low->setValue(0.2);
        high->setValue(0.1);  // below the low threshold: stops at it
        QCOMPARE(doc->params().shape.cannyHigh, 0.2);
        QCOMPARE(high->value(), 0.2);
        QCOMPARE(doc->params().shape.cannyLow, 0.2);
        QCOMPARE(doc->undoStack()->index(), steps + 4);
        QVERIFY(window->saveProjectAs(tmp.filePath(QStringLiteral("canny.oaproj"))));
        QVERIFY(!window->autosaveNow().isEmpty());
        doc->undoStack()->undo();
        QCOMPARE(doc->params().shape.cannyHigh, 0.3);
        doc->undoStack()->redo();  // the same stop again
        QCOMPARE(doc->params().shape.cannyHigh, 0.2);
        for (int i = 0; i < 4; ++i) doc->undoStack()->undo();
        QCOMPARE(doc->params().shape.cannyLow, low0);
        QCOMPARE(doc->params().shape.cannyHigh, high0);
        QVERIFY(waitForRun(*window));
        QVERIFY2(!window->shownResult()->layout.sheet.empty(), "the card was not made again");
    }

    void exportWritesTheCard()
    {
        const QString svg = tmp.filePath(QStringLiteral("card.svg"));
        QVERIFY(window->exportCard(svg));
        const QByteArray text = fileBytes(svg);
        QVERIFY(text.contains("class=\"cut\""));
        QVERIFY(text.contains("class=\"mountain\""));
        const QString pdf = tmp.filePath(QStringLiteral("card.pdf"));
        QVERIFY(window->exportCard(pdf));
        QVERIFY(fileBytes(pdf).startsWith("%PDF"));
        // The same assembly page as the command line's: the steps on page 2.
        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (!pdftotext.isEmpty()) {
            QProcess text;
            text.start(pdftotext, {QStringLiteral("-f"), QStringLiteral("2"), pdf, QStringLiteral("-")});
            QVERIFY(text.waitForFinished(30000));
            const QString page2 = QString::fromUtf8(text.readAllStandardOutput());
            QVERIFY2(page2.contains(QStringLiteral("Fold the valley folds")), qPrintable(page2.left(400)));
        }
        // A5 from Preferences reaches the PDF writer: the 150 x 200 mm sheet does not fit it at 1:1.
        QSettings().setValue(settings::paperSize, QStringLiteral("A5"));
        const int asked = promptTexts.size();
        QVERIFY(!window->exportCard(tmp.filePath(QStringLiteral("card-a5.pdf"))));
        QSettings().remove(settings::paperSize);
        QCOMPARE(promptTexts.size(), asked + 1);
        QVERIFY2(promptTexts.back().contains(QStringLiteral("A5 (148 x 210 mm)")), qPrintable(promptTexts.back()));
    }

    void cleanupTestCase()
    {
        answer = QMessageBox::Discard;
        window->close();
        delete window;
        delete runner;
        delete doc;
    }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
