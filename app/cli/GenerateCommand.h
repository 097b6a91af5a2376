#pragma once
// `origamic generate`: the whole pipeline, from a model to a rigid, printable card.

#include "cli/SegmentCommand.h"

namespace origamic::cli {

class GenerateCommand {
    Q_DECLARE_TR_FUNCTIONS(GenerateCommand)
public:
    static QString help();
    /// 0 with a rigid card written, 3 when no rigid card could be made, 1 on bad input files.
    static int run(const QStringList& args, QTextStream& out, QTextStream& err);
};

} // namespace origamic::cli
