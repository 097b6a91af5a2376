// origamic-studio [MODEL|PROJECT]: the desktop studio. With no argument it opens the bundled bunny.
#include "document/PipelineRunner.h"
#include "document/ProjectFile.h"
#include "document/StudioDocument.h"
#include "window/Language.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPointer>
#include <QSettings>
#include <QUndoStack>

namespace {

struct Studio {
    Q_DECLARE_TR_FUNCTIONS(Studio)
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
    parser.setApplicationDescription(Studio::tr("Turns a 3D model into an origamic-architecture pop-up card."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), Studio::tr("A model (OBJ, PLY, STL, OFF, glTF) or an .oaproj project."),
                                 QStringLiteral("[MODEL|PROJECT]"));
    parser.process(app);

    origamic::ui::StudioDocument document;
    origamic::ui::PipelineRunner runner;
    QPointer<origamic::ui::MainWindow> window;

    // The window is rebuilt on a language change: every text is made again in the new language,
    // while the document, its undo history and the last result carry over.
    std::function<void(const QString&)> rebuild = [&](const QString& code) {
        QByteArray state;
        QByteArray geometry;
        if (window) {
            state = window->saveState();
            geometry = window->saveGeometry();
            window->hide();
            window->deleteLater();
        }
        origamic::ui::applyLanguage(code);
        window = new origamic::ui::MainWindow(&document, &runner);
        window->setAttribute(Qt::WA_DeleteOnClose);
        if (!state.isEmpty()) {
            window->restoreGeometry(geometry);
            window->restoreState(state);
        }
        QObject::connect(window, &origamic::ui::MainWindow::languageChangeRequested, &app,
                         [&rebuild](const QString& c) { QMetaObject::invokeMethod(qApp, [&rebuild, c] { rebuild(c); }, Qt::QueuedConnection); });
        window->show();
    };
    rebuild(origamic::ui::currentLanguage());

    const QStringList orphans = origamic::ui::MainWindow::orphanedRecoveryFiles();
    bool restored = false;
    if (!orphans.isEmpty()) {
        const auto answer = QMessageBox::question(
            window, Studio::tr("Recover unsaved work"),
            Studio::tr("Origamic Studio did not close properly last time. Restore the work it saved automatically?"),
            QMessageBox::Yes | QMessageBox::No);
        if (answer == QMessageBox::Yes && window->openFile(orphans.first())) {
            const auto& state = document.uiState();
            auto it = state.find("recovery.originalPath");
            document.setFilePath(it == state.end() ? QString() : QString::fromStdString(it->second));
            document.undoStack()->resetClean();  // recovered work is not saved anywhere yet
            restored = true;
        }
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
