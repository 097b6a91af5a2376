#pragma once
// `origamic suggest`: searches the light, k, a turn of the model, the depth mode and κ, and writes the
// best rigid cards with a contact sheet (core/suggest).

#include "cli/SegmentCommand.h"

namespace origamic::cli {

class SuggestCommand {
    Q_DECLARE_TR_FUNCTIONS(SuggestCommand)
public:
    static QString help();
    /// 0 with at least one suggestion written, 3 when no candidate made a rigid card, 1 on bad input files.
    static int run(const QStringList& args, QTextStream& out, QTextStream& err);
};

} // namespace origamic::cli
