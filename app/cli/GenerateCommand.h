#pragma once
// `origamic generate`: the whole pipeline, from a model to a rigid, printable card.

#include "cli/SegmentCommand.h"
#include "layers/Layers.h"

namespace origamic::cli {

class GenerateCommand {
    Q_DECLARE_TR_FUNCTIONS(GenerateCommand)
public:
    static QString help();
    /// 0 with a rigid card written, 3 when no rigid card could be made, 1 on bad input files.
    static int run(const QStringList& args, QTextStream& out, QTextStream& err);
    /// The value of --move-layer (X,Y:RANK), --merge-layers (X1,Y1:X2,Y2), --delete-layer or
    /// --remove-layer (X,Y) as a layer-graph edit addressed by card points in mm; UsageError otherwise.
    static GraphEdit parseEdit(const QString& option, const QString& text);
};

} // namespace origamic::cli
