// Autosave under SIGKILL (issue 16): a studio in a child process (this program run with --child: the
// same Studio, window and autosave timer as origamic-studio) opens the bunny, is edited, autosaves,
// is edited once more and is killed with SIGKILL before its next autosave. The recovery copy it leaves
// must be found as orphaned and restore every edit up to the last autosave, and not the one after.

#include "document/Parameters.h"
#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "views/ModelLightView.h"
#include "views/ParametersPanel.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"
#include "window/Studio.h"

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <cstdio>
#include <functional>

using namespace origamic;
using namespace origamic::ui;

namespace {

constexpr int autosaveSeconds = 5;  // the shortest interval the window allows
constexpr double savedKappa = 7, savedEpsilon = 0.75, lostKappa = 9;
const Vec3 savedLight{0.6, 0.7, 0.3};

void nameTheStudio()
{
    QStandardPaths::setTestModeEnabled(true);  // settings and recovery files in the test location, for both processes
    QCoreApplication::setOrganizationName(QStringLiteral("OrigamicKillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio Kill Test"));
}

QString recoveryDir()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

bool waitFor(const std::function<bool()>& done, int ms)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > ms) return false;
        QTest::qWait(20);
    }
    return true;
}

void setSpin(MainWindow* w, const char* key, double value)
{
    qobject_cast<QDoubleSpinBox*>(w->parametersPanel()->editorOf(QLatin1String(key)))->setValue(value);
}

/// The child: edits, waits for an autosave, edits again, says so on stdout and waits to be killed.
int runChild(int argc, char** argv)
{
    QApplication app(argc, argv);
    nameTheStudio();
    Studio studio;
    MainWindow* w = studio.window();
    w->show();
    if (!w->openFile(QStringLiteral(ORIGAMIC_SAMPLE_MODEL))) return 3;
    setSpin(w, "px-per-mm", 2);
    setSpin(w, "kappa", savedKappa);
    setSpin(w, "epsilon", savedEpsilon);
    emit w->modelLightView()->lightChanged(savedLight.x, savedLight.y, savedLight.z);
    const QDateTime edited = QDateTime::currentDateTime();
    const QString copy = recoveryDir() + QStringLiteral("/autosave-%1.oaproj").arg(QCoreApplication::applicationPid());
    if (!waitFor([&] { return QFileInfo(copy).exists() && QFileInfo(copy).lastModified() > edited; },
                 (autosaveSeconds + 30) * 1000))
        return 4;
    setSpin(w, "kappa", lostKappa);  // after the autosave: lost with the process
    std::printf("autosaved %s\n", qPrintable(copy));
    std::fflush(stdout);
    return app.exec();  // until SIGKILL
}

} // namespace

class AutosaveKillTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        nameTheStudio();
        QSettings().clear();
        QSettings().setValue(settings::autosaveSeconds, autosaveSeconds);
        QDir(recoveryDir()).removeRecursively();
    }

    void aKilledStudioLeavesACopyThatRestoresTheAutosavedWork()
    {
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--child")});
        QVERIFY(child.waitForStarted());
        const qint64 pid = child.processId();
        QByteArray said;
        QVERIFY2(waitFor([&] {
                     said += child.readAllStandardOutput();
                     return said.contains('\n') || child.state() == QProcess::NotRunning;
                 }, 120000),
                 "the child studio never autosaved");
        QVERIFY2(said.startsWith("autosaved "), qPrintable(QStringLiteral("child said \"%1\", exit code %2")
                                                              .arg(QString::fromUtf8(said)).arg(child.exitCode())));
        child.kill();  // SIGKILL: no close event, no clean-up
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        const QString copy = recoveryDir() + QStringLiteral("/autosave-%1.oaproj").arg(pid);
        QVERIFY(QFileInfo::exists(copy));
        QVERIFY2(QFileInfo::exists(copy + QStringLiteral(".lock")), "the killed studio's lock should be left behind, stale");
        QVERIFY2(MainWindow::orphanedRecoveryFiles().contains(copy),
                 qPrintable(MainWindow::orphanedRecoveryFiles().join(QLatin1Char(' '))));

        // The restart: what origamic-studio does when the user answers Yes to "Recover unsaved work".
        StudioDocument doc;
        PipelineRunner runner;
        MainWindow restarted(&doc, &runner);
        restarted.setPrompt([](const QString& title, const QString& text, QMessageBox::StandardButtons) {
            qWarning("unexpected question: %s: %s", qPrintable(title), qPrintable(text));
            return QMessageBox::Cancel;
        });
        QVERIFY(restarted.restoreRecovery(copy));
        QCOMPARE(doc.params().card.pxPerMm, 2.0);
        QCOMPARE(doc.params().layers.kappaMm, savedKappa);  // not lostKappa: that edit came after the autosave
        QCOMPARE(doc.params().layout.epsilon, savedEpsilon);
        const Vec3 light = doc.params().shape.light;
        QVERIFY2(std::abs(light.x - savedLight.x) < 1e-12 && std::abs(light.y - savedLight.y) < 1e-12
                     && std::abs(light.z - savedLight.z) < 1e-12,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(light.x).arg(light.y).arg(light.z)));
        QCOMPARE(doc.models().size(), std::size_t(1));
        QVERIFY(doc.isModified());  // recovered work is not saved anywhere yet
        QVERIFY(waitFor([&] { return !runner.isBusy() && restarted.shownResult(); }, 120000));
        QVERIFY(!restarted.shownResult()->layout.patches.empty());
        doc.undoStack()->setClean();
        QFile::remove(copy);
        QFile::remove(copy + QStringLiteral(".lock"));
    }
};

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        if (QByteArray(argv[i]) == "--child") return runChild(argc, argv);
    QApplication app(argc, argv);
    AutosaveKillTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AutosaveKillTest.moc"
