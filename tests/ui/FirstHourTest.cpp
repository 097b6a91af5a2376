// The studio window's default arrangement on a 1366 x 768 laptop screen (the Xvfb screen this test runs
// on): the window fits the screen, no control is squeezed below its minimum size, every control is on
// screen or in a scroll area, and the light-direction fields and the "Drag moves the light" switch show
// their whole text. A model or project dropped on the window opens as File › Open opens it, with the
// same error report; other drops are refused. The first-run welcome card shows until it is put away,
// and then never again. Help starts the teaching panel's tour through the pipeline.

#include "ImageChecks.h"
#include "RecordedReports.h"
#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "views/ModelLightView.h"
#include "views/TeachingPanel.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

using namespace origamic::ui;

namespace {

/// Controls a user types in, clicks or drags: what must never be squeezed or out of reach.
bool isControl(const QWidget* w)
{
    // Qt's own buttons on tab bars and dock titles are sized by Qt, not by our layout.
    if (qobject_cast<const QTabBar*>(w->parentWidget())) return false;
    if (w->objectName().startsWith(QLatin1String("qt_dockwidget_"))) return false;
    return qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QComboBox*>(w)
        || qobject_cast<const QSlider*>(w) || qobject_cast<const QAbstractButton*>(w);
}

// In a scroll area that reaches it: one that scrolls sideways, or one the control fits across.
bool inScrollArea(const QWidget* w)
{
    for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget())
        if (auto* area = qobject_cast<const QScrollArea*>(p)) {
            if (area->horizontalScrollBarPolicy() != Qt::ScrollBarAlwaysOff) return true;
            const int left = w->mapTo(area->viewport(), QPoint(0, 0)).x();
            return left >= 0 && left + w->width() <= area->viewport()->width();
        }
    return false;
}

// In a dock tabbed behind another: its tab brings it up (Qt keeps such docks outside the window meanwhile).
bool behindATab(const QMainWindow* window, const QWidget* w)
{
    for (const QWidget* p = w; p; p = p->parentWidget())
        if (auto* dock = qobject_cast<const QDockWidget*>(p))
            return !window->tabifiedDockWidgets(const_cast<QDockWidget*>(dock)).isEmpty()
                && !window->rect().intersects(dock->geometry());
    return false;
}

QString where(const QWidget* w)
{
    QString path;
    for (const QObject* o = w; o; o = o->parent())
        if (!o->objectName().isEmpty()) path = o->objectName() + (path.isEmpty() ? QString() : QStringLiteral("/") + path);
    return QStringLiteral("%1 %2 (%3)").arg(QLatin1String(w->metaObject()->className()), path, w->property("text").toString());
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes)
{
    QFile f(dir.filePath(name));
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(bytes);
    return f.fileName();
}

} // namespace

class FirstHourTest : public QObject {
    Q_OBJECT

    StudioDocument* doc = nullptr;
    PipelineRunner* runner = nullptr;
    MainWindow* window = nullptr;
    QTemporaryDir tmp;
    QStringList reports;  ///< Title and text of every message the window showed.

    /// Drags `files` over the window and drops them; true when the window took the drag.
    bool drop(const QList<QUrl>& files)
    {
        QMimeData data;
        data.setUrls(files);
        const QPointF at = window->rect().center();
        QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window, &enter);
        if (!enter.isAccepted()) return false;
        QDropEvent dropped(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window, &dropped);
        QCoreApplication::processEvents();  // the file opens once the drop has returned
        return dropped.isAccepted();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);  // the default arrangement: no saved window state
        QCoreApplication::setOrganizationName(QStringLiteral("OrigamicTest"));
        QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio First Hour Test"));
        QSettings().clear();
        const QSize screen = QGuiApplication::primaryScreen()->size();
        QVERIFY2(screen == QSize(1366, 768), qPrintable(QStringLiteral("%1x%2").arg(screen.width()).arg(screen.height())));
        doc = new StudioDocument;
        runner = new PipelineRunner;
        window = new MainWindow(doc, runner);
        window->setPrompt(origamic::test::recordReports(reports));
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        origamic::test::settle();
    }

    void theWindowFitsTheScreen()
    {
        const QRect available = window->screen()->availableGeometry();
        QVERIFY2(available.contains(window->frameGeometry()),
                 qPrintable(QStringLiteral("window %1x%2 at %3,%4 on a %5x%6 screen")
                                .arg(window->frameGeometry().width())
                                .arg(window->frameGeometry().height())
                                .arg(window->frameGeometry().x())
                                .arg(window->frameGeometry().y())
                                .arg(available.width())
                                .arg(available.height())));
        QVERIFY(window->minimumSizeHint().width() <= available.width());
        QVERIFY(window->minimumSizeHint().height() <= available.height());
    }

    void noControlIsSqueezedOrOutOfReach()
    {
        QStringList bad;
        const QRect shown = window->rect();
        for (QWidget* w : window->findChildren<QWidget*>()) {
            if (!w->isVisibleTo(window) || !isControl(w)) continue;
            const QSize least = w->minimumSizeHint().expandedTo(w->minimumSize());
            if (w->width() < least.width() || w->height() < least.height())
                bad << QStringLiteral("%1: %2x%3, needs %4x%5")
                           .arg(where(w))
                           .arg(w->width())
                           .arg(w->height())
                           .arg(least.width())
                           .arg(least.height());
            const QRect at(w->mapTo(window, QPoint(0, 0)), w->size());
            if (!inScrollArea(w) && !behindATab(window, w) && !shown.contains(at))
                bad << QStringLiteral("%1: off the window").arg(where(w));
        }
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QLatin1Char('\n'))));
    }

    void lightFieldsAndTheDragSwitchShowTheirText()
    {
        ModelLightView* view = window->modelLightView();
        for (const char* name : {"lightX", "lightY", "lightZ"}) {
            auto* spin = view->findChild<QDoubleSpinBox*>(QLatin1String(name));
            QVERIFY(spin);
            QVERIFY2(spin->width() >= spin->sizeHint().width(),
                     qPrintable(QStringLiteral("%1 is %2 px wide, its text needs %3")
                                    .arg(QLatin1String(name))
                                    .arg(spin->width())
                                    .arg(spin->sizeHint().width())));
            QVERIFY(spin->height() >= spin->minimumSizeHint().height());
        }
        auto* drag = view->findChild<QCheckBox*>(QStringLiteral("lightDragMode"));
        QVERIFY(drag);
        QVERIFY(drag->isVisibleTo(window));
        // The whole text is drawn: the box is as wide as its text asks and not cut off by its parent.
        QVERIFY2(drag->width() >= drag->sizeHint().width(),
                 qPrintable(QStringLiteral("%1 < %2").arg(drag->width()).arg(drag->sizeHint().width())));
        const QRect inParent = drag->geometry();
        QVERIFY2(drag->parentWidget()->rect().contains(inParent), "the switch is cut off by its group");
        origamic::test::saveShot(window->grab().toImage(), QStringLiteral("main-window-1366x768.png"));
    }

    void theWelcomeCardGoesAwayForGood()
    {
        auto* card = window->findChild<QWidget*>(QStringLiteral("welcomeCard"));
        QVERIFY(card);
        QVERIFY(card->isVisible());
        auto* text = card->findChild<QLabel*>(QStringLiteral("welcomeText"));
        QVERIFY(text && text->text().contains(QStringLiteral("File › Open")));
        auto* done = card->findChild<QPushButton*>(QStringLiteral("welcomeDismiss"));
        QVERIFY(done);
        QTest::mouseClick(done, Qt::LeftButton);
        QVERIFY(!card->isVisible());
        QVERIFY(QSettings().value(settings::welcomeDismissed).toBool());
        // The next window (a language switch, the next start) goes without it.
        const MainWindow next(doc, runner);
        QVERIFY(!next.findChild<QWidget*>(QStringLiteral("welcomeCard")));
    }

    void helpStartsTheTeachingTour()
    {
        auto* action = window->findChild<QAction*>(QStringLiteral("actionTeachingTour"));
        QVERIFY(action);
        QMenu* help = window->menuBar()->actions().last()->menu();
        QVERIFY(help && help->actions().contains(action));
        TeachingPanel* panel = window->teachingPanel();
        panel->setStep(3);  // where a user might have left it
        action->trigger();
        QCOMPARE(panel->currentStep(), 0);
        QTRY_VERIFY(panel->isVisible());  // its dock raised over the layer graph's
        QVERIFY(window->teachingTourRunning());
        // A quick tour for the test: it walks every step and stops at the last.
        window->startTeachingTour(20);
        QTRY_COMPARE(panel->currentStep(), panel->stepCount() - 1);
        QVERIFY(!window->teachingTourRunning());
        // A step by hand ends a running tour where the user is.
        window->startTeachingTour(5000);
        panel->next();
        QVERIFY(!window->teachingTourRunning());
        QCOMPARE(panel->currentStep(), 1);
    }

    void aDroppedModelOpensAndABrokenOneIsReported()
    {
        QVERIFY(tmp.isValid());
        const QString tetra = writeFile(tmp, QStringLiteral("tetra.obj"),
                                        "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
        const QString broken = writeFile(tmp, QStringLiteral("broken.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        const QString notes = writeFile(tmp, QStringLiteral("notes.txt"), "not a model\n");
        reports.clear();
        QVERIFY(window->acceptDrops());
        QVERIFY(drop({QUrl::fromLocalFile(tetra)}));
        QCOMPARE(doc->models().size(), std::size_t(1));
        QCOMPARE(doc->models().front().mesh->triangles.size(), std::size_t(4));
        QVERIFY2(reports.isEmpty(), qPrintable(reports.join(QLatin1Char('\n'))));
        // A broken model is reported by name, as File › Open reports it, and the open model stays.
        QVERIFY(drop({QUrl::fromLocalFile(broken)}));
        QCOMPARE(reports.size(), 1);
        QVERIFY2(reports.first().contains(QLatin1String("broken.obj")), qPrintable(reports.first()));
        QCOMPARE(doc->models().front().mesh->triangles.size(), std::size_t(4));
        // Not a model, two files at once, or no local file: the window does not take the drag.
        QVERIFY(!drop({QUrl::fromLocalFile(notes)}));
        QVERIFY(!drop({QUrl::fromLocalFile(tetra), QUrl::fromLocalFile(tetra)}));
        QVERIFY(!drop({QUrl(QStringLiteral("https://example.org/bunny.obj"))}));
        QCOMPARE(reports.size(), 1);
    }

    void cleanupTestCase()
    {
        window->close();
        delete window;
        delete runner;
        delete doc;
    }
};

QTEST_MAIN(FirstHourTest)
#include "FirstHourTest.moc"
