// A seeded random session of the whole studio under Xvfb (issue 16): parameter edits and slider
// drags, light and rotation drags in the model view, segment merges, layer-graph edits, undo and
// redo bursts, a second model imported, language switches, save and reopen, export — mostly while
// the previous edit's rerun is still going. Afterwards: the worker is idle and, with the studio gone,
// joined; the same history replayed in a fresh window gives the same card (SVG bytes); the saved
// project reopens to the same state.
//
// ORIGAMIC_STRESS_SEED picks the session (default 16), ORIGAMIC_STRESS_ACTIONS its length (default
// 200); every failure names both, so `ORIGAMIC_STRESS_SEED=S ORIGAMIC_STRESS_ACTIONS=N` replays it (the
// same actions; what they hit also depends on how far each rerun got). A long run needs Qt Test's
// 300 s limit raised: QTEST_FUNCTION_TIMEOUT=3600000 (milliseconds).

#include "commands/DocumentCommands.h"
#include "document/Parameters.h"
#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "graph/LayerGraphModel.h"
#include "locale/PrintTexts.h"
#include "output/CardOutline.h"
#include "output/Export.h"
#include "views/LayerGraphView.h"
#include "views/ModelLightView.h"
#include "views/ParametersPanel.h"
#include "views/SegmentCanvas.h"
#include "vtk/VtkOpenGLWidget.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"
#include "window/Studio.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

using namespace origamic;
using namespace origamic::ui;

namespace {

constexpr int runTimeoutMs = 120000;

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Whether a thread of this process with kernel id `tid` is still running.
bool threadAlive(long tid) { return tid > 0 && QFileInfo::exists(QStringLiteral("/proc/self/task/%1").arg(tid)); }

/// The runner's worker thread id, once the worker has started.
long workerOf(const PipelineRunner& runner)
{
    QElapsedTimer t;
    t.start();
    while (runner.workerThreadId() == 0 && t.elapsed() < 10000) QTest::qWait(5);
    return runner.workerThreadId();
}

QString number(double v) { return QString::number(v, 'g', 17); }
QString point(Vec2 p) { return number(p.x) + QLatin1Char(',') + number(p.y); }

/// Everything the pipeline reads from a document, as text: equal text, equal inputs.
QString stateOf(const StudioDocument& doc)
{
    QStringList lines;
    for (const ParameterInfo& info : parameterTable())
        lines << QStringLiteral("%1 = %2").arg(QLatin1String(info.key), number(info.get(doc.params())));
    const Vec3 l = doc.params().shape.light;
    lines << QStringLiteral("light = %1 %2 %3").arg(number(l.x), number(l.y), number(l.z));
    for (const MergeGroup& g : doc.params().merges) {
        QStringList pts;
        for (const Vec2& p : g) pts << point(p);
        lines << QStringLiteral("merge ") + pts.join(QLatin1Char(' '));
    }
    for (const GraphEdit& e : doc.params().edits)
        lines << QStringLiteral("edit %1 %2 %3 %4 %5")
                     .arg(static_cast<int>(e.kind))
                     .arg(point(e.anchorMm), point(e.otherMm))
                     .arg(e.rank)
                     .arg(e.removeFromCard);
    for (const ModelEntry& m : doc.models()) {
        const Placement& p = m.placement;
        lines << QStringLiteral("model %1 (%2 triangles) rotation %3 %4 %5 offset %6 %7 %8 scale %9")
                     .arg(QFileInfo(m.path).fileName())
                     .arg(m.mesh->triangles.size())
                     .arg(number(p.rotationDeg.x), number(p.rotationDeg.y), number(p.rotationDeg.z))
                     .arg(number(p.offsetMm.x), number(p.offsetMm.y), number(p.offsetMm.z), number(p.scale));
    }
    return lines.join(QLatin1Char('\n'));
}

/// One undoable thing the session did, in a form a fresh window can be given again.
struct Step {
    enum class Kind { Parameter, Light, Rotation, Merge, GraphEdit, Import, Undo, Redo };
    explicit Step(Kind k) : kind(k) {}
    Kind kind;
    QString key;  ///< Parameter: its key.
    double value = 0;
    Vec3 vector;  ///< Light: the direction; Rotation: degrees.
    int model = 0;  ///< Rotation: which model.
    MergeGroup merge;
    GraphEdit edit;
    QString path;  ///< Import.
    int count = 0;  ///< Undo, Redo: how many steps.
};

/// How a run of one window ended: the card, or the message it stopped with.
struct Outcome {
    CardResultPtr card;
    QString failure;
};

/// Follows a runner's newest outcome (the runner keeps only its newest card, not a failure).
class OutcomeWatch {
public:
    explicit OutcomeWatch(PipelineRunner* runner)
    {
        QObject::connect(runner, &PipelineRunner::finished, runner, [this](quint64, const CardResultPtr& r) {
            last_ = {r, QString()};
        });
        QObject::connect(runner, &PipelineRunner::failed, runner, [this](quint64, const QString& message) {
            last_ = {nullptr, message};
        });
    }
    const Outcome& last() const { return last_; }

private:
    Outcome last_;
};

/// Waits until `runner` has finished (or failed on) its newest request.
bool waitIdle(PipelineRunner* runner)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < runTimeoutMs) {
        QTest::qWait(20);
        if (!runner->isBusy()) return true;
    }
    return false;
}

/// The card of an outcome as SVG bytes, written as File › Export writes it (rigid or not).
QByteArray svgOf(const Outcome& outcome, const QString& path)
{
    if (!outcome.card) return QByteArray("failed: ") + outcome.failure.toUtf8();
    const CardResult& card = *outcome.card;
    if (card.layout.sheet.empty()) return QByteArray("no sheet: ") + QByteArray::fromStdString(card.failure);
    const CardOutline outline = card.outline ? *card.outline : outlineOf(card.layout);
    ExportOptions options;  // as MainWindow::exportCard sets them, for the default A4 paper
    options.texts = printTexts();
    writeSvg(card.layout, outline, path.toStdString(), options);
    return fileBytes(path);
}

/// The parameters every session starts from: a postcard at 2 px/mm keeps each rerun well under a second.
PipelineParams startingParams()
{
    PipelineParams p;
    p.card.widthMm = 100;
    p.card.heightMm = 148;
    p.card.pxPerMm = 2;
    return p;
}

} // namespace

class StressSessionTest : public QObject {
    Q_OBJECT

    QTemporaryDir tmp;
    quint64 seed = 16;
    int actions = 200;
    std::mt19937_64 rng;
    Studio* studio = nullptr;
    QStringList unexpected;  ///< Errors the window reported that no action expected.
    bool refusalExpected = false;
    QString startFile;  ///< What the replay opens first: the model, or the project last reopened.
    PipelineParams startParams;
    std::vector<Step> steps;  ///< Since startFile was opened.
    QStringList meshes;
    QMap<QString, int> tally;  ///< Actions done, by name.
    int saves = 0, exports = 0, refusedExports = 0, waits = 0, replays = 0, replayedSteps = 0;
    OutcomeWatch* sessionWatch = nullptr;  ///< The studio's newest outcome.
    QByteArray lastReplayedSvg;  ///< The session's card at the last replay check.
    double lastEdited = 0;  ///< The value the parameters panel reported last.
    long replayWorker = 0;  ///< The last replay runner's worker thread.

    QString where(int action) const
    {
        return QStringLiteral("seed %1, action %2 of %3 (ORIGAMIC_STRESS_SEED=%1 ORIGAMIC_STRESS_ACTIONS=%3)")
            .arg(seed)
            .arg(action)
            .arg(actions);
    }

    int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
    double uniformReal(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    bool chance(double p) { return uniformReal(0, 1) < p; }

    MainWindow* w() const { return studio->window(); }
    StudioDocument* doc() const { return studio->document(); }
    QUndoStack* undo() const { return doc()->undoStack(); }

    void watchWindow(MainWindow* window)
    {
        window->setPrompt([this](const QString& title, const QString& text, QMessageBox::StandardButtons buttons) {
            if (!refusalExpected) unexpected << title + QStringLiteral(": ") + text;
            return buttons.testFlag(QMessageBox::Discard) ? QMessageBox::Discard : QMessageBox::Ok;
        });
        window->setFileChooser([](bool, const QString&, const QString&) { return QString(); });
        // What the user asked for, which the command keeps even when the document takes less (canny-low
        // above canny-high stops at it) or nothing (a drag back to where it started).
        connect(window->parametersPanel(), &ParametersPanel::parameterEdited, this,
                [this](const ParameterInfo*, double value, quint64) { lastEdited = value; });
    }

    /// Value for a parameter: mostly near its default, sometimes anywhere in its range. The card's size
    /// and resolution stay in what a 2-core machine reruns quickly.
    double valueFor(const ParameterInfo& info)
    {
        const QString key = QLatin1String(info.key);
        if (key == QLatin1String("px-per-mm")) return uniform(2, 6) * 0.5;
        if (key == QLatin1String("card-width") || key == QLatin1String("card-height")) return uniform(16, 40) * 5.0;
        const double def = info.get(startingParams());
        const double span = info.maximum - info.minimum;
        double v = chance(0.75) ? def + uniformReal(-0.15, 0.15) * span : uniformReal(info.minimum, info.maximum);
        v = std::clamp(v, info.minimum, info.maximum);
        return info.decimals == 0 ? std::round(v) : v;
    }

    /// Whether the action left exactly one new command on top of the undo stack (a redo branch it cut off is gone).
    bool pushedOne(int indexBefore) const
    {
        return undo()->index() == indexBefore + 1 && undo()->count() == undo()->index();
    }

    // --- the actions; each returns false when it found nothing to do ---------------------------

    bool editParameter()
    {
        const auto& table = parameterTable();
        const ParameterInfo& info = table[static_cast<std::size_t>(uniform(0, static_cast<int>(table.size()) - 1))];
        QWidget* editor = w()->parametersPanel()->editorOf(QLatin1String(info.key));
        if (!editor) return false;
        const int index = undo()->index();
        if (auto* spin = qobject_cast<QDoubleSpinBox*>(editor)) spin->setValue(valueFor(info));
        else if (auto* combo = qobject_cast<QComboBox*>(editor)) combo->setCurrentIndex(uniform(0, combo->count() - 1));
        else return false;
        if (!pushedOne(index)) return false;
        Step s(Step::Kind::Parameter);
        s.key = QLatin1String(info.key);
        s.value = lastEdited;
        steps.push_back(s);
        return true;
    }

    bool dragSlider()
    {
        const QList<QSlider*> sliders = w()->parametersPanel()->findChildren<QSlider*>();
        if (sliders.isEmpty()) return false;
        QSlider* slider = sliders[uniform(0, static_cast<int>(sliders.size()) - 1)];
        const ParameterInfo* info = nullptr;
        for (const ParameterInfo& p : parameterTable()) {
            QWidget* editor = w()->parametersPanel()->editorOf(QLatin1String(p.key));
            if (editor && editor->toolTip() == slider->toolTip()) info = &p;
        }
        if (!info) return false;
        const int index = undo()->index();
        slider->setSliderDown(true);
        emit slider->sliderPressed();
        for (int i = uniform(1, 6); i > 0; --i) {
            slider->setValue(uniform(slider->minimum(), slider->maximum()));
            if (chance(0.3)) QTest::qWait(uniform(0, 15));  // the rerun of the first position starts meanwhile
        }
        slider->setSliderDown(false);
        emit slider->sliderReleased();
        if (!pushedOne(index)) return false;
        Step s(Step::Kind::Parameter);
        s.key = QLatin1String(info->key);
        s.value = lastEdited;
        steps.push_back(s);
        return true;
    }

    /// A drag in the model view: with Shift (or starting on the sun) it moves the light, else it turns the model.
    bool dragInModelView(bool shift)
    {
        QWidget* gl = w()->modelLightView()->vtkWidget();
        if (!gl->isVisible() || gl->width() < 40 || gl->height() < 40 || doc()->models().empty()) return false;
        const int model = w()->findChild<QComboBox*>(QStringLiteral("modelChoice"))->currentIndex();
        if (model < 0 || model >= static_cast<int>(doc()->models().size())) return false;
        const Vec3 lightBefore = doc()->params().shape.light;
        const Qt::KeyboardModifiers mods = shift ? Qt::ShiftModifier : Qt::NoModifier;
        const QPoint p0(uniform(10, gl->width() - 10), uniform(10, gl->height() - 10));
        const int index = undo()->index();
        QTest::mousePress(gl, Qt::LeftButton, mods, p0);
        QPoint p = p0;
        for (int i = uniform(1, 5); i > 0; --i) {
            p = QPoint(std::clamp(p.x() + uniform(-60, 60), 1, gl->width() - 1),
                       std::clamp(p.y() + uniform(-60, 60), 1, gl->height() - 1));
            QTest::mouseMove(gl, p);
        }
        QTest::mouseRelease(gl, Qt::LeftButton, mods, p);
        if (!pushedOne(index)) return false;
        const Vec3 light = doc()->params().shape.light;
        if (light.x != lightBefore.x || light.y != lightBefore.y || light.z != lightBefore.z) {
            Step s(Step::Kind::Light);
            s.vector = light;
            steps.push_back(s);
        } else {
            Step s(Step::Kind::Rotation);
            s.vector = doc()->models()[static_cast<std::size_t>(model)].placement.rotationDeg;
            s.model = model;
            steps.push_back(s);
        }
        return true;
    }

    bool mergeSegments()
    {
        const CardResultPtr r = w()->shownResult();
        if (!r) return false;
        const LabelMap& seg = r->shape.segments;
        if (seg.width < 2 || seg.height < 2) return false;
        // Two segments side by side, searched from a random row on.
        int a = 0, b = 0;
        const int y0 = uniform(0, seg.height - 1);
        for (int dy = 0; dy < seg.height && !b; ++dy) {
            const int y = (y0 + dy) % seg.height;
            for (int x = 0; x + 1 < seg.width && !b; ++x)
                if (seg.at(x, y) > 0 && seg.at(x + 1, y) > 0 && seg.at(x, y) != seg.at(x + 1, y)) {
                    a = seg.at(x, y);
                    b = seg.at(x + 1, y);
                }
        }
        if (!a) return false;
        auto anchorOf = [&](int label) {
            for (const Segment& s : r->shape.segmentInfo)
                if (s.label == label) return s.anchorMm;
            return Vec2{};
        };
        SegmentCanvas* canvas = w()->segmentCanvas();
        if (!canvas->isVisible()) return false;
        const int index = undo()->index();
        QTest::mouseClick(canvas, Qt::LeftButton, {}, canvas->widgetPointOf(anchorOf(a)));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::ShiftModifier, canvas->widgetPointOf(anchorOf(b)));
        canvas->setFocus();
        QTest::keyClick(canvas, Qt::Key_M);
        canvas->clearSelection();
        if (!pushedOne(index)) return false;
        Step s(Step::Kind::Merge);
        s.merge = doc()->params().merges.back();
        steps.push_back(s);
        return true;
    }

    /// Tries a few random edits, as a user tries another drag after a refusal, and asks for the first
    /// the graph accepts through the view's own request (which checks it again).
    bool editGraph()
    {
        LayerGraphView* graph = w()->layerGraphView();
        const LayerGraphModel* model = graph->model();
        if (model->layerCount() < 1) return false;
        const int index = undo()->index();
        bool accepted = false;
        for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
            const int node = uniform(1, model->layerCount());
            switch (uniform(0, 2)) {
            case 0: {
                const int rank = uniform(0, model->rankCount());
                if (model->moveToRank(node, rank)) accepted = graph->requestMove(node, rank);
                break;
            }
            case 1: {
                const bool remove = chance(0.3);
                if (model->deleteLayer(node, remove)) accepted = graph->requestDelete(node, remove);
                break;
            }
            default: {
                std::vector<int> others = model->parents(node);
                for (int c : model->children(node)) others.push_back(c);
                std::erase_if(others, [&](int n) { return !model->isLayer(n); });
                if (others.empty()) break;
                const int other = others[static_cast<std::size_t>(uniform(0, static_cast<int>(others.size()) - 1))];
                if (model->mergeLayers(node, other)) accepted = graph->requestMerge(node, other);
            }
            }
        }
        if (!accepted || !pushedOne(index)) return false;
        Step s(Step::Kind::GraphEdit);
        s.edit = doc()->params().edits.back();
        steps.push_back(s);
        return true;
    }

    bool undoOrRedoBurst(bool redo)
    {
        QAction* action = w()->findChild<QAction*>(redo ? QStringLiteral("actionRedo") : QStringLiteral("actionUndo"));
        if (!action) return false;
        const int before = undo()->index();
        for (int i = uniform(1, 6); i > 0; --i) {
            action->trigger();
            if (chance(0.3)) QTest::qWait(uniform(0, 10));
        }
        const int moved = std::abs(undo()->index() - before);
        if (moved == 0) return false;
        Step s(redo ? Step::Kind::Redo : Step::Kind::Undo);
        s.count = moved;
        steps.push_back(s);
        return true;
    }

    bool importModel()
    {
        if (doc()->models().size() >= 2) return false;  // a second model; a third would slow every rerun
        const QString path = meshes[uniform(0, static_cast<int>(meshes.size()) - 1)];
        const int index = undo()->index();
        if (!w()->importModel(path) || !pushedOne(index)) return false;
        Step s(Step::Kind::Import);
        s.path = path;
        steps.push_back(s);
        return true;
    }

    bool chooseModel()
    {
        auto* choice = w()->findChild<QComboBox*>(QStringLiteral("modelChoice"));
        if (!choice || choice->count() < 2) return false;
        choice->setCurrentIndex(uniform(0, choice->count() - 1));
        return true;
    }

    bool switchLanguage()
    {
        static const QStringList codes{QString(), QStringLiteral("zh_CN"), QStringLiteral("zh_TW")};
        MainWindow* old = w();
        emit old->languageChangeRequested(codes[uniform(0, 2)]);  // as Preferences does: queued, the old window goes
        QElapsedTimer t;
        t.start();
        while (studio->window() == old && t.elapsed() < 10000) QTest::qWait(5);
        return studio->window() != old;
    }

    /// The history since startFile, given to a fresh window from the same start, must give the same undo
    /// stack, the same document and the same card (SVG bytes) as the session has now, its rerun finished.
    void checkReplay(int action)
    {
        QVERIFY2(waitIdle(studio->runner()), qPrintable(where(action) + QStringLiteral(": the rerun never finished")));
        QTest::qWait(50);  // anything still queued from a stale run arrives now
        StudioDocument replayDoc;
        PipelineRunner replayRunner;
        OutcomeWatch replayed(&replayRunner);
        MainWindow fresh(&replayDoc, &replayRunner);
        fresh.setPrompt([this](const QString& title, const QString& text, QMessageBox::StandardButtons) {
            unexpected << QStringLiteral("replay: ") + title + QStringLiteral(": ") + text;
            return QMessageBox::Ok;
        });
        fresh.resize(1400, 900);
        fresh.show();
        QVERIFY(QTest::qWaitForWindowExposed(&fresh));
        replayDoc.reset({}, startParams, QString());
        QVERIFY(fresh.openFile(startFile));
        replay(fresh, replayDoc);
        QVERIFY2(waitIdle(&replayRunner), qPrintable(where(action) + QStringLiteral(": the replay's last run never finished")));
        QTest::qWait(50);
        QVERIFY2(unexpected.isEmpty(), qPrintable(where(action) + QStringLiteral(": ") + unexpected.join(QLatin1Char('\n'))));
        QCOMPARE(replayDoc.undoStack()->index(), undo()->index());
        QCOMPARE(replayDoc.undoStack()->count(), undo()->count());
        QCOMPARE(stateOf(replayDoc), stateOf(*doc()));
        const QString mine = tmp.filePath(QStringLiteral("session-%1.svg").arg(action));
        const QString theirs = tmp.filePath(QStringLiteral("replayed-%1.svg").arg(action));
        lastReplayedSvg = svgOf(sessionWatch->last(), mine);
        QVERIFY2(lastReplayedSvg == svgOf(replayed.last(), theirs),
                 qPrintable(where(action) + QStringLiteral(": the replayed history made another card (%1 vs %2)").arg(mine, theirs)));
        ++replays;
        replayedSteps += static_cast<int>(steps.size());
        replayDoc.undoStack()->setClean();
        replayWorker = workerOf(replayRunner);
    }

    /// Save As, then open what was saved: the reopened document must be the one saved. Opening clears the
    /// undo history, so the history so far is replayed and checked first.
    bool saveAndReopen(int action)
    {
        checkReplay(action);
        if (QTest::currentTestFailed()) return false;
        if (threadAlive(replayWorker)) {
            unexpected << where(action) + QStringLiteral(": the replay window's worker outlived its runner");
            return false;
        }
        const QString path = tmp.filePath(QStringLiteral("session-%1.oaproj").arg(++saves));
        const QString before = stateOf(*doc());
        if (!w()->saveProjectAs(path)) return false;
        if (!w()->openFile(path)) return false;
        const QString after = stateOf(*doc());
        if (after != before) {
            unexpected << QStringLiteral("%1: the reopened project differs:\n--- saved\n%2\n--- reopened\n%3")
                              .arg(where(action), before, after);
        }
        startFile = path;
        startParams = doc()->params();
        steps.clear();  // opening clears the undo history: the replay starts from here
        return true;
    }

    bool exportCard()
    {
        static const char* kinds[] = {"svg", "pdf", "dxf", "png"};
        const QString ext = QLatin1String(kinds[uniform(0, 3)]);
        const QString path = tmp.filePath(QStringLiteral("export-%1.%2").arg(exports + refusedExports).arg(ext));
        refusalExpected = true;  // busy or not rigid: the window says so, which is right
        const bool ok = w()->exportCard(path);
        refusalExpected = false;
        if (ok) {
            ++exports;
            if (QFileInfo(path).size() < 100) unexpected << path + QStringLiteral(": export wrote almost nothing");
        } else {
            ++refusedExports;
        }
        return true;
    }

    // --- replay -----------------------------------------------------------------------------------

    /// Gives `window` the recorded steps through the same signals and widgets, without waiting for reruns.
    void replay(MainWindow& window, StudioDocument& d)
    {
        for (const Step& s : steps) {
            switch (s.kind) {
            case Step::Kind::Parameter:  // as the panel reports an edit: one command, even one that changes nothing
                emit window.parametersPanel()->parameterEdited(findParameter(s.key), s.value, 0);
                break;
            case Step::Kind::Light: emit window.modelLightView()->lightChanged(s.vector.x, s.vector.y, s.vector.z); break;
            case Step::Kind::Rotation:
                window.findChild<QComboBox*>(QStringLiteral("modelChoice"))->setCurrentIndex(s.model);
                emit window.modelLightView()->rotationChanged(s.vector.x, s.vector.y, s.vector.z);
                break;
            case Step::Kind::Merge: emit window.segmentCanvas()->mergeRequested(s.merge); break;
            case Step::Kind::GraphEdit: emit window.layerGraphView()->editRequested(s.edit); break;
            case Step::Kind::Import: window.importModel(s.path); break;
            case Step::Kind::Undo:
                for (int i = 0; i < s.count; ++i) d.undoStack()->undo();
                break;
            case Step::Kind::Redo:
                for (int i = 0; i < s.count; ++i) d.undoStack()->redo();
                break;
            }
            QCoreApplication::processEvents();
        }
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("OrigamicStressTest"));
        QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio Stress"));
        QSettings().clear();
        QSettings().setValue(settings::autosaveSeconds, 5);  // autosaves happen during the session too
        QVERIFY(tmp.isValid());
        bool ok = false;
        if (const quint64 s = qEnvironmentVariable("ORIGAMIC_STRESS_SEED").toULongLong(&ok); ok) seed = s;
        if (const int n = qEnvironmentVariable("ORIGAMIC_STRESS_ACTIONS").toInt(&ok); ok && n > 0) actions = n;
        rng.seed(seed);
        meshes << QStringLiteral(ORIGAMIC_SAMPLE_MODEL);
        for (const char* name : {"pig.off", "elk.off", "cow.off"}) {
            const QString path = QStringLiteral(ORIGAMIC_TEST_MESH_DIR "/") + QLatin1String(name);
            if (QFileInfo::exists(path)) meshes << path;
        }
        qInfo("stress session: seed %llu, %d actions", static_cast<unsigned long long>(seed), actions);
    }

    void randomSessionNeverCrashesAndReplaysToTheSameCard()
    {
        QElapsedTimer clock;
        clock.start();
        studio = new Studio;
        const long worker = workerOf(*studio->runner());
        QVERIFY(threadAlive(worker));
        watchWindow(w());
        connect(studio, &Studio::windowRebuilt, this, [this](MainWindow* window) { watchWindow(window); });
        w()->resize(1400, 900);
        w()->show();
        QVERIFY(QTest::qWaitForWindowExposed(w()));
        startParams = startingParams();
        doc()->reset({}, startParams, QString());  // the model below opens with these parameters
        startFile = QStringLiteral(ORIGAMIC_SAMPLE_MODEL);
        QVERIFY(w()->openFile(startFile));
        OutcomeWatch session(studio->runner());
        sessionWatch = &session;
        QVERIFY2(waitIdle(studio->runner()), "the first run did not finish");

        const std::vector<std::pair<int, const char*>> weights{
            {14, "parameter"}, {8, "slider drag"}, {8, "light drag"}, {5, "rotation drag"}, {8, "merge"},
            {10, "graph edit"}, {8, "undo burst"}, {6, "redo burst"}, {2, "import"}, {2, "choose model"},
            {2, "language"}, {1, "save and reopen"}, {3, "export"}};
        int total = 0;
        for (const auto& [weight, name] : weights) total += weight;
        for (int action = 1; action <= actions; ++action) {
            int pick = uniform(0, total - 1);
            std::size_t kind = 0;
            while (pick >= weights[kind].first) pick -= weights[kind++].first;
            const QString name = QLatin1String(weights[kind].second);
            bool did = false;
            switch (kind) {
            case 0: did = editParameter(); break;
            case 1: did = dragSlider(); break;
            case 2: did = dragInModelView(true); break;
            case 3: did = dragInModelView(false); break;
            case 4: did = mergeSegments(); break;
            case 5: did = editGraph(); break;
            case 6: did = undoOrRedoBurst(false); break;
            case 7: did = undoOrRedoBurst(true); break;
            case 8: did = importModel(); break;
            case 9: did = chooseModel(); break;
            case 10: did = switchLanguage(); break;
            case 11: did = saveAndReopen(action); break;
            default: did = exportCard(); break;
            }
            if (QTest::currentTestFailed()) return;  // a replay check inside the action failed
            if (did) ++tally[name];
            QVERIFY2(unexpected.isEmpty(), qPrintable(where(action) + QStringLiteral(" (") + name
                                                      + QStringLiteral("): ") + unexpected.join(QLatin1Char('\n'))));
            if (action % 100 == 0)
                qInfo("%d actions, %.1f s, %d undo steps", action, clock.elapsed() / 1000.0, static_cast<int>(undo()->count()));
            // Mostly the next edit comes while this one reruns; now and then the card is let finish.
            if (chance(0.08)) {
                ++waits;
                QVERIFY2(waitIdle(studio->runner()), qPrintable(where(action) + QStringLiteral(": the rerun never finished")));
            } else {
                QTest::qWait(uniform(0, 20));
            }
        }
        QVERIFY2(waitIdle(studio->runner()), qPrintable(where(actions) + QStringLiteral(": the last rerun never finished")));
        QTest::qWait(100);  // anything still queued from a stale run would arrive now
        QVERIFY(!studio->runner()->isBusy());
        QCOMPARE(studio->runner()->workerThreadId(), worker);  // language switches rebuilt windows, never the runner
        QVERIFY(threadAlive(worker));

        studio->switchLanguage(QString());  // File › Export below writes the English legend, as svgOf does now
        checkReplay(actions);
        if (QTest::currentTestFailed()) return;
        QVERIFY2(!threadAlive(replayWorker), "the replay window's worker outlived its runner");
        if (sessionWatch->last().card && sessionWatch->last().card->rigid()) {
            QVERIFY(w()->exportCard(tmp.filePath(QStringLiteral("exported.svg"))));
            QCOMPARE(fileBytes(tmp.filePath(QStringLiteral("exported.svg"))), lastReplayedSvg);  // File › Export writes the same
        }
        qInfo("final card: %s; %d replays, %d steps replayed in all", sessionWatch->last().card
                  ? (sessionWatch->last().card->rigid() ? "rigid" : "not rigid") : "failed",
              replays, replayedSteps);

        // The project saved at the end opens to the same state, and saved again is the same file.
        const QString last = tmp.filePath(QStringLiteral("final.oaproj"));
        QVERIFY(w()->saveProjectAs(last));
        {
            StudioDocument reopenedDoc;
            PipelineRunner reopenedRunner;
            MainWindow reopened(&reopenedDoc, &reopenedRunner);
            QVERIFY(reopened.openFile(last));
            QCOMPARE(stateOf(reopenedDoc), stateOf(*doc()));
            const QString again = tmp.filePath(QStringLiteral("final-again.oaproj"));
            QVERIFY(reopened.saveProjectAs(again));
            QCOMPARE(fileBytes(again), fileBytes(last));
            QVERIFY(waitIdle(&reopenedRunner));
        }
        QVERIFY(threadAlive(worker));

        QStringList done;
        for (auto it = tally.cbegin(); it != tally.cend(); ++it) done << QStringLiteral("%1 %2").arg(it.key()).arg(it.value());
        qInfo("%d actions in %.1f s: %s; %d saves, %d exports written, %d refused, %d waits for the card",
              actions, clock.elapsed() / 1000.0, qPrintable(done.join(QStringLiteral(", "))), saves, exports,
              refusedExports, waits);
        undo()->setClean();
        delete studio;
        studio = nullptr;
        QVERIFY2(!threadAlive(worker), "the studio's worker outlived it");  // joined by the runner's destructor
    }
};

QTEST_MAIN(StressSessionTest)
#include "StressSessionTest.moc"
