#pragma once
// `origamic segment`: the shape stage from a model to a segment image.

#include "cli/Arguments.h"

#include <QTextStream>

#include <filesystem>
#include <functional>

namespace origamic::cli {

/// Options every pipeline subcommand shares: the model, its placement, the card and the shape parameters.
struct ShapeOptions {
    std::filesystem::path model;
    Placement placement;
    CardSpec card;
    ShapeParams shape;
    std::vector<MergeGroup> merges;
};

/// Consumes `option` (and its value) when it is a shape option; false when it is not one.
bool parseShapeOption(Arguments& args, const QString& option, ShapeOptions& out);
/// Any other token of a pipeline command: a shape option, else the one MODEL; UsageError for an
/// unknown option or a second model.
void parseShapeOptionOrModel(Arguments& args, const QString& token, bool isOption, ShapeOptions& out, bool& haveModel);
/// UsageError when the shape options contradict each other (--canny-low above --canny-high).
void checkShapeOptions(const ShapeOptions& options);
/// The help text for the shared options.
QString shapeOptionsHelp();

class SegmentCommand {
    Q_DECLARE_TR_FUNCTIONS(SegmentCommand)
public:
    static QString help();
    /// Returns the process exit code; UsageError escapes for main to report.
    static int run(const QStringList& args, QTextStream& out, QTextStream& err);
};

/// Runs a command's work; a bad file (exit 1), a bad parameter (exit 2) or any other failure
/// (exit 1) is reported on `err` as one line instead of escaping.
int runReportingErrors(QTextStream& err, const std::function<int()>& body);

/// Writes a label map as a colour PNG (labelColour per label); false on failure.
bool writeLabelImage(const LabelMap& labels, const std::filesystem::path& path);

} // namespace origamic::cli
