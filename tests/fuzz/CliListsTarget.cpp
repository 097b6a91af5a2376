// Fuzz target for the command line's value parsers: an input is "OPTION:VALUE" (split at the first
// colon), OPTION one of the names below; the value goes to the parser that option uses.

#include "cli/Arguments.h"
#include "cli/GenerateCommand.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace origamic;
    using origamic::cli::Arguments;
    const QString input = QString::fromUtf8(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const qsizetype colon = input.indexOf(QLatin1Char(':'));
    if (colon < 0) return 0;
    const QString kind = input.left(colon), text = input.mid(colon + 1);
    const QString option = QStringLiteral("--") + kind;
    try {
        if (kind == QLatin1String("point")) {
            const Vec2 p = Arguments::parsePoint(option, text);
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::logic_error("parsePoint let a non-finite value through");
        } else if (kind == QLatin1String("merge")) {
            for (const MergeGroup& g : Arguments::parseMerges(option, text))
                if (g.size() < 2) throw std::logic_error("parseMerges returned a group of fewer than two points");
        } else if (kind == QLatin1String("vec3")) {
            Arguments::parseVec3(option, text);
        } else if (kind == QLatin1String("orientation")) {
            if (!Arguments::parseOrientation(option, text).valid())
                throw std::logic_error("parseOrientation returned axes that are not perpendicular");
        } else if (kind == QLatin1String("card")) {
            CardSpec card;
            Arguments::parseCardSize(option, text, card);
        } else if (kind == QLatin1String("integer")) {
            Arguments::parseInteger(option, text, -1000, 1000);
        } else if (kind == QLatin1String("move-layer") || kind == QLatin1String("merge-layers")
                   || kind == QLatin1String("delete-layer") || kind == QLatin1String("remove-layer")) {
            const GraphEdit e = cli::GenerateCommand::parseEdit(option, text);
            if (e.kind == GraphEdit::Kind::MoveToRank && (e.rank < 0 || e.rank > 1000))
                throw std::logic_error("parseEdit returned a rank outside 0..1000");
        }
    } catch (const cli::UsageError& e) {
        if (e.message().isEmpty()) throw std::logic_error("a usage error without a message");
    }
    return 0;
}
