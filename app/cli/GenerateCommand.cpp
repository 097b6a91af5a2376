#include "cli/GenerateCommand.h"

#include "common/Error.h"
#include "locale/BundledSample.h"
#include "locale/HoldTexts.h"
#include "locale/Plurals.h"
#include "locale/PrintTexts.h"
#include "mesh/Mesh.h"
#include "output/Export.h"
#include "pipeline/Pipeline.h"
#include "suggest/Suggest.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <algorithm>
#include <optional>
#include <utility>

namespace origamic::cli {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }
QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

const char* ruleName(PaperRule rule)
{
    switch (rule) {
    case PaperRule::GroundAndBackdrop: return "1";
    case PaperRule::GroundOrBackdropAndStable: return "2";
    case PaperRule::TwoStableLayers: return "3";
    case PaperRule::None: break;
    }
    return "-";
}

/// "A:B" split at its one colon; UsageError naming `option` and `form` otherwise.
std::pair<QString, QString> splitPair(const QString& option, const QString& text, const QString& form)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 2)
        throw UsageError(GenerateCommand::tr("%1: expected %2, got \"%3\"").arg(option, form, text));
    return {parts[0], parts[1]};
}

/// Every output given can be written, and no two name one file (the second would overwrite the first).
void checkOutputs(const std::vector<std::pair<QString, std::filesystem::path>>& outputs, const std::filesystem::path& model)
{
    std::vector<std::pair<QString, std::filesystem::path>> given;
    for (const auto& [option, path] : outputs) {
        if (path.empty()) continue;
        Arguments::checkOutputFile(option, path, model);
        const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
        for (const auto& [earlier, other] : given)
            if (other == absolute)
                throw UsageError(GenerateCommand::tr("%1 and %2 both name %3: each output needs a file of its own")
                                     .arg(earlier, option, q(path)));
        given.emplace_back(option, absolute);
    }
}

} // namespace

GraphEdit GenerateCommand::parseEdit(const QString& option, const QString& text)
{
    GraphEdit e;
    if (option == QLatin1String("--move-layer")) {
        const auto [point, rank] = splitPair(option, text, QStringLiteral("X,Y:RANK"));
        e.kind = GraphEdit::Kind::MoveToRank;
        e.anchorMm = Arguments::parsePoint(option, point);
        e.rank = Arguments::parseInteger(option, rank, 0, 1000);
    } else if (option == QLatin1String("--hold-layer")) {
        // X,Y:KIND[:ARG] — what holds the layer, as the layer graph's context menu offers it.
        const QString form = QStringLiteral("X,Y:shelf:X2,Y2, X,Y:strip[:X], X,Y:rank:R, X,Y:merge:X2,Y2 or X,Y:auto");
        const QStringList parts = text.split(QLatin1Char(':'));
        if (parts.size() < 2 || parts.size() > 3)
            throw UsageError(GenerateCommand::tr("%1: expected %2, got \"%3\"").arg(option, form, text));
        e.anchorMm = Arguments::parsePoint(option, parts[0]);
        const QString kind = parts[1];
        const bool hasArg = parts.size() == 3;
        const bool needsArg = kind == QLatin1String("shelf") || kind == QLatin1String("rank") || kind == QLatin1String("merge");
        const bool none = kind == QLatin1String("auto");  // strip's argument is optional
        if (!needsArg && !none && kind != QLatin1String("strip"))
            throw UsageError(GenerateCommand::tr("%1: \"%2\" is not a way to hold a layer (shelf, strip, rank, merge or auto)")
                                 .arg(option, kind));
        if ((needsArg && !hasArg) || (none && hasArg))
            throw UsageError(GenerateCommand::tr("%1: expected %2, got \"%3\"").arg(option, form, text));
        if (kind == QLatin1String("shelf")) {
            e.kind = GraphEdit::Kind::HoldShelf;
            e.otherMm = Arguments::parsePoint(option, parts[2]);
        } else if (kind == QLatin1String("strip")) {
            e.kind = GraphEdit::Kind::HoldStrip;
            e.otherMm = {hasArg ? Arguments::parseNumber(option, parts[2], -5000, 5000) : e.anchorMm.x, 0};
        } else if (kind == QLatin1String("rank")) {
            e.kind = GraphEdit::Kind::MoveToRank;
            e.rank = Arguments::parseInteger(option, parts[2], 0, 1000);
        } else if (kind == QLatin1String("merge")) {
            e.kind = GraphEdit::Kind::Merge;
            e.otherMm = Arguments::parsePoint(option, parts[2]);
        } else {
            e.kind = GraphEdit::Kind::HoldAuto;
        }
    } else if (option == QLatin1String("--merge-layers")) {
        const auto [a, b] = splitPair(option, text, QStringLiteral("X1,Y1:X2,Y2"));
        e.kind = GraphEdit::Kind::Merge;
        e.anchorMm = Arguments::parsePoint(option, a);
        e.otherMm = Arguments::parsePoint(option, b);
    } else {
        e.kind = GraphEdit::Kind::Delete;
        e.anchorMm = Arguments::parsePoint(option, text);
        e.removeFromCard = option == QLatin1String("--remove-layer");
    }
    return e;
}

ReportContext reportContextOf(const CardResult& card, const PipelineParams& params, const std::filesystem::path& model)
{
    ReportContext context;
    context.modelPath = model.string();
    context.modelToCard = card.projection.modelToCard.empty() ? Mat4{} : card.projection.modelToCard.front();
    context.parameters = {{"k", params.shape.k},
                          {"alpha", params.shape.alpha},
                          {"beta", params.shape.beta},
                          {"canny-high", params.shape.cannyHigh},
                          {"canny-low", params.shape.cannyLow},
                          {"erode", params.shape.erodePx},
                          {"depth-band", card.shape.depthBandMm},
                          {"kappa", params.layers.kappaMm},
                          {"epsilon", params.layout.epsilon},
                          {"min-connection", params.layout.minConnectionMm},
                          {"vertical-width", params.layout.verticalWidthMm},
                          {"nu", params.layout.nu},
                          {"max-layers", params.refinement.maxLayers},
                          {"min-layer-area", params.refinement.minLayerAreaMm2},
                          {"rerank-steps", params.refinement.reRankSteps},
                          {"max-refinements", params.maxRefinements},
                          {"delta11", params.layout.delta11},
                          {"delta12", params.layout.delta12},
                          {"delta21", params.layout.delta21},
                          {"delta22", params.layout.delta22},
                          {"card-width", params.card.widthMm},
                          {"card-height", params.card.heightMm},
                          {"px-per-mm", params.card.pxPerMm}};
    // The quantization the card was made in: the one the search kept, or the one asked for.
    const DepthMode mode = card.initialLayers.layers.empty() ? params.layers.mode : card.initialLayers.mode;
    context.textParameters = {{"depth-band-search", params.shape.searchDepthBands ? "auto" : "off"},
                              {"depth-mode", depthModeName(mode)},
                              {"depth-mode-search", params.layers.searchDepthModes ? "auto" : "off"},
                              {"light", std::to_string(params.shape.light.x) + "," + std::to_string(params.shape.light.y)
                                            + "," + std::to_string(params.shape.light.z)}};
    context.silhouetteIoU = card.silhouetteIoU;
    context.initialLayers = card.initialLayers.layers;
    context.depthAgreement = card.depthAgreement;
    context.holds = card.holds;
    context.refinementLog = card.refinementLog;
    return context;
}

QStringList generateArguments(const Placement& placement, const PipelineParams& params)
{
    const auto n = [](double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); };
    const auto triple = [&](const Vec3& v) { return n(v.x) + QLatin1Char(',') + n(v.y) + QLatin1Char(',') + n(v.z); };
    QStringList a;
    a << QStringLiteral("--orient")
      << q(axisName(placement.orientation.up)) + QLatin1Char(',') + q(axisName(placement.orientation.front));
    a << QStringLiteral("--rotate") << triple(placement.rotationDeg);
    if (placement.scale > 0) a << QStringLiteral("--scale") << n(placement.scale);
    a << QStringLiteral("--card") << n(params.card.widthMm) + QLatin1Char('x') + n(params.card.heightMm);
    a << QStringLiteral("--px-per-mm") << n(params.card.pxPerMm);
    a << QStringLiteral("--light") << triple(params.shape.light) << QStringLiteral("--k") << n(params.shape.k);
    a << QStringLiteral("--alpha") << n(params.shape.alpha) << QStringLiteral("--beta") << n(params.shape.beta);
    a << QStringLiteral("--canny-high") << n(params.shape.cannyHigh) << QStringLiteral("--canny-low") << n(params.shape.cannyLow);
    a << QStringLiteral("--erode") << QString::number(params.shape.erodePx);
    a << QStringLiteral("--depth-band") << (params.shape.searchDepthBands ? QStringLiteral("auto") : n(params.shape.depthBandMm));
    a << QStringLiteral("--depth-mode")
      << (params.layers.searchDepthModes ? QStringLiteral("auto") : QLatin1String(depthModeName(params.layers.mode)));
    a << QStringLiteral("--kappa") << n(params.layers.kappaMm);
    a << QStringLiteral("--epsilon") << n(params.layout.epsilon);
    a << QStringLiteral("--min-connection") << n(params.layout.minConnectionMm);
    a << QStringLiteral("--vertical-width") << n(params.layout.verticalWidthMm) << QStringLiteral("--nu") << n(params.layout.nu);
    a << QStringLiteral("--max-layers") << QString::number(params.refinement.maxLayers);
    a << QStringLiteral("--min-layer-area") << n(params.refinement.minLayerAreaMm2);
    a << QStringLiteral("--rerank-steps") << n(params.refinement.reRankSteps);
    a << QStringLiteral("--max-refinements") << QString::number(params.maxRefinements);
    return a;
}

SuggestedRun readSuggestion(const QString& path)
{
    const QString option = QStringLiteral("--from-suggestion");
    const QString file = QFileInfo(path).isDir() ? path + QStringLiteral("/suggestion.json") : path;
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        throw UsageError(GenerateCommand::tr("%1: cannot read %2").arg(option, file));
    QJsonParseError error;
    const QJsonObject json = QJsonDocument::fromJson(f.readAll(), &error).object();
    const QJsonArray arguments = json.value(QStringLiteral("arguments")).toArray();
    if (error.error != QJsonParseError::NoError || arguments.isEmpty() || !json.value(QStringLiteral("model")).isString())
        throw UsageError(GenerateCommand::tr("%1: %2 is not a suggestion written by origamic suggest").arg(option, file));
    SuggestedRun run;
    run.model = json.value(QStringLiteral("model")).toString().toStdString();
    for (const QJsonValue& v : arguments) run.arguments << v.toString();
    return run;
}

bool GenerateCommand::parseLayoutOption(Arguments& args, const QString& t, PipelineParams& params)
{
    if (t == QLatin1String("--depth-mode")) {
        const QString v = args.value(t);
        params.layers.searchDepthModes = v == QLatin1String("auto");
        if (v == QLatin1String("auto")) params.layers.mode = DepthMode::Rank;
        else if (v == QLatin1String("rank")) params.layers.mode = DepthMode::Rank;
        else if (v == QLatin1String("longest-path")) params.layers.mode = DepthMode::LongestPath;
        else if (v == QLatin1String("measured")) params.layers.mode = DepthMode::Measured;
        else throw UsageError(tr("--depth-mode: expected auto, rank, longest-path or measured, got \"%1\"").arg(v));
    } else if (t == QLatin1String("--kappa")) params.layers.kappaMm = Arguments::parseNumber(t, args.value(t), 0.5, 100);
    else if (t == QLatin1String("--epsilon")) params.layout.epsilon = Arguments::parseNumber(t, args.value(t), 0, 1000);
    else if (t == QLatin1String("--min-connection"))
        params.layout.minConnectionMm = Arguments::parseNumber(t, args.value(t), 0.1, 200);
    else if (t == QLatin1String("--vertical-width"))
        params.layout.verticalWidthMm = Arguments::parseNumber(t, args.value(t), 0.5, 200);
    else if (t == QLatin1String("--nu")) params.layout.nu = Arguments::parseNumber(t, args.value(t), 1e-6, 1e6);
    else if (t == QLatin1String("--max-layers")) params.refinement.maxLayers = Arguments::parseInteger(t, args.value(t), 0, 1000);
    else if (t == QLatin1String("--min-layer-area"))
        params.refinement.minLayerAreaMm2 = Arguments::parseNumber(t, args.value(t), 0, 10000);
    else if (t == QLatin1String("--rerank-steps"))
        params.refinement.reRankSteps = Arguments::parseNumber(t, args.value(t), 0, 100);
    else if (t == QLatin1String("--max-refinements"))
        params.maxRefinements = Arguments::parseInteger(t, args.value(t), 0, 10000);
    else if (t == QLatin1String("--move-layer") || t == QLatin1String("--delete-layer")
             || t == QLatin1String("--remove-layer") || t == QLatin1String("--merge-layers")
             || t == QLatin1String("--hold-layer"))
        params.edits.push_back(parseEdit(t, args.value(t)));
    else
        return false;
    return true;
}

QString GenerateCommand::help()
{
    return tr("Usage: origamic generate [MODEL] [options] -o card.svg [--pdf F] [--dxf F] [--png F] [--report F.json]\n"
              "Makes a rigid 90-degree pop-up card from MODEL (default: the bundled bunny).\n\n")
        + shapeOptionsHelp()
        + tr("Layers and layout (thesis sections 4.2 and 5):\n"
             "  --depth-mode MODE     rank (thesis eq. 4.4), longest-path (paper eq. 4), measured\n"
             "                        (the model's own depth in steps of kappa), or auto: the card is\n"
             "                        made in rank and in longest-path and the better kept (default auto)\n"
             "  --kappa K             depth step between layers in mm (kappa, or delta-d) (default 6)\n"
             "  --epsilon E           largest erosion score of a horizontal connection, eq. 5.5 (default 0.6)\n"
             "  --min-connection MM   narrowest connection width in mm (default 3)\n"
             "  --vertical-width MM   width W_C of vertical connections, eq. 5.6 (default 4)\n"
             "  --nu V                weight of horizontal connection scores, eq. 5.7 (default 1)\n"
             "Refinement (repairs before merges):\n"
             "  --max-layers N        at most N layers in the card, for a simpler card (default 0: no limit)\n"
             "  --min-layer-area MM2  layers smaller than this join a neighbour before layout (default 5)\n"
             "  --rerank-steps S      re-ranking may reorder layers whose measured depths differ by at most\n"
             "                        S depth steps (default 1)\n"
             "  --max-refinements N   repair-or-merge rounds before giving up (default 60)\n"
             "Output:\n"
             "  -o, --output FILE     the layout as SVG (mm; cut, mountain, valley and outline layers)\n"
             "  --pdf FILE            a 1:1 printable PDF with a scale bar and a legend\n"
             "  --paper SIZE          a4, letter or a5 for the PDF (default a4)\n"
             "  --dxf FILE            DXF for cutting machines (layers CUT, MOUNTAIN, VALLEY, OUTLINE)\n"
             "  --png FILE            a preview picture\n"
             "  --report FILE         a JSON report of layers, connections, stability and timings\n"
             "Exit status: 0 a rigid card was written, 1 bad input file, 2 bad arguments,\n"
             "3 no rigid card could be made (nothing but the report is written).\n")
        + tr("Layer edits (card points in mm: x right of the centre line, y above the ground;\n"
             "repeatable, applied in the order given, before the refinement):\n"
             "  --move-layer X,Y:RANK       move the layer under X,Y to depth rank RANK (0 = frontmost)\n"
             "  --delete-layer X,Y          delete the layer under X,Y; its pixels join the neighbour\n"
             "                              sharing the longest border\n"
             "  --remove-layer X,Y          delete the layer under X,Y and cut its pixels off the card\n"
             "  --merge-layers X1,Y1:X2,Y2  merge the layer under X1,Y1 into the one under X2,Y2\n"
             "  --hold-layer X,Y:KIND[:ARG] choose what holds the layer under X,Y: shelf:X2,Y2 (it stands on\n"
             "                              the shelf of the layer under X2,Y2), strip[:X] (a support strip\n"
             "                              down to the ground at card x X, default its own x), rank:R,\n"
             "                              merge:X2,Y2, or auto (leave it to the program again)\n")
        + tr("Suggestions (origamic suggest):\n"
             "  --from-suggestion DIR       remake the card of DIR (DIR/N written by origamic suggest) from its\n"
             "                              suggestion.json; options after it override its parameters\n");
}

int GenerateCommand::run(const QStringList& argv, QTextStream& out, QTextStream& err)
{
    Arguments args(argv);
    ShapeOptions o;
    PipelineParams params;
    std::filesystem::path svg, pdf, dxf, png, report;
    ExportOptions exportOptions;
    exportOptions.texts = origamic::ui::printTexts();
    bool haveModel = false;
    std::optional<std::filesystem::path> suggestedModel;
    while (!args.atEnd()) {
        bool isOption = false;
        const QString t = args.next(isOption);
        if (t == QLatin1String("-h") || t == QLatin1String("--help")) {
            out << help();
            return 0;
        }
        if (t == QLatin1String("-o") || t == QLatin1String("--output")) svg = args.value(t).toStdString();
        else if (t == QLatin1String("--pdf")) pdf = args.value(t).toStdString();
        else if (t == QLatin1String("--dxf")) dxf = args.value(t).toStdString();
        else if (t == QLatin1String("--png")) png = args.value(t).toStdString();
        else if (t == QLatin1String("--report")) report = args.value(t).toStdString();
        else if (t == QLatin1String("--paper")) {
            const QString v = args.value(t).toLower();
            if (const auto paper = paperSizeNamed(v.toStdString())) exportOptions.paper = *paper;
            else throw UsageError(tr("%1: expected %2, got \"%3\"").arg(t, QStringLiteral("a4, letter, a5"), v));
        } else if (t == QLatin1String("--from-suggestion")) {
            // Its parameters next in line: options after it on the command line override them.
            const SuggestedRun run = readSuggestion(args.value(t));
            suggestedModel = run.model;
            args.insertNext(run.arguments);
        } else if (parseLayoutOption(args, t, params))
            continue;
        else
            parseShapeOptionOrModel(args, t, isOption, o, haveModel);
    }
    if (svg.empty()) throw UsageError(tr("no output file given (-o card.svg)"));
    checkShapeOptions(o);
    if (!haveModel && suggestedModel) o.model = *suggestedModel;
    else if (!haveModel) {
        o.model = origamic::ui::bundledSamplePath().toStdString();
        out << tr("no MODEL given: using the bundled Stanford bunny (%1)\n").arg(q(o.model));
    }
    params.card = o.card;
    params.shape = o.shape;
    params.merges = o.merges;
    checkOutputs({{QStringLiteral("-o"), svg}, {QStringLiteral("--pdf"), pdf}, {QStringLiteral("--dxf"), dxf},
                  {QStringLiteral("--png"), png}, {QStringLiteral("--report"), report}},
                 o.model);

    return runReportingErrors(err, [&]() -> int {
        checkCardFitsInMemory(o.card);  // before the model is read: a card this machine cannot hold is refused at once
        Stopwatch clock;
        Scene scene;
        scene.models.push_back({loadMesh(o.model), o.placement});
        const double loadMs = clock.elapsedMs();
        const Mesh& mesh = *scene.models.front().mesh;
        out << tr("read %1: %2, %3 (%4 degenerate skipped) in %5 ms\n")
                   .arg(q(o.model), tr("%n vert(ex|ices)", nullptr, int(mesh.positions.size())),
                        tr("%n triangle(s)", nullptr, int(mesh.triangles.size())))
                   .arg(mesh.report.degenerateSkipped)
                   .arg(loadMs, 0, 'f', 1);

        CardResult card = generateCard(scene, params);
        card.times.insert(card.times.begin(), {"load", loadMs});
        for (const LayerNote& n : card.initialLayers.notes) out << tr("note: %1\n").arg(q(n.message));
        for (const MergeNote& n : card.shape.mergeNotes)
            err << tr("warning: merge %1: %2\n").arg(n.group + 1).arg(q(n.message));
        for (const std::string& line : card.refinementLog) out << tr("refinement: %1\n").arg(q(line));
        for (const StageTime& t : card.times)
            out << tr("stage %1: %2 ms\n").arg(q(t.stage)).arg(t.milliseconds, 0, 'f', 1);

        out << tr("segments: %1, layers at first: %2, layers in the card: %3, connections: %4\n")
                   .arg(card.shape.segmentInfo.size())
                   .arg(card.initialLayers.layers.size())
                   .arg(card.layout.layers.layers.size())
                   .arg(card.layout.connections.size());
        for (const LayerStability& s : card.stability.layers) {
            const auto h = std::find_if(card.holds.begin(), card.holds.end(), [&](const LayerHold& x) { return x.layer == s.layer; });
            out << tr("layer %1: %2, %3, paper rule %4: %5\n")
                       .arg(s.layer)
                       .arg(s.rigid ? tr("rigid") : tr("moves"))
                       .arg(h == card.holds.end() ? tr("not assessed") : origamic::ui::holdText(*h))
                       .arg(QLatin1String(ruleName(s.paperRule)))
                       .arg(q(s.reason));
        }
        out << tr("silhouette IoU %1, depth agreement %2\n").arg(card.silhouetteIoU, 0, 'f', 3).arg(card.depthAgreement, 0, 'f', 2);

        ReportContext context = reportContextOf(card, params, o.model);

        if (!card.rigid()) {
            err << tr("error: could not make a rigid card: %1\n").arg(q(card.failure));
            if (!report.empty()) {
                context.times = card.times;
                writeReport(card.layout, card.stability, context, report);
                out << tr("wrote %1\n").arg(q(report));
            }
            return 3;
        }

        clock = Stopwatch();
        const CardOutline outline = outlineOf(card.layout);
        clock.lap(card.times, "outline");
        writeSvg(card.layout, outline, svg, exportOptions);
        out << tr("wrote %1\n").arg(q(svg));
        if (!pdf.empty()) {
            writePdf(card.layout, outline, pdf, exportOptions);
            out << tr("wrote %1\n").arg(q(pdf));
        }
        if (!dxf.empty()) {
            writeDxf(outline, dxf);
            out << tr("wrote %1\n").arg(q(dxf));
        }
        if (!png.empty()) {
            writePng(card.layout, outline, png, exportOptions);
            out << tr("wrote %1\n").arg(q(png));
        }
        clock.lap(card.times, "export");
        if (!report.empty()) {
            context.times = card.times;
            context.outline = &outline;
            writeReport(card.layout, card.stability, context, report);
            out << tr("wrote %1\n").arg(q(report));
        }
        out << tr("the card is rigid\n");
        return 0;
    });
}

} // namespace origamic::cli
