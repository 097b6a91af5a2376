#pragma once
// How a card is drawn, shared by the writers and the studio's views (layout view, 3D preview,
// teaching panel) so the window shows a card exactly as it prints: line colours and dashes, patch
// shades and rectangles, label places. The number format and file errors are the writers' alone.
// No third-party library appears here.

#include "output/CardOutline.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace origamic::exportdetail {

struct Rgb {
    double r = 0, g = 0, b = 0;
};

// Line kinds: one place for the colours and dashes every format uses (mm).
inline constexpr Rgb kCutColour{0, 0, 0};
inline constexpr Rgb kMountainColour{0xd0 / 255.0, 0, 0};
inline constexpr Rgb kValleyColour{0, 0x50 / 255.0, 0xd0 / 255.0};
inline constexpr Rgb kOutlineColour{0x99 / 255.0, 0x99 / 255.0, 0x99 / 255.0};
inline constexpr double kLineWidthMm = 0.2;
inline constexpr double kOutlineWidthMm = 0.1;
inline const std::vector<double> kMountainDash{3, 1, 0.6, 1};
inline const std::vector<double> kValleyDash{2, 1};

/// Fill per patch id: layers by depth rank, connections a lighter tint of their source; none for
/// backdrop and ground (the paper itself).
std::vector<std::optional<Rgb>> patchShades(const SheetLayout& layout);

/// Sheet pixels of one patch merged into rectangles (row runs stacked while identical).
struct PixelRect {
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;  ///< Columns [c0, c1), rows [r0, r1).
    int patch = 0;
};
std::vector<PixelRect> patchRects(const LabelMap& sheet);

/// One label per layer: a point inside its largest patch, near that patch's centroid.
struct LayerLabel {
    int layer = 0;
    SheetPoint at;
};
std::vector<LayerLabel> layerLabels(const SheetLayout& layout);

/// At most 4 decimals, no trailing zeros, never "-0".
std::string num(double value);

/// A piece with its control points on the chord: written as a line (SVG L), counted as one.
bool isStraight(const CubicSegment& s);

/// Cubic flattened to points (excluding the start) with chord error ≤ toleranceMm.
void flatten(const CubicSegment& s, double toleranceMm, std::vector<SheetPoint>& out);

std::string cannotWrite(const std::filesystem::path& path, const std::string& reason);

/// Has `write` make the file in a temporary beside `path`, renamed over `path` only once it succeeded:
/// a failed export (a full disk, an error half-way) leaves the file that was there whole. A file the
/// user cannot write stays refused, and a link keeps naming the file it named. Where no temporary can be
/// made (a folder closed to new files), an existing file is written in place.
void replaceFile(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& temporary)>& write);

} // namespace origamic::exportdetail
