// origamic-studio [MODEL|PROJECT]: the desktop studio. With no argument it opens the bundled bunny.
#include "common/Memory.h"
#include "locale/BundledSample.h"
#include "locale/Language.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"
#include "window/Studio.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>

#include <cstdio>
#include <optional>

namespace {

struct StudioMain {
    Q_DECLARE_TR_FUNCTIONS(StudioMain)
};

QString languageFromSettings()
{
    const QString stored = QSettings().value(origamic::ui::settings::language, QStringLiteral("system")).toString();
    return stored == QLatin1String("system") || !origamic::ui::availableLanguages().contains(stored)
        ? origamic::ui::systemLanguage()
        : stored;
}

// The studio's command line; --help and --version are answered before any window system is needed.
struct StudioOptions {
    QCommandLineParser parser;
    QCommandLineOption screenshot{
        QStringLiteral("screenshot"),
        StudioMain::tr("Open the file, wait until the card is made, save a picture of the window to FILE and quit."),
        QStringLiteral("FILE")};
    QCommandLineOption language{QStringLiteral("language"),
                                StudioMain::tr("Use language L for this session: en, zh_CN or zh_TW."), QStringLiteral("L")};

    StudioOptions()
    {
        parser.setApplicationDescription(StudioMain::tr("Turns a 3D model into an origamic-architecture pop-up card."));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument(QStringLiteral("file"),
                                     StudioMain::tr("A model (OBJ, PLY, STL, OFF, glTF) or an .oaproj project."),
                                     QStringLiteral("[MODEL|PROJECT]"));
        parser.addOption(screenshot);
        parser.addOption(language);
    }

    /// Parses the arguments (help, version and bad options print and exit there), then applies --language.
    /// Returns 0, or 2 for a language that does not exist.
    int process(const QCoreApplication& app)
    {
        parser.process(app);
        if (parser.isSet(language)) {
            const std::optional<QString> code = origamic::ui::languageOf(parser.value(language));
            if (!code || !origamic::ui::applyLanguage(*code)) {
                fprintf(stderr, "%s\n",
                        qPrintable(StudioMain::tr("origamic-studio: --language: expected en, zh_CN or zh_TW, got \"%1\"")
                                       .arg(parser.value(language))));
                return 2;
            }
        }
        return 0;
    }
};

// Whether argv asks only for text (help or version): then no QApplication, which needs a display, is made.
bool asksForText(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const QLatin1String arg(argv[i]);
        if (arg == QLatin1String("--")) return false;
        if (arg == QLatin1String("-h") || arg == QLatin1String("-?") || arg == QLatin1String("--help")
            || arg == QLatin1String("--help-all") || arg == QLatin1String("-v") || arg == QLatin1String("--version"))
            return true;
    }
    return false;
}

void nameApplication()
{
    QCoreApplication::setOrganizationName(QStringLiteral("Origamic"));
    QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ORIGAMIC_VERSION));
}

} // namespace

int main(int argc, char** argv)
{
    origamic::retainLargeAllocations();  // before any thread starts: one heap for all (common/Memory.h)
    if (asksForText(argc, argv)) {
        const QCoreApplication textOnly(argc, argv);
        nameApplication();
        origamic::ui::applyLanguage(languageFromSettings());
        StudioOptions options;
        return options.process(textOnly);
    }
    QApplication app(argc, argv);
    nameApplication();
    QGuiApplication::setDesktopFileName(QStringLiteral("origamic-studio"));
    origamic::ui::applyLanguage(languageFromSettings());

    StudioOptions options;
    if (const int rc = options.process(app); rc != 0) return rc;
    const QCommandLineParser& parser = options.parser;
    const QCommandLineOption& screenshot = options.screenshot;

    origamic::ui::Studio studio;
    origamic::ui::MainWindow* window = studio.window();
    // A screenshot run has nobody to click a dialog away: a message goes to stderr and the first
    // way out (No, Discard, Ok) is taken, so a model that fails to load ends the run with exit 1.
    const bool unattended = parser.isSet(screenshot);
    const auto printInsteadOfAsking = [](const QString& title, const QString& text, QMessageBox::StandardButtons buttons) {
        fprintf(stderr, "%s\n", qPrintable(StudioMain::tr("origamic-studio: %1: %2").arg(title, text)));
        for (const QMessageBox::StandardButton b : {QMessageBox::No, QMessageBox::Discard, QMessageBox::Ok})
            if (buttons.testFlag(b)) return b;
        return QMessageBox::NoButton;
    };
    if (unattended) window->setPrompt(printInsteadOfAsking);
    QObject::connect(&studio, &origamic::ui::Studio::windowRebuilt, &app,
                     [&window, unattended, printInsteadOfAsking](origamic::ui::MainWindow* w) {
                         window = w;
                         if (unattended) window->setPrompt(printInsteadOfAsking);
                     });
    window->show();

    const QStringList orphans = origamic::ui::MainWindow::orphanedRecoveryFiles();
    bool restored = false;
    if (!orphans.isEmpty() && !unattended) {
        const auto answer = QMessageBox::question(
            window, StudioMain::tr("Recover unsaved work"),
            StudioMain::tr("Origamic Studio did not close properly last time. Restore the work it saved automatically?"),
            QMessageBox::Yes | QMessageBox::No);
        restored = answer == QMessageBox::Yes && window->restoreRecovery(orphans.first());
        if (answer == QMessageBox::Yes || answer == QMessageBox::No)
            for (const QString& f : orphans) QFile::remove(f);
    }
    if (!restored) {
        const QStringList files = parser.positionalArguments();
        const QString file = files.isEmpty() ? origamic::ui::bundledSamplePath() : files.first();
        if (!window->openFile(file) && (!files.isEmpty() || parser.isSet(screenshot))) return 1;
    }
    if (parser.isSet(screenshot)) {
        // For documentation and smoke tests: the window as the user sees it once the card is made.
        const QString target = parser.value(screenshot);
        auto save = [&app, &window, target](bool ok) {
            QTimer::singleShot(300, &app, [&app, &window, target, ok] {
                const bool saved = window->grab().save(target);
                if (!saved)
                    fprintf(stderr, "%s\n", qPrintable(StudioMain::tr("origamic-studio: cannot write %1").arg(target)));
                window->document()->undoStack()->setClean();  // nothing to ask about
                window->close();
                app.exit(saved && ok ? 0 : 1);
            });
        };
        QObject::connect(studio.runner(), &origamic::ui::PipelineRunner::finished, &app, [save] { save(true); });
        QObject::connect(studio.runner(), &origamic::ui::PipelineRunner::failed, &app, [save] { save(false); });
    }
    return app.exec();
}
