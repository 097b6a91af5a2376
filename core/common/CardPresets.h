#pragma once
// Named sheet sizes for a card, for the command line and the studio (CardSpec holds the numbers).

#include <array>
#include <optional>
#include <string_view>

namespace origamic {

/// A named sheet size (portrait, the full sheet: backdrop and ground together).
struct CardPreset {
    std::string_view name;
    double widthMm = 0, heightMm = 0;
};

/// A postcard (the 100 × 148 mm Japanese postcard), A6 and A5.
inline constexpr std::array<CardPreset, 3> kCardPresets{{{"postcard", 100, 148}, {"a6", 105, 148}, {"a5", 148, 210}}};

/// The preset of that name (lower case), if there is one.
inline std::optional<CardPreset> cardPreset(std::string_view name)
{
    for (const CardPreset& p : kCardPresets)
        if (p.name == name) return p;
    return std::nullopt;
}

} // namespace origamic
