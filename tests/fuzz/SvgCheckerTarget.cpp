// Fuzz target for the SVG checker's reader (tests/checker): parse, rebuild the faces, judge, report.

#include "SvgChecker.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace origamic::checker;
    CheckOptions options;
    options.pixelsPerMm = 2;  // coarse rasters keep each input in milliseconds; the reader is what is fuzzed
    options.maxPixels = 4.0e6;
    const CheckResult result = checkCardSvg(std::string(reinterpret_cast<const char*>(data), size), options);
    formatReport(result);
    return 0;
}
