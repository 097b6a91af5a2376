#pragma once
// A count with its noun in the right number, for the core's English messages ("1 vertex", "3 vertices").

#include <cstdint>
#include <string>
#include <string_view>

namespace origamic {

/// "1 vertex", "0 vertices", "3 vertices": `one` for exactly one, `many` for any other count.
inline std::string counted(std::uint64_t n, std::string_view one, std::string_view many)
{
    return std::to_string(n) + ' ' + std::string(n == 1 ? one : many);
}

} // namespace origamic
