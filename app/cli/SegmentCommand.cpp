#include "cli/SegmentCommand.h"

#include "common/Error.h"
#include "common/Stopwatch.h"
#include "locale/BundledSample.h"
#include "locale/Plurals.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "projection/Projection.h"

#include <QImage>

#include <new>

namespace origamic::cli {

namespace {
QString ms(double v) { return QString::number(v, 'f', 1); }
} // namespace

bool parseShapeOption(Arguments& args, const QString& option, ShapeOptions& o)
{
    if (option == QLatin1String("--orient"))
        o.placement.orientation = Arguments::parseOrientation(option, args.value(option));
    else if (option == QLatin1String("--rotate"))
        o.placement.rotationDeg = Arguments::parseVec3(option, args.value(option));
    else if (option == QLatin1String("--scale"))
        o.placement.scale = Arguments::parseNumber(option, args.value(option), 1e-9, 1e9);
    else if (option == QLatin1String("--light")) {
        o.shape.light = Arguments::parseVec3(option, args.value(option));
        if (length(o.shape.light) == 0)
            throw UsageError(SegmentCommand::tr("--light: the direction must not be zero"));
    } else if (option == QLatin1String("--k"))
        o.shape.k = Arguments::parseNumber(option, args.value(option), 0, 1);
    else if (option == QLatin1String("--alpha"))
        o.shape.alpha = Arguments::parseNumber(option, args.value(option), -100, 100);
    else if (option == QLatin1String("--beta"))
        o.shape.beta = Arguments::parseNumber(option, args.value(option), 1e-6, 1000);
    else if (option == QLatin1String("--canny-high"))
        o.shape.cannyHigh = Arguments::parseNumber(option, args.value(option), 0, 1);
    else if (option == QLatin1String("--canny-low"))
        o.shape.cannyLow = Arguments::parseNumber(option, args.value(option), 0, 1);
    else if (option == QLatin1String("--erode"))
        o.shape.erodePx = Arguments::parseInteger(option, args.value(option), 0, 100);
    else if (option == QLatin1String("--depth-band")) {
        const QString v = args.value(option);
        o.shape.searchDepthBands = v.trimmed() == QLatin1String("auto");
        bool number = false;
        v.trimmed().toDouble(&number);
        if (!o.shape.searchDepthBands && !number)
            throw UsageError(SegmentCommand::tr("%1: \"%2\" is neither auto nor a depth in mm").arg(option, v));
        if (!o.shape.searchDepthBands) o.shape.depthBandMm = Arguments::parseNumber(option, v, 0, 1000);
    }
    else if (option == QLatin1String("--merge")) {
        auto groups = Arguments::parseMerges(option, args.value(option));
        o.merges.insert(o.merges.end(), groups.begin(), groups.end());
    } else if (option == QLatin1String("--card"))
        Arguments::parseCardSize(option, args.value(option), o.card);
    else if (option == QLatin1String("--px-per-mm"))
        o.card.pxPerMm = Arguments::parseNumber(option, args.value(option), 0.5, 50);
    else
        return false;
    return true;
}

void parseShapeOptionOrModel(Arguments& args, const QString& t, bool isOption, ShapeOptions& o, bool& haveModel)
{
    if (isOption || t.startsWith(QLatin1Char('-'))) {
        if (!parseShapeOption(args, t, o)) throw UsageError(SegmentCommand::tr("unknown option %1").arg(t));
    } else if (!haveModel) {
        o.model = t.toStdString();
        haveModel = true;
    } else
        throw UsageError(SegmentCommand::tr("only one MODEL may be given, \"%1\" is a second").arg(t));
}

void checkShapeOptions(const ShapeOptions& o)
{
    if (o.shape.cannyLow > o.shape.cannyHigh)
        throw UsageError(SegmentCommand::tr("--canny-low (%1) must not exceed --canny-high (%2)")
                             .arg(o.shape.cannyLow)
                             .arg(o.shape.cannyHigh));
}

QString shapeOptionsHelp()
{
    return SegmentCommand::tr(
        "Model placement:\n"
        "  --orient UP,FRONT     signed model axes: UP becomes card up, FRONT faces the viewer (default +y,+z)\n"
        "  --rotate X,Y,Z        extra rotations in degrees about card x, y, z (default 0,0,0)\n"
        "  --scale S             millimetres per model unit (default: fit the card)\n"
        "Card:\n"
        "  --card WxH|NAME       flat sheet size in millimetres, or postcard (100x148), a6 (105x148)\n"
        "                        or a5 (148x210) (default 150x200)\n"
        "  --px-per-mm N         raster resolution (default 5)\n"
        "Shape stage (thesis section 4.1):\n"
        "  --light X,Y,Z         direction towards the light in card space (default -0.45,0.75,0.5)\n"
        "  --k K                 bi-level shading threshold, n.l >= k is lit, 0..1 (default 0.5)\n"
        "  --alpha A --beta B    depth remap C'd = clamp(B(A - Cd), 0, 1) (default 1, 1)\n"
        "  --canny-high H        Canny high threshold, 0..1 (default 0.25)\n"
        "  --canny-low L         Canny low threshold, 0..H (default 0.1)\n"
        "  --erode PX            drop pieces thinner than this radius in pixels (default 3)\n"
        "  --depth-band MM|auto  cut segments deeper than MM along iso-depth lines MM apart;\n"
        "                        0 keeps the thesis' segments; auto (the default) makes the card\n"
        "                        of the thesis' segments and of 6, 4, 2 and 1 mm bands, keeps the\n"
        "                        best (segment shows auto as the thesis' segments)\n"
        "  --merge \"X,Y+X,Y\"     merge the segments under these card points (mm); repeat or\n"
        "                        separate groups with ';'\n");
}

QString SegmentCommand::help()
{
    return tr("Usage: origamic segment [MODEL] [options] -o segments.png [--debug-dir DIR]\n"
              "Projects MODEL (default: the bundled bunny) onto the card, cuts its silhouette into segments and writes them as an image.\n\n")
        + shapeOptionsHelp()
        + tr("Output:\n"
             "  -o, --output FILE     the segment image (PNG)\n"
             "  --debug-dir DIR       also write every stage's image into DIR\n");
}

int runReportingErrors(QTextStream& err, const std::function<int()>& body)
{
    try {
        return body();
    } catch (const InputError& e) {
        err << SegmentCommand::tr("error: %1\n").arg(QString::fromStdString(e.what()));
    } catch (const ParameterError& e) {
        err << SegmentCommand::tr("error: %1\n").arg(QString::fromStdString(e.what()));
        return 2;
    } catch (const std::bad_alloc&) {
        // Past the up-front checks (the card's rasters, the model's file): say what to lower, not "std::bad_alloc".
        err << SegmentCommand::tr("error: not enough memory to make this card: use a simplified model, a lower "
                                  "--px-per-mm or a smaller card\n");
    } catch (const std::exception& e) {
        err << SegmentCommand::tr("error: %1\n").arg(QString::fromStdString(e.what()));
    }
    return 1;
}

bool writeLabelImage(const LabelMap& labels, const std::filesystem::path& path)
{
    QImage image(labels.width, labels.height, QImage::Format_RGB888);
    for (int y = 0; y < labels.height; ++y) {
        uchar* row = image.scanLine(y);
        for (int x = 0; x < labels.width; ++x) {
            const auto c = labels.at(x, y) > 0 ? labelColour(labels.at(x, y)) : std::array<std::uint8_t, 3>{255, 255, 255};
            row[3 * x] = c[0];
            row[3 * x + 1] = c[1];
            row[3 * x + 2] = c[2];
        }
    }
    return image.save(QString::fromStdString(path.string()), "PNG");
}

int SegmentCommand::run(const QStringList& argv, QTextStream& out, QTextStream& err)
{
    Arguments args(argv);
    ShapeOptions o;
    std::filesystem::path output, debugDir;
    bool haveModel = false;
    while (!args.atEnd()) {
        bool isOption = false;
        const QString token = args.next(isOption);
        if (token == QLatin1String("-h") || token == QLatin1String("--help")) {
            out << help();
            return 0;
        }
        if (token == QLatin1String("-o") || token == QLatin1String("--output"))
            output = args.value(token).toStdString();
        else if (token == QLatin1String("--debug-dir"))
            debugDir = args.value(token).toStdString();
        else
            parseShapeOptionOrModel(args, token, isOption, o, haveModel);
    }
    if (!haveModel) {
        o.model = origamic::ui::bundledSamplePath().toStdString();
        out << tr("no MODEL given: using the bundled Stanford bunny (%1)\n").arg(QString::fromStdString(o.model.string()));
    }
    if (output.empty())
        throw UsageError(tr("no output file given (-o segments.png)"));
    Arguments::checkOutputFile(QStringLiteral("-o"), output, o.model);
    if (!debugDir.empty()) Arguments::checkOutputFolder(QStringLiteral("--debug-dir"), debugDir);
    checkShapeOptions(o);

    return runReportingErrors(err, [&]() -> int {
        checkCardFitsInMemory(o.card);  // before the model is read: a card this machine cannot hold is refused at once
        Stopwatch clock;
        Scene scene;
        scene.models.push_back({loadMesh(o.model), o.placement});
        const Mesh& mesh = *scene.models.front().mesh;
        const double loadMs = clock.elapsedMs();
        out << tr("read %1: %2, %3 (%4, %5 degenerate skipped) in %6 ms\n")
                   .arg(QString::fromStdString(o.model.string()), tr("%n vert(ex|ices)", nullptr, int(mesh.positions.size())),
                        tr("%n triangle(s)", nullptr, int(mesh.triangles.size())),
                        tr("%n polygon(s) triangulated", nullptr, int(mesh.report.polygonsTriangulated)))
                   .arg(mesh.report.degenerateSkipped)
                   .arg(ms(loadMs));

        clock = Stopwatch();
        const ProjectionMaps maps = project(scene, o.card);
        std::size_t covered = 0;
        for (auto c : maps.coverage.pixels) covered += c ? 1 : 0;
        out << tr("projected to %1 x %2 px (%3 px/mm), silhouette %4 px, in %5 ms\n")
                   .arg(maps.coverage.width)
                   .arg(maps.coverage.height)
                   .arg(o.card.pxPerMm)
                   .arg(covered)
                   .arg(ms(clock.elapsedMs()));
        if (covered == 0) {
            err << tr("error: the model is not visible on the card; check --orient, --rotate and --scale\n");
            return 1;
        }

        const ShapeResult result = runShapeStage(maps, o.shape, o.merges);
        for (const StageTime& t : result.times)
            out << tr("stage %1: %2 ms\n").arg(QString::fromStdString(t.stage), ms(t.milliseconds));
        for (const MergeNote& note : result.mergeNotes)
            err << tr("warning: merge %1: %2\n").arg(note.group + 1).arg(QString::fromStdString(note.message));
        out << tr("pieces: %1, survived erosion: %2, segments: %3\n")
                   .arg(result.pieceCount)
                   .arg(result.survivingPieceCount)
                   .arg(result.segmentInfo.size());

        if (!writeLabelImage(result.segments, output)) {
            err << tr("error: could not write %1\n").arg(QString::fromStdString(output.string()));
            return 1;
        }
        out << tr("wrote %1\n").arg(QString::fromStdString(output.string()));
        if (!debugDir.empty()) {
            writeStageImages(result, debugDir);
            out << tr("wrote the stage images to %1\n").arg(QString::fromStdString(debugDir.string()));
        }
        return 0;
    });
}

} // namespace origamic::cli
