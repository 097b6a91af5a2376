#include "cli/SuggestCommand.h"

#include "cli/GenerateCommand.h"
#include "common/Error.h"
#include "locale/BundledSample.h"
#include "locale/PrintTexts.h"
#include "mesh/Mesh.h"
#include "output/Export.h"
#include "suggest/Suggest.h"

#include <QDir>
#include <QFileInfo>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <filesystem>
#include <optional>
#include <unistd.h>

namespace origamic::cli {

namespace {

QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }
QString number(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }
QString lightText(const Vec3& l) { return number(l.x) + QLatin1Char(',') + number(l.y) + QLatin1Char(',') + number(l.z); }

/// A bar redrawn in place on a terminal: "[#####.....] 23/54".
void drawBar(QTextStream& out, int done, int total)
{
    const int width = 30, filled = total > 0 ? width * done / total : width;
    out << '\r' << '[' << QString(filled, QLatin1Char('#')) << QString(width - filled, QLatin1Char('.')) << "] "
        << done << '/' << total;
    if (done >= total) out << '\n';
    out.flush();
}

QJsonObject scoreJson(const SuggestionScore& s)
{
    return {{QStringLiteral("total"), s.total},        {QStringLiteral("layers"), s.layers},
            {QStringLiteral("distances"), s.distances}, {QStringLiteral("depth_agreement"), s.agreement},
            {QStringLiteral("silhouette_iou"), s.iou},  {QStringLiteral("narrowest_connection_mm"), s.narrowestMm},
            {QStringLiteral("cut_length_mm"), s.cutMm}};
}

} // namespace

QString SuggestCommand::help()
{
    return tr("Usage: origamic suggest [MODEL] [options] -o DIR\n"
              "Searches the light, the shading threshold k, a turn of the model about the vertical axis, the depth\n"
              "mode and kappa for the best rigid cards of MODEL (default: the bundled bunny), and writes DIR/1..N\n"
              "(card.svg, card.png, report.json, suggestion.json) and DIR/contact-sheet.png.\n\n")
        + shapeOptionsHelp()
        + tr("Layers and layout: the options of origamic generate (--depth-mode, --kappa, --epsilon, ...) set the\n"
             "parameters the search starts from and keeps.\n"
             "Search:\n"
             "  -n N                  suggestions to write (default 6)\n"
             "  --candidates N        candidates of the coarse pass; the first is the given parameters (default 48)\n"
             "  --full N              best candidates rerun at full resolution (default: the larger of 6 and N)\n"
             "  --coarse S            the coarse pass runs at S times --px-per-mm (default 0.5)\n"
             "  --max-turn DEG        turns of the model up to DEG degrees either way, 0..30 (default 30)\n"
             "  --min-distance DEG    suggestions at least this far apart: light angle + turn difference +\n"
             "                        50 per unit of k + 10 for another depth mode + 2 per mm of kappa (default 20)\n"
             "  --threads N           worker threads (default: one per core)\n"
             "  -o, --output DIR      the directory to write\n"
             "Exit status: 0 suggestions written, 1 bad input file, 2 bad arguments, 3 no rigid card found.\n");
}

int SuggestCommand::run(const QStringList& argv, QTextStream& out, QTextStream& err)
{
    Arguments args(argv);
    ShapeOptions o;
    PipelineParams params;
    SuggestionSearch search;
    std::optional<int> full;
    std::filesystem::path dir;
    bool haveModel = false;
    while (!args.atEnd()) {
        bool isOption = false;
        const QString t = args.next(isOption);
        if (t == QLatin1String("-h") || t == QLatin1String("--help")) {
            out << help();
            return 0;
        }
        if (t == QLatin1String("-o") || t == QLatin1String("--output")) dir = args.value(t).toStdString();
        else if (t == QLatin1String("-n")) search.count = Arguments::parseInteger(t, args.value(t), 1, 100);
        else if (t == QLatin1String("--candidates")) search.candidates = Arguments::parseInteger(t, args.value(t), 1, 10000);
        else if (t == QLatin1String("--full")) full = Arguments::parseInteger(t, args.value(t), 1, 10000);
        else if (t == QLatin1String("--coarse")) search.coarseScale = Arguments::parseNumber(t, args.value(t), 0.1, 1);
        else if (t == QLatin1String("--max-turn")) search.maxTurnDeg = Arguments::parseNumber(t, args.value(t), 0, 30);
        else if (t == QLatin1String("--min-distance")) search.minDistance = Arguments::parseNumber(t, args.value(t), 0, 1000);
        else if (t == QLatin1String("--threads")) search.threads = Arguments::parseInteger(t, args.value(t), 1, 1024);
        else if (t == QLatin1String("--merge"))
            throw UsageError(tr("--merge: not with suggest, the segments change with every light"));
        else if (GenerateCommand::parseLayoutOption(args, t, params))
            continue;
        else
            parseShapeOptionOrModel(args, t, isOption, o, haveModel);
    }
    if (dir.empty()) throw UsageError(tr("no output directory given (-o DIR)"));
    Arguments::checkOutputFolder(QStringLiteral("-o"), dir);
    checkShapeOptions(o);
    search.fullResolution = full.value_or(std::max(6, search.count));
    if (search.fullResolution > search.candidates)
        throw UsageError(tr("--full (%1) must not exceed --candidates (%2)").arg(search.fullResolution).arg(search.candidates));
    if (search.count > search.fullResolution)
        throw UsageError(tr("-n (%1) must not exceed --full (%2)").arg(search.count).arg(search.fullResolution));
    if (!haveModel) {
        o.model = origamic::ui::bundledSamplePath().toStdString();
        out << tr("no MODEL given: using the bundled Stanford bunny (%1)\n").arg(q(o.model));
    }
    params.card = o.card;
    params.shape = o.shape;

    return runReportingErrors(err, [&]() -> int {
        checkCardFitsInMemory(o.card);
        Scene scene;
        scene.models.push_back({loadMesh(o.model), o.placement});
        const bool terminal = isatty(STDOUT_FILENO) == 1;
        if (terminal) search.progress = [&](int done, int total) { drawBar(out, done, total); };
        const SuggestionSet set = suggest(scene, params, search);
        if (set.suggestions.empty()) {
            err << tr("error: none of the %n candidate(s) made a rigid card", nullptr, int(set.candidates.size())) << '\n';
            return 3;
        }

        out << tr("%1 candidates, %2 at full resolution, in %3 s\n")
                   .arg(set.candidates.size())
                   .arg(search.fullResolution)
                   .arg(set.milliseconds / 1000, 0, 'f', 1);
        out << tr("score = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m: L layers of at least 1 % of the "
                  "card, D their distinct distances, rho depth agreement, IoU silhouette IoU, w narrowest connection, "
                  "C cut length; rigid cards only\n");
        out << tr("rank  score  layers  distances  agreement  IoU    light               k     turn  depth mode    kappa\n");
        std::filesystem::create_directories(dir);
        ExportOptions exportOptions;
        exportOptions.texts = origamic::ui::printTexts();
        std::vector<CardOutline> outlines;
        outlines.reserve(set.suggestions.size());
        std::vector<ContactSheetCard> sheet;
        for (std::size_t r = 0; r < set.suggestions.size(); ++r) {
            const Suggestion& s = set.suggestions[r];
            const SuggestionCandidate& c = s.candidate;
            out << QStringLiteral("%1  %2  %3  %4  %5  %6  %7  %8  %9  %10  %11\n")
                       .arg(r + 1, 4)
                       .arg(s.score.total, 5, 'f', 2)
                       .arg(s.score.layers, 6)
                       .arg(s.score.distances, 9)
                       .arg(s.score.agreement, 9, 'f', 2)
                       .arg(s.score.iou, 5, 'f', 3)
                       .arg(lightText(c.light), -18)
                       .arg(number(c.k), -4)
                       .arg(number(c.turnDeg), 4)
                       .arg(QLatin1String(depthModeName(c.mode)), -12)
                       .arg(number(c.kappaMm));

            const std::filesystem::path sub = dir / std::to_string(r + 1);
            std::filesystem::create_directories(sub);
            outlines.push_back(outlineOf(s.card.layout));
            const CardOutline& outline = outlines.back();
            writeSvg(s.card.layout, outline, sub / "card.svg", exportOptions);
            writePng(s.card.layout, outline, sub / "card.png", exportOptions);
            ReportContext context = reportContextOf(s.card, s.params, o.model);
            context.times = s.card.times;
            context.outline = &outline;
            writeReport(s.card.layout, s.card.stability, context, sub / "report.json");

            const QStringList generate = generateArguments(s.placement, s.params);
            QJsonObject json{{QStringLiteral("rank"), int(r + 1)},
                             {QStringLiteral("candidate"), s.index},
                             {QStringLiteral("model"), QFileInfo(q(o.model)).absoluteFilePath()},
                             {QStringLiteral("light"), QJsonArray{c.light.x, c.light.y, c.light.z}},
                             {QStringLiteral("k"), c.k},
                             {QStringLiteral("turn_deg"), c.turnDeg},
                             {QStringLiteral("depth_mode"), QLatin1String(depthModeName(c.mode))},
                             {QStringLiteral("kappa_mm"), c.kappaMm},
                             {QStringLiteral("score"), scoreJson(s.score)},
                             {QStringLiteral("score_formula"), QLatin1String(scoreFormula)},
                             {QStringLiteral("arguments"), QJsonArray::fromStringList(generate)}};
            QFile file(q(sub / "suggestion.json"));
            if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(json).toJson()) < 0) {
                err << tr("error: could not write %1\n").arg(file.fileName());
                return 1;
            }
            out << tr("      generate options: %1\n").arg(generate.join(QLatin1Char(' ')));

            ContactSheetCard card{&s.card.layout, &outline, {}};
            card.caption.push_back(tr("%1. score %2: %n layer(s)", nullptr, s.score.layers)
                                       .arg(r + 1)
                                       .arg(s.score.total, 0, 'f', 2)
                                       .toStdString());
            card.caption.push_back(tr("light %1, k %2, turn %3°").arg(lightText(c.light), number(c.k), number(c.turnDeg)).toStdString());
            card.caption.push_back(tr("%1, kappa %2 mm, agreement %3, IoU %4")
                                       .arg(QLatin1String(depthModeName(c.mode)), number(c.kappaMm))
                                       .arg(s.score.agreement, 0, 'f', 2)
                                       .arg(s.score.iou, 0, 'f', 2)
                                       .toStdString());
            sheet.push_back(std::move(card));
        }
        // The search's test: 2 more layers than the user's own parameters, or why not. Both sides are
        // one cut of the segments at the coarse resolution; generate tries several cuts and may keep more.
        const LayerGain gain = layerGainOf(set);
        out << tr("layers against your own parameters, each as one cut of the segments in the coarse pass "
                  "(generate tries several cuts and may keep more):\n");
        if (gain.gained())
            out << tr("  the best candidate keeps %n layer(s), %1 more than your parameters (%2)\n", nullptr, gain.best)
                       .arg(gain.best - gain.own)
                       .arg(gain.own);
        else if (gain.lostInRefinement())
            out << tr("  none keeps %1 more than your parameters (%2): %n candidate(s) had %3 or more layers at first, "
                      "but the refinement merged layers to make each card rigid (at most %4 kept)\n",
                      nullptr, gain.enoughAtFirst)
                       .arg(gain.gain)
                       .arg(gain.own)
                       .arg(gain.own + gain.gain)
                       .arg(gain.best);
        else
            out << tr("  none keeps %1 more than your parameters (%2): no candidate's segments give more than %3 layers "
                      "at first (of at least 1 % of the card), so no refinement could keep more\n")
                       .arg(gain.gain)
                       .arg(gain.own)
                       .arg(gain.mostAtFirst);
        writeContactSheet(sheet, dir / "contact-sheet.png");
        out << tr("wrote %1 and %2\n").arg(q(dir / "1"), q(dir / "contact-sheet.png"));
        return 0;
    });
}

} // namespace origamic::cli
