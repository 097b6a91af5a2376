// origamic-studio [MODEL|PROJECT]: the desktop studio. With no argument it opens the bundled bunny.
#include "window/Language.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"
#include "window/Studio.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QUndoStack>

namespace {

struct StudioMain {
    Q_DECLARE_TR_FUNCTIONS(StudioMain)
};

/// The bundled sample: next to an installed binary first, then in the source tree of a build.
QString samplePath()
{
    const QString installed = QCoreApplication::applicationDirPath()
        + QStringLiteral("/../share/origamic-studio/models/bunny.obj");
    if (QFileInfo::exists(installed)) return QDir::cleanPath(installed);
    return QStringLiteral(ORIGAMIC_SAMPLE_MODEL);
}

QString languageFromSettings()
{
    const QString stored = QSettings().value(origamic::ui::settings::language, QStringLiteral("system")).toString();
    return stored == QLatin1String("system") || !origamic::ui::availableLanguages().contains(stored)
        ? origamic::ui::systemLanguage()
        : stored;
}

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Origamic"));
    QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ORIGAMIC_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("origamic-studio"));
    origamic::ui::applyLanguage(languageFromSettings());

    QCommandLineParser parser;
    parser.setApplicationDescription(StudioMain::tr("Turns a 3D model into an origamic-architecture pop-up card."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), StudioMain::tr("A model (OBJ, PLY, STL, OFF, glTF) or an .oaproj project."),
                                 QStringLiteral("[MODEL|PROJECT]"));
    parser.process(app);

    origamic::ui::Studio studio;
    origamic::ui::MainWindow* window = studio.window();
    QObject::connect(&studio, &origamic::ui::Studio::windowRebuilt, &app,
                     [&window](origamic::ui::MainWindow* w) { window = w; });
    window->show();

    const QStringList orphans = origamic::ui::MainWindow::orphanedRecoveryFiles();
    bool restored = false;
    if (!orphans.isEmpty()) {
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
        const QString file = files.isEmpty() ? samplePath() : files.first();
        if (!window->openFile(file) && !files.isEmpty()) return 1;
    }
    return app.exec();
}
