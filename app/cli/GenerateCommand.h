#pragma once
// `origamic generate`: the whole pipeline, from a model to a rigid, printable card.

#include "cli/SegmentCommand.h"
#include "layers/Layers.h"
#include "output/Export.h"
#include "pipeline/Pipeline.h"

#include <filesystem>

namespace origamic::cli {

class GenerateCommand {
    Q_DECLARE_TR_FUNCTIONS(GenerateCommand)
public:
    static QString help();
    /// 0 with a rigid card written, 3 when no rigid card could be made, 1 on bad input files.
    static int run(const QStringList& args, QTextStream& out, QTextStream& err);
    /// The value of --move-layer (X,Y:RANK), --merge-layers (X1,Y1:X2,Y2), --delete-layer or
    /// --remove-layer (X,Y), --hold-layer (X,Y:KIND[:ARG]) as a layer-graph edit addressed by card points in mm; UsageError otherwise.
    static GraphEdit parseEdit(const QString& option, const QString& text);
    /// Consumes a layers, layout or refinement option (--depth-mode … --max-refinements, layer edits);
    /// false when `option` is not one. `suggest` shares them.
    static bool parseLayoutOption(Arguments& args, const QString& option, PipelineParams& params);
};

/// The report's parameters and figures for `card`, made with `params` from `model`.
ReportContext reportContextOf(const CardResult& card, const PipelineParams& params, const std::filesystem::path& model);

/// The `generate` options that remake a card: placement, card, shape, layers, layout and refinement,
/// each number in its shortest exact form, so the same card comes out bit for bit.
QStringList generateArguments(const Placement& placement, const PipelineParams& params);

/// What a suggestion's suggestion.json gives `generate --from-suggestion`.
struct SuggestedRun {
    std::filesystem::path model;
    QStringList arguments;
};
/// Reads DIR/suggestion.json (or the file itself); UsageError naming --from-suggestion when it cannot.
SuggestedRun readSuggestion(const QString& path);

} // namespace origamic::cli
