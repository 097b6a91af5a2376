#include "document/Parameters.h"

#include <QCoreApplication>

namespace origamic::ui {

namespace {

// Each choice is its own message, so a translation (or the pseudo locale) cannot merge or split them.
const char* const depthModeChoices[] = {QT_TRANSLATE_NOOP("Parameters", "Rank"),
                                        QT_TRANSLATE_NOOP("Parameters", "Longest path"),
                                        QT_TRANSLATE_NOOP("Parameters", "Measured depth"),
                                        QT_TRANSLATE_NOOP("Parameters", "Automatic"), nullptr};

// Ranges follow the core's validate() functions, narrowed where a wider value makes no sense on paper.
std::vector<ParameterInfo> makeTable()
{
    using P = PipelineParams;
    using S = PipelineStage;
    return {
        {"card-width", QT_TRANSLATE_NOOP("Parameters", "Card"), QT_TRANSLATE_NOOP("Parameters", "Sheet width"), "mm",
         QT_TRANSLATE_NOOP("Parameters", "Width of the flat sheet; the backdrop and the ground share it."),
         20, 2000, 5, 0, S::Projection, [](const P& p) { return p.card.widthMm; },
         [](P& p, double v) { p.card.widthMm = v; }},
        {"card-height", QT_TRANSLATE_NOOP("Parameters", "Card"), QT_TRANSLATE_NOOP("Parameters", "Sheet height"), "mm",
         QT_TRANSLATE_NOOP("Parameters",
                           "Height of the flat sheet, both halves: the upper half becomes the backdrop, the lower the ground."),
         20, 2000, 5, 0, S::Projection, [](const P& p) { return p.card.heightMm; },
         [](P& p, double v) { p.card.heightMm = v; }},
        {"px-per-mm", QT_TRANSLATE_NOOP("Parameters", "Card"), QT_TRANSLATE_NOOP("Parameters", "Resolution"), "px/mm",
         QT_TRANSLATE_NOOP("Parameters",
                           "Raster pixels per millimetre for every stage. Higher is finer and slower."),
         0.5, 50, 0.5, 1, S::Projection, [](const P& p) { return p.card.pxPerMm; },
         [](P& p, double v) { p.card.pxPerMm = v; }},
        {"k", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Shading threshold k"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 4.1: a pixel is lit when n·l ≥ k. Lower k lights more of the model."),
         0, 1, 0.01, 2, S::Shape, [](const P& p) { return p.shape.k; }, [](P& p, double v) { p.shape.k = v; }},
        {"alpha", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Depth offset α"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 4.2: depth is remapped to clamp(β(α − C_d), 0, 1); α shifts the range."),
         -5, 5, 0.05, 2, S::Shape, [](const P& p) { return p.shape.alpha; },
         [](P& p, double v) { p.shape.alpha = v; }},
        {"beta", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Depth gain β"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 4.2: β stretches depth differences before edge detection."),
         0.05, 20, 0.05, 2, S::Shape, [](const P& p) { return p.shape.beta; },
         [](P& p, double v) { p.shape.beta = v; }},
        {"canny-high", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Canny high threshold"),
         "", QT_TRANSLATE_NOOP("Parameters", "Edges start where a step exceeds this share of the full range."), 0, 1,
         0.01, 2, S::Shape, [](const P& p) { return p.shape.cannyHigh; },
         [](P& p, double v) { p.shape.cannyHigh = v; }},
        {"canny-low", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Canny low threshold"),
         "", QT_TRANSLATE_NOOP("Parameters", "Edges continue while a step exceeds this share; at most the high threshold."),
         0, 1, 0.01, 2, S::Shape, [](const P& p) { return p.shape.cannyLow; },
         [](P& p, double v) { p.shape.cannyLow = v; }},
        {"erode", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Erosion"), "px",
         QT_TRANSLATE_NOOP("Parameters", "Pieces that vanish under an erosion of this radius are dropped, then the rest grow back."),
         0, 100, 1, 0, S::Shape, [](const P& p) { return static_cast<double>(p.shape.erodePx); },
         [](P& p, double v) { p.shape.erodePx = static_cast<int>(v); }},
        {"depth-band", QT_TRANSLATE_NOOP("Parameters", "Shape"), QT_TRANSLATE_NOOP("Parameters", "Depth bands"), "mm",
         QT_TRANSLATE_NOOP("Parameters",
                           "Segments deeper than this are cut along lines of equal depth this far apart, so a smooth body no edge closes becomes layers; 0 keeps the thesis' segments. Automatic makes the card of the thesis' segments and of 6, 4, 2 and 1 mm bands and keeps the one with the most layers."),
         -0.5, 100, 0.5, 1, S::Shape,
         [](const P& p) { return p.shape.searchDepthBands ? -0.5 : p.shape.depthBandMm; },
         [](P& p, double v) {
             p.shape.searchDepthBands = v < 0;  // the minimum is "Automatic"
             if (v >= 0) p.shape.depthBandMm = v;
         },
         nullptr, QT_TRANSLATE_NOOP("Parameters", "Automatic")},
        {"depth-mode", QT_TRANSLATE_NOOP("Parameters", "Layers"), QT_TRANSLATE_NOOP("Parameters", "Depth quantization"), "",
         QT_TRANSLATE_NOOP("Parameters",
                           "Rank: D' = D_L0 + κ·i (thesis eq. 4.4). Longest path: D = D_G + kΔd along the layer graph (paper eq. 4). Measured depth: the model's own depth in steps of κ, neighbours in one step joined. Automatic makes the card with rank and with longest path and keeps the better one."),
         0, 3, 1, 0, S::Layout,
         [](const P& p) {
             if (p.layers.searchDepthModes) return 3.0;  // the last choice is "Automatic"
             return p.layers.mode == DepthMode::Rank ? 0.0 : p.layers.mode == DepthMode::LongestPath ? 1.0 : 2.0;
         },
         [](P& p, double v) {
             p.layers.searchDepthModes = v >= 2.5;
             p.layers.mode = v < 0.5 || v >= 2.5 ? DepthMode::Rank : v < 1.5 ? DepthMode::LongestPath : DepthMode::Measured;
         },
         depthModeChoices},
        {"kappa", QT_TRANSLATE_NOOP("Parameters", "Layers"), QT_TRANSLATE_NOOP("Parameters", "Depth step κ / Δd"), "mm",
         QT_TRANSLATE_NOOP("Parameters", "Distance between neighbouring depth ranks; shrunk when the ground is too short."),
         0.5, 100, 0.5, 1, S::Layout, [](const P& p) { return p.layers.kappaMm; },
         [](P& p, double v) { p.layers.kappaMm = v; }},
        {"delta11", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "δ11"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 5.1: S_H = (1/|slope| + δ11)·δ12; keeps flat contours from scoring infinitely."),
         0, 10, 0.01, 2, S::Layout, [](const P& p) { return p.layout.delta11; },
         [](P& p, double v) { p.layout.delta11 = v; }},
        {"delta12", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "δ12"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 5.1: weight of the horizontal score S_H."), 0.01, 100, 0.1, 2, S::Layout,
         [](const P& p) { return p.layout.delta12; }, [](P& p, double v) { p.layout.delta12 = v; }},
        {"delta21", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "δ21"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 5.2: S_V = (|slope| + δ21)·δ22; lets vertical contours score."), 0, 10, 0.01, 2,
         S::Layout, [](const P& p) { return p.layout.delta21; }, [](P& p, double v) { p.layout.delta21 = v; }},
        {"delta22", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "δ22"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 5.2: weight of the vertical score S_V."), 0.01, 100, 0.1, 2, S::Layout,
         [](const P& p) { return p.layout.delta22; }, [](P& p, double v) { p.layout.delta22 = v; }},
        {"epsilon", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "Erosion limit ε"), "",
         QT_TRANSLATE_NOOP("Parameters",
                           "Eq. 5.5: a horizontal connection may eat at most ε pixels of its source layer per base pixel."),
         0, 10, 0.05, 2, S::Layout, [](const P& p) { return p.layout.epsilon; },
         [](P& p, double v) { p.layout.epsilon = v; }},
        {"min-connection", QT_TRANSLATE_NOOP("Parameters", "Connections"),
         QT_TRANSLATE_NOOP("Parameters", "Minimum connection width"), "mm",
         QT_TRANSLATE_NOOP("Parameters", "§5.4: narrower connections tear; they are not placed."), 0.5, 50, 0.5, 1,
         S::Layout, [](const P& p) { return p.layout.minConnectionMm; },
         [](P& p, double v) { p.layout.minConnectionMm = v; }},
        {"vertical-width", QT_TRANSLATE_NOOP("Parameters", "Connections"),
         QT_TRANSLATE_NOOP("Parameters", "Vertical connection width W_C"), "mm",
         QT_TRANSLATE_NOOP("Parameters", "§5.3, eq. 5.6: width of a vertical connection's connecting part."), 0.5, 50, 0.5,
         1, S::Layout, [](const P& p) { return p.layout.verticalWidthMm; },
         [](P& p, double v) { p.layout.verticalWidthMm = v; }},
        {"nu", QT_TRANSLATE_NOOP("Parameters", "Connections"), QT_TRANSLATE_NOOP("Parameters", "Score weight ν"), "",
         QT_TRANSLATE_NOOP("Parameters", "Eq. 5.7: weighs horizontal against vertical connection scores."), 0.01, 100, 0.1,
         2, S::Layout, [](const P& p) { return p.layout.nu; }, [](P& p, double v) { p.layout.nu = v; }},
        {"min-layer-area", QT_TRANSLATE_NOOP("Parameters", "Stability"),
         QT_TRANSLATE_NOOP("Parameters", "Minimum layer area"), "mm²",
         QT_TRANSLATE_NOOP("Parameters", "Layers smaller than this are unprintable slivers: the neighbour sharing the longest border takes them in before layout."),
         0, 1000, 1, 1, S::Layout, [](const P& p) { return p.refinement.minLayerAreaMm2; },
         [](P& p, double v) { p.refinement.minLayerAreaMm2 = v; }},
        {"rerank-steps", QT_TRANSLATE_NOOP("Parameters", "Stability"),
         QT_TRANSLATE_NOOP("Parameters", "Re-ranking reach (steps of κ)"), "",
         QT_TRANSLATE_NOOP("Parameters", "A layer may be moved behind the layer it rests on, to stand on its shelf, only when their measured depths differ by at most this many depth steps."),
         0, 20, 0.5, 1, S::Layout, [](const P& p) { return p.refinement.reRankSteps; },
         [](P& p, double v) { p.refinement.reRankSteps = v; }},
        {"max-layers", QT_TRANSLATE_NOOP("Parameters", "Stability"),
         QT_TRANSLATE_NOOP("Parameters", "Most layers"), "",
         QT_TRANSLATE_NOOP("Parameters", "At most this many layers in the card, for a simpler first card; 0 means no limit."),
         0, 100, 1, 0, S::Layout, [](const P& p) { return static_cast<double>(p.refinement.maxLayers); },
         [](P& p, double v) { p.refinement.maxLayers = static_cast<int>(v); }},
        {"max-refinements", QT_TRANSLATE_NOOP("Parameters", "Stability"),
         QT_TRANSLATE_NOOP("Parameters", "Refinement rounds"), "",
         QT_TRANSLATE_NOOP("Parameters",
                           "How many repair-or-merge rounds may run before the studio reports that the card cannot be made rigid."),
         0, 500, 1, 0, S::Layout, [](const P& p) { return static_cast<double>(p.maxRefinements); },
         [](P& p, double v) { p.maxRefinements = static_cast<int>(v); }},
    };
}

} // namespace

const std::vector<ParameterInfo>& parameterTable()
{
    static const std::vector<ParameterInfo> table = makeTable();
    return table;
}

const ParameterInfo* findParameter(const QString& key)
{
    for (const ParameterInfo& info : parameterTable())
        if (key == QLatin1String(info.key)) return &info;
    return nullptr;
}

QString translatedLabel(const ParameterInfo& info) { return QCoreApplication::translate("Parameters", info.label); }
QString translatedTooltip(const ParameterInfo& info) { return QCoreApplication::translate("Parameters", info.tooltip); }
QString translatedGroup(const ParameterInfo& info) { return QCoreApplication::translate("Parameters", info.group); }

QStringList translatedChoices(const ParameterInfo& info)
{
    QStringList choices;
    for (const char* const* c = info.choices; c && *c; ++c) choices << QCoreApplication::translate("Parameters", *c);
    return choices;
}

QString translatedSpecial(const ParameterInfo& info)
{
    return info.special ? QCoreApplication::translate("Parameters", info.special) : QString();
}

} // namespace origamic::ui
