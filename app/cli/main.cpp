// origamic: the command-line face of the pipeline (segment, generate).
#include "cli/Arguments.h"
#include "cli/GenerateCommand.h"
#include "cli/SegmentCommand.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTextStream>
#include <QTranslator>

#include <cstdio>

namespace {

struct Cli {
    Q_DECLARE_TR_FUNCTIONS(Cli)
public:
    static QString usage()
    {
        return tr("Usage: origamic COMMAND [options]\n"
                  "Turns a 3D model into an origamic-architecture pop-up card.\n\n"
                  "Commands:\n"
                  "  segment    project a model and cut its silhouette into segments (thesis section 4.1)\n"
                  "  generate   make a rigid, printable pop-up card (SVG, PDF, DXF, PNG, JSON report)\n\n"
                  "  origamic COMMAND --help    options of a command\n"
                  "  origamic --version         the version\n");
    }
};

/// The translation to use: "zh_CN", "zh_TW" or empty for English (the source language).
/// ORIGAMIC_LANGUAGE=zh_CN|zh_TW|en overrides the system locale; any other value is ignored.
QString chosenLanguage()
{
    const QString forced = qEnvironmentVariable("ORIGAMIC_LANGUAGE").trimmed().replace(QLatin1Char('-'), QLatin1Char('_'));
    if (forced.compare(QLatin1String("zh_CN"), Qt::CaseInsensitive) == 0) return QStringLiteral("zh_CN");
    if (forced.compare(QLatin1String("zh_TW"), Qt::CaseInsensitive) == 0) return QStringLiteral("zh_TW");
    if (forced.compare(QLatin1String("en"), Qt::CaseInsensitive) == 0) return QString();

    const QLocale locale = QLocale::system();
    if (locale.language() != QLocale::Chinese) return QString();
    const auto territory = locale.territory();
    if (locale.script() == QLocale::TraditionalChineseScript || territory == QLocale::Taiwan
        || territory == QLocale::HongKong || territory == QLocale::Macao)
        return QStringLiteral("zh_TW");
    return QStringLiteral("zh_CN");
}

/// Installs the embedded origamic translation and, when the system has it, Qt's own qtbase one.
void installTranslations(QCoreApplication& app)
{
    const QString language = chosenLanguage();
    if (language.isEmpty()) return;
    auto* own = new QTranslator(&app);
    if (own->load(QStringLiteral(":/i18n/origamic_%1.qm").arg(language)))
        QCoreApplication::installTranslator(own);
    auto* qt = new QTranslator(&app);
    if (qt->load(QStringLiteral("qtbase_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("origamic"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ORIGAMIC_VERSION));
    installTranslations(app);
    QTextStream out(stdout), err(stderr);

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty()) {
        err << Cli::usage();
        return 2;
    }
    const QString command = args.takeFirst();
    if (command == QLatin1String("--help") || command == QLatin1String("-h") || command == QLatin1String("help")) {
        out << Cli::usage();
        return 0;
    }
    if (command == QLatin1String("--version")) {
        out << QStringLiteral("origamic %1\n").arg(QStringLiteral(ORIGAMIC_VERSION));
        return 0;
    }
    try {
        if (command == QLatin1String("segment"))
            return origamic::cli::SegmentCommand::run(args, out, err);
        if (command == QLatin1String("generate"))
            return origamic::cli::GenerateCommand::run(args, out, err);
        err << Cli::tr("origamic: unknown command \"%1\"\n").arg(command) << Cli::usage();
        return 2;
    } catch (const origamic::cli::UsageError& e) {
        err << Cli::tr("origamic %1: %2\n").arg(command, e.message())
            << Cli::tr("Try 'origamic %1 --help'.\n").arg(command);
        return 2;
    }
}
