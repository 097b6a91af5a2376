// origamic: the command-line face of the pipeline (segment, generate).
#include "cli/Arguments.h"
#include "cli/GenerateCommand.h"
#include "cli/SegmentCommand.h"
#include "cli/SuggestCommand.h"
#include "common/Memory.h"
#include "locale/Language.h"

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>
#include <optional>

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
                  "  origamic --version         the version\n")
            + tr("  suggest    search the light and the placement for the best cards, with a contact sheet\n")
            + tr("  origamic --language L COMMAND ...   messages and PDF texts in L: en, zh_CN or zh_TW\n");
    }
};

} // namespace

int main(int argc, char** argv)
{
    origamic::retainLargeAllocations();  // before any thread starts: one heap for all (common/Memory.h)
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("origamic"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ORIGAMIC_VERSION));
    QTextStream out(stdout), err(stderr);

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    // --language L (or --language=L) before the command wins over ORIGAMIC_LANGUAGE, which wins over the
    // system locale; an ORIGAMIC_LANGUAGE other than en, zh_CN, zh_TW is ignored.
    std::optional<QString> option;
    if (!args.isEmpty() && args.front().startsWith(QLatin1String("--language"))) {
        const QString name = args.takeFirst();
        if (name.startsWith(QLatin1String("--language="))) option = name.section(QLatin1Char('='), 1);
        else if (name == QLatin1String("--language")) option = args.isEmpty() ? QString() : args.takeFirst();
        else args.prepend(name);
    }
    const std::optional<QString> chosen = option ? origamic::ui::languageOf(*option) : std::nullopt;
    QString problem;
    origamic::ui::applyLanguage(chosen.value_or(origamic::ui::systemLanguage()), &problem);
    if (!problem.isEmpty()) err << Cli::tr("origamic: %1\n").arg(problem);
    if (option && !chosen) {
        err << Cli::tr("origamic: --language: expected en, zh_CN or zh_TW, got \"%1\"\n").arg(*option);
        return 2;
    }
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
        if (command == QLatin1String("suggest"))
            return origamic::cli::SuggestCommand::run(args, out, err);
        err << Cli::tr("origamic: unknown command \"%1\"\n").arg(command) << Cli::usage();
        return 2;
    } catch (const origamic::cli::UsageError& e) {
        err << Cli::tr("origamic %1: %2\n").arg(command, e.message())
            << Cli::tr("Try 'origamic %1 --help'.\n").arg(command);
        return 2;
    }
}
