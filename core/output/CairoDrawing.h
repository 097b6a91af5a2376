#pragma once
// What the cairo writers (CairoWriters.cpp, AssemblyPage.cpp) share: page units, the font, small
// drawing helpers, and the PDF's second page. Private to core/output; cairo stays out of Export.h.

#include "output/Export.h"
#include "output/ExportCommon.h"

#include <cairo.h>

#include <string>

namespace origamic::cairodetail {

inline constexpr double kPointsPerMm = 72.0 / 25.4;
inline constexpr double kMarginMm = 10;
inline const char* const kFontFamily = "Noto Sans CJK SC";  // fontconfig falls back to Noto Sans / sans-serif

inline void setColour(cairo_t* cr, const exportdetail::Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

inline void setDash(cairo_t* cr, const std::vector<double>& dash)
{
    cairo_set_dash(cr, dash.data(), static_cast<int>(dash.size()), 0);
}

/// Advance width of `s` at the current font size (user units).
inline double textWidth(cairo_t* cr, const std::string& s)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
}

/// Draws the assembly page on a `pageW` × `pageH` mm page (cr in mm): the card popped up at 90° and
/// half open, the numbered steps, the card's size and the paper to use, in `options.texts`.
void drawAssemblyPage(cairo_t* cr, const SheetLayout& layout, const CardOutline& outline, double pageW,
                      double pageH, const ExportOptions& options);

} // namespace origamic::cairodetail
