// Opening and importing read the file on a worker thread (issues 15 and 16): an import ends as one
// undo step, Cancel leaves the document as it was, a bad file is reported by name and changes nothing,
// a second load meanwhile is refused, and the window's event loop runs and repaints while a big mesh loads.

#include "RecordedReports.h"
#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "views/LayoutView.h"
#include "window/MainWindow.h"

#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLocale>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <functional>

using namespace origamic;
using namespace origamic::ui;

namespace {

/// A wavy n × n grid as OFF: 2 (n − 1)² triangles.
QByteArray gridOff(int n)
{
    QByteArray s = "OFF\n" + QByteArray::number(n * n) + ' ' + QByteArray::number(2 * (n - 1) * (n - 1)) + " 0\n";
    s.reserve(n * n * 40);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            s += QByteArray::number(x) + ' ' + QByteArray::number(y) + ' '
                + QByteArray::number(((x * 7 + y * 3) % 5) * 0.1) + '\n';
    const auto triangle = [&s](int a, int b, int c) {
        s += "3 " + QByteArray::number(a) + ' ' + QByteArray::number(b) + ' ' + QByteArray::number(c) + '\n';
    };
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const int i = y * n + x;
            triangle(i, i + 1, i + n + 1);
            triangle(i, i + n + 1, i + n);
        }
    return s;
}

/// The big grid's side: 400 gives 318 402 triangles, a few hundred milliseconds to load; ORIGAMIC_BIG_LOAD_SIDE
/// sets another by hand (1730 gives 5.98 million triangles, the size of issue 15's model).
int bigSide()
{
    const int side = qEnvironmentVariableIntValue("ORIGAMIC_BIG_LOAD_SIDE");
    return side > 1 ? side : 400;
}

/// What a load must not change when it is cancelled or fails.
struct DocumentState {
    QStringList models;
    int undoCount = 0;
    int undoIndex = 0;
    QString filePath;
    bool modified = false;

    explicit DocumentState(const StudioDocument& doc)
        : undoCount(doc.undoStack()->count()), undoIndex(doc.undoStack()->index()), filePath(doc.filePath()),
          modified(doc.isModified())
    {
        for (const ModelEntry& m : doc.models()) models << m.path;
    }
    bool operator==(const DocumentState&) const = default;
};

char* toString(const DocumentState& s)
{
    return QTest::toString(QStringLiteral("models [%1], undo %2/%3, file '%4', modified %5")
                               .arg(s.models.join(QLatin1String(", ")))
                               .arg(s.undoIndex)
                               .arg(s.undoCount)
                               .arg(s.filePath)
                               .arg(s.modified));
}

} // namespace

class BackgroundLoadTest : public QObject {
    Q_OBJECT

    QTemporaryDir tmp;
    QString small, big, bad;
    StudioDocument* doc = nullptr;
    PipelineRunner* runner = nullptr;
    MainWindow* window = nullptr;
    /// Every message the window put to the user, "title: text".
    QStringList reports;

    QString write(const QString& name, const QByteArray& bytes)
    {
        const QString path = tmp.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size()) return {};
        return path;
    }

    QProgressDialog* progressDialog() const
    {
        return window->findChild<QProgressDialog*>(QStringLiteral("loadProgress"));
    }

    /// Runs `during` once the load `start` begins has started (from the window's own event loop),
    /// then returns what `start` returned.
    bool whileLoading(const std::function<bool()>& start, const std::function<void()>& during)
    {
        QTimer::singleShot(0, window, during);
        return start();
    }

    /// Clicks the progress dialog's Cancel; false when there is no load or no dialog to cancel.
    bool clickCancel()
    {
        QProgressDialog* dialog = progressDialog();
        auto* button = dialog ? dialog->findChild<QPushButton*>() : nullptr;
        if (!window->isLoading() || !button) return false;
        button->click();
        return true;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("OrigamicTest"));
        QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio Background Load Test"));
        QSettings().clear();
        QVERIFY(tmp.isValid());
        small = write(QStringLiteral("tetra.off"),
                      "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
        big = write(QStringLiteral("big.off"), gridOff(bigSide()));
        bad = write(QStringLiteral("bad.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
        QVERIFY(!small.isEmpty() && !big.isEmpty() && !bad.isEmpty());
        doc = new StudioDocument;
        runner = new PipelineRunner;
        window = new MainWindow(doc, runner);
        window->setPrompt(origamic::test::recordReports(reports));
        window->resize(1400, 900);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        QVERIFY(window->openFile(small));
        QCOMPARE(doc->models().size(), std::size_t{1});
        QVERIFY(!window->isLoading());
    }

    void init()
    {
        reports.clear();
    }

    void importEndsWithTheModelAddedAsOneUndoStep()
    {
        const std::size_t models = doc->models().size();
        const int steps = doc->undoStack()->count();
        QVERIFY(window->importModel(small));
        QVERIFY(!window->isLoading());
        QCOMPARE(doc->models().size(), models + 1);
        QCOMPARE(doc->models().back().mesh->triangles.size(), std::size_t{4});
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(doc->undoStack()->text(steps), QStringLiteral("Import tetra.off"));
        doc->undoStack()->undo();
        QCOMPARE(doc->models().size(), models);
        doc->undoStack()->redo();
        QCOMPARE(doc->models().size(), models + 1);
        QVERIFY2(reports.isEmpty(), qPrintable(reports.join(QLatin1Char('\n'))));
    }

    void cancellingAnImportLeavesTheDocumentAsItWas()
    {
        const DocumentState before(*doc);
        bool cancelled = false;
        const bool imported =
            whileLoading([&] { return window->importModel(big); }, [&] { cancelled = clickCancel(); });
        QVERIFY2(cancelled, "the load was not running behind a progress dialog when the timer fired");
        QVERIFY(!imported);
        QVERIFY(!window->isLoading());
        QCOMPARE(DocumentState(*doc), before);
        QVERIFY2(reports.isEmpty(), qPrintable(reports.join(QLatin1Char('\n'))));  // a cancel is no error
        QVERIFY2(window->statusBar()->currentMessage().contains(QLatin1String("big.off")),
                 qPrintable(window->statusBar()->currentMessage()));
    }

    void cancellingAnOpenLeavesTheDocumentAsItWas()
    {
        doc->undoStack()->undo();  // some history to keep: the import's step, undone
        const DocumentState before(*doc);
        QVERIFY(before.undoIndex < before.undoCount);
        bool cancelled = false;
        const bool opened = whileLoading([&] { return window->openFile(big); }, [&] { cancelled = clickCancel(); });
        QVERIFY(cancelled);
        QVERIFY(!opened);
        QCOMPARE(DocumentState(*doc), before);
        doc->undoStack()->redo();
    }

    void aBadFileIsReportedByNameAndChangesNothing()
    {
        const DocumentState before(*doc);
        QVERIFY(!window->importModel(bad));
        QCOMPARE(reports.size(), 1);
        QVERIFY2(reports.last().startsWith(QLatin1String("Could not import: ")) && reports.last().contains(QLatin1String("bad.off"))
                     && reports.last().contains(QLatin1String("vertex 7")),
                 qPrintable(reports.last()));
        QCOMPARE(DocumentState(*doc), before);
        QVERIFY(!window->openFile(bad));
        QCOMPARE(reports.size(), 2);
        QVERIFY2(reports.last().startsWith(QLatin1String("Could not open: ")) && reports.last().contains(QLatin1String("bad.off")),
                 qPrintable(reports.last()));
        QCOMPARE(DocumentState(*doc), before);
        QVERIFY(!window->isLoading());
    }

    void aProjectOpensFromTheWorkerAndACancelledOneChangesNothing()
    {
        // A project with the big mesh embedded: saved, then the document put back as it was.
        const std::size_t models = doc->models().size();
        QVERIFY(window->importModel(big));
        const QString project = tmp.filePath(QStringLiteral("with-big.oaproj"));
        QVERIFY(window->saveProjectAs(project));
        doc->undoStack()->undo();
        QCOMPARE(doc->models().size(), models);
        const DocumentState before(*doc);
        bool cancelled = false;
        QVERIFY(!whileLoading([&] { return window->openFile(project); }, [&] { cancelled = clickCancel(); }));
        QVERIFY(cancelled);
        QCOMPARE(DocumentState(*doc), before);

        QVERIFY(window->openFile(project));
        QCOMPARE(doc->filePath(), project);
        QCOMPARE(doc->models().size(), models + 1);
        QCOMPARE(doc->models().back().mesh->triangles.size(), std::size_t(2 * (bigSide() - 1) * (bigSide() - 1)));
        QCOMPARE(doc->undoStack()->count(), 0);  // a project opens with a fresh history
        QVERIFY(!doc->isModified());
        QVERIFY2(reports.isEmpty(), qPrintable(reports.join(QLatin1Char('\n'))));
        // Back to the small models the other tests work on.
        QVERIFY(window->openFile(small));
        QVERIFY(window->importModel(small));
    }

    void aSecondLoadMeanwhileIsRefused()
    {
        const DocumentState before(*doc);
        bool secondStarted = true, cancelled = false;
        const bool first = whileLoading([&] { return window->importModel(big); }, [&] {
            secondStarted = window->importModel(small) || window->openFile(small);
            cancelled = clickCancel();
        });
        QVERIFY(!secondStarted);
        QVERIFY(cancelled);
        QVERIFY(!first);
        QCOMPARE(reports.size(), 2);  // the import and the open asked meanwhile, both refused
        QVERIFY2(reports.first().startsWith(QLatin1String("Could not import: "))
                     && reports.first().contains(QLatin1String("big.off is still loading")),
                 qPrintable(reports.first()));
        QCOMPARE(DocumentState(*doc), before);
    }

    void aHugeMeshsDrawnCopyIsTheBarsLastPartAndCancellable()
    {
        // Reading fills the bar up to its read share, the clustered copy the rest; Cancel while the copy
        // is made still stops the load (for six million triangles it takes about a second).
        std::vector<double> seen;
        const ModelEntry entry = loadModelFile(big, [&seen](double done) {
            seen.push_back(done);
            return true;
        });
        QVERIFY(entry.preview != nullptr);
        QVERIFY(seen.size() >= 3);
        QCOMPARE(seen.back(), 1.0);
        QCOMPARE(seen[seen.size() - 2], kReadShareOfLoad);
        for (std::size_t i = 0; i + 2 < seen.size(); ++i) QVERIFY2(seen[i] <= kReadShareOfLoad, qPrintable(QString::number(seen[i])));
        for (std::size_t i = 1; i < seen.size(); ++i) QVERIFY(seen[i] >= seen[i - 1]);
        bool stopped = false;
        try {
            loadModelFile(big, [](double done) { return done <= kReadShareOfLoad; });
        } catch (const LoadCancelled&) {
            stopped = true;
        }
        QVERIFY2(stopped, "a Cancel while the drawn copy was made did not stop the load");
    }

    void theWindowKeepsRunningWhileABigMeshLoads()
    {
        // The pipeline's stages arrive on the GUI thread too: let the last edit's run end so the ticks time the load.
        QTRY_VERIFY_WITH_TIMEOUT(!runner->isBusy(), 60000);
        QTest::qWait(100);
        const std::size_t models = doc->models().size();
        const int steps = doc->undoStack()->count();
        int ticks = 0, paints = 0;
        qint64 lastTick = 0, longestGap = 0;  // between ticks while loading: how long the GUI thread was busy
        bool determinate = false;
        QString label;
        QElapsedTimer clock;
        clock.start();
        QTimer tick;
        tick.setInterval(10);
        connect(&tick, &QTimer::timeout, this, [&] {
            if (!window->isLoading()) return;
            ++ticks;
            longestGap = std::max(longestGap, clock.elapsed() - lastTick);
            lastTick = clock.elapsed();
            window->layoutView()->update();  // the repaint this asks for must happen during the load
            if (QProgressDialog* dialog = progressDialog()) {
                label = dialog->labelText();
                determinate = determinate || (dialog->maximum() > 0 && dialog->value() > 0);
            }
        });
        struct PaintCounter : QObject {
            int* count;
            explicit PaintCounter(int* c) : count(c) {}
            bool eventFilter(QObject*, QEvent* e) override
            {
                if (e->type() == QEvent::Paint) ++*count;
                return false;
            }
        } counter(&paints);
        window->layoutView()->installEventFilter(&counter);
        tick.start();
        const bool imported = window->importModel(big);
        const qint64 inDocument = clock.elapsed();
        window->layoutView()->removeEventFilter(&counter);
        // Then its first frames and the run it starts, to its end: how long the window stops for the new picture.
        qint64 afterGap = 0, afterTick = inDocument;
        QTimer after;
        after.setInterval(10);
        connect(&after, &QTimer::timeout, this, [&] {
            afterGap = std::max(afterGap, clock.elapsed() - afterTick);
            afterTick = clock.elapsed();
        });
        after.start();
        QTest::qWait(200);
        QTRY_VERIFY_WITH_TIMEOUT(!runner->isBusy(), 120000);
        QTest::qWait(200);
        after.stop();
        tick.stop();
        QVERIFY(imported);
        const int triangles = 2 * (bigSide() - 1) * (bigSide() - 1);
        qInfo("loaded %d triangles in %lld ms: %d timer ticks (at most %lld ms apart), %d paints of the layout view; "
              "%lld ms from the last tick to the model in the document; until its run ended, ticks at most %lld ms apart",
              triangles, static_cast<long long>(inDocument), ticks, static_cast<long long>(longestGap), paints,
              static_cast<long long>(inDocument - lastTick), static_cast<long long>(afterGap));
        QVERIFY2(ticks >= 3, "the timer did not fire while the mesh loaded");
        QVERIFY(paints >= 1);
        QVERIFY2(label.contains(QLatin1String("big.off")), qPrintable(label));
        QVERIFY2(determinate, "the OFF reader's progress did not reach the dialog");
        QCOMPARE(doc->models().size(), models + 1);
        QCOMPARE(doc->models().back().mesh->triangles.size(), static_cast<std::size_t>(triangles));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        // Over the view's cap, the model is drawn from its clustered copy and the view says so; the
        // pipeline is given the full mesh itself, not a copy.
        const ModelEntry& added = doc->models().back();
        QVERIFY(added.preview);
        QVERIFY2(added.preview->triangles.size() <= kPreviewTriangles && added.preview->triangles.size() >= kPreviewTriangles / 4,
                 qPrintable(QString::number(added.preview->triangles.size())));
        // A drag draws a coarser copy still, clustered from the drawn one.
        QVERIFY(added.dragged);
        QVERIFY2(added.dragged->triangles.size() <= kDragTriangles && added.dragged->triangles.size() >= kDragTriangles / 4,
                 qPrintable(QString::number(added.dragged->triangles.size())));
        QCOMPARE(doc->input().scene->models.back().mesh.get(), added.mesh.get());
        const auto* note = window->findChild<QLabel*>(QStringLiteral("drawnSimplified"));
        QVERIFY(note);
        QVERIFY(note->isVisibleTo(window));
        QVERIFY2(note->text().contains(QLocale().toString(qulonglong(triangles))), qPrintable(note->text()));
        doc->undoStack()->undo();  // the pipeline need not work on it
        QCOMPARE(doc->models().size(), models);
        QVERIFY(!note->isVisibleTo(window));  // the model shown now is drawn whole
    }

    void cleanupTestCase()
    {
        delete window;
        delete runner;
        delete doc;
    }
};

QTEST_MAIN(BackgroundLoadTest)
#include "BackgroundLoadTest.moc"
