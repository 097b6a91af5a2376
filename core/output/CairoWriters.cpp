// PDF (1:1 on A4, Letter or A5, scale bar and legend, then the assembly page) and PNG preview, both
// drawn with cairo (Export.h).
#include "output/CairoDrawing.h"
#include "output/Export.h"
#include "output/ExportCommon.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace origamic {

namespace {

using namespace exportdetail;
using namespace cairodetail;

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

/// Maps sheet mm to the current user space (mm) with the sheet's top-left corner at (ox, oy).
struct PageFrame {
    double ox = 0, oy = 0, W = 0, H = 0;
    double x(double sx) const { return ox + sx + W / 2; }
    double y(double v) const { return oy + H / 2 - v; }
};

void drawShading(cairo_t* cr, const CardOutline& outline, const SheetLayout& layout, const PageFrame& at)
{
    const auto shades = patchShades(layout);
    // One path per patch, bounded by the cut curves themselves: no seams between pixel rows, and the
    // shade meets the cut line exactly; holes by the even-odd rule, as in the SVG.
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    for (const PatchRegion& region : outline.regions) {
        const auto i = static_cast<std::size_t>(region.patch);
        if (i >= shades.size() || !shades[i] || region.loops.empty()) continue;
        for (const auto& loop : region.loops) {
            cairo_move_to(cr, at.x(loop.front().p0.x), at.y(loop.front().p0.v));
            for (const CubicSegment& s : loop)
                cairo_curve_to(cr, at.x(s.c0.x), at.y(s.c0.v), at.x(s.c1.x), at.y(s.c1.v), at.x(s.p1.x), at.y(s.p1.v));
            cairo_close_path(cr);
        }
        setColour(cr, *shades[i]);
        cairo_fill(cr);
    }
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
}

/// Outline, cuts and folds; `minWidth` keeps lines visible on coarse raster previews.
void drawLines(cairo_t* cr, const CardOutline& outline, const PageFrame& at, double minWidth)
{
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    setColour(cr, kOutlineColour);
    cairo_set_line_width(cr, std::max(kOutlineWidthMm, minWidth));
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_rectangle(cr, at.ox, at.oy, at.W, at.H);
    cairo_stroke(cr);

    setColour(cr, kCutColour);
    cairo_set_line_width(cr, std::max(kLineWidthMm, minWidth));
    for (const CutPath& c : outline.cuts) {
        if (c.segments.empty()) continue;
        cairo_move_to(cr, at.x(c.segments.front().p0.x), at.y(c.segments.front().p0.v));
        for (const CubicSegment& s : c.segments)
            cairo_curve_to(cr, at.x(s.c0.x), at.y(s.c0.v), at.x(s.c1.x), at.y(s.c1.v), at.x(s.p1.x), at.y(s.p1.v));
        if (c.closed) cairo_close_path(cr);
        cairo_stroke(cr);
    }
    for (const FoldLine& f : outline.folds) {
        const bool mountain = f.kind == FoldKind::Mountain;
        setColour(cr, mountain ? kMountainColour : kValleyColour);
        setDash(cr, mountain ? kMountainDash : kValleyDash);
        cairo_move_to(cr, at.x(f.a.x), at.y(f.a.v));
        cairo_line_to(cr, at.x(f.b.x), at.y(f.b.v));
        cairo_stroke(cr);
    }
    cairo_set_dash(cr, nullptr, 0, 0);
}

void drawLabels(cairo_t* cr, const SheetLayout& layout, const PageFrame& at, double size)
{
    cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_set_source_rgb(cr, 0.38, 0.38, 0.38);
    for (const LayerLabel& l : layerLabels(layout)) {
        const std::string text = std::to_string(l.layer);
        cairo_text_extents_t e;
        cairo_text_extents(cr, text.c_str(), &e);
        cairo_move_to(cr, at.x(l.at.x) - e.width / 2 - e.x_bearing, at.y(l.at.v) + e.height / 2);
        cairo_show_text(cr, text.c_str());
    }
}

/// Legend items and the 50 mm scale bar in one row starting at (x, baseline y), font `size` mm; the
/// bar on a row of its own below when `barBelow` (narrow pages).
void drawLegendRow(cairo_t* cr, const PrintTexts& t, double x, double y, double size, bool barBelow)
{
    const double x0 = x;
    cairo_set_font_size(cr, size);
    const double sample = 8, gap = 1.5, itemGap = 5;
    struct Item {
        const std::string* text;
        Rgb colour;
        const std::vector<double>* dash;
        double width;
    };
    const std::vector<double> solid;
    const Item items[] = {{&t.cut, kCutColour, &solid, kLineWidthMm * 1.5},
                          {&t.mountain, kMountainColour, &kMountainDash, kLineWidthMm * 1.5},
                          {&t.valley, kValleyColour, &kValleyDash, kLineWidthMm * 1.5},
                          {&t.outline, kOutlineColour, &solid, kOutlineWidthMm * 2}};
    for (const Item& it : items) {
        setColour(cr, it.colour);
        cairo_set_line_width(cr, it.width);
        setDash(cr, *it.dash);
        cairo_move_to(cr, x, y - size * 0.35);
        cairo_line_to(cr, x + sample, y - size * 0.35);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, x + sample + gap, y);
        cairo_show_text(cr, it.text->c_str());
        x += sample + gap + textWidth(cr, *it.text) + itemGap;
    }
    if (barBelow) {
        x = x0;
        y += size * 2.2;
    }
    // Scale bar: 50 mm with a tick every 10 mm, so the print can be checked with a ruler.
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.3);
    const double by = y - size * 0.35;
    cairo_move_to(cr, x, by);
    cairo_line_to(cr, x + 50, by);
    for (int k = 0; k <= 5; ++k) {
        cairo_move_to(cr, x + 10 * k, by - (k % 5 == 0 ? 1.5 : 0.8));
        cairo_line_to(cr, x + 10 * k, by);
    }
    cairo_stroke(cr);
    cairo_move_to(cr, x + 50 + gap, y);
    cairo_show_text(cr, t.scaleBar.c_str());
}

/// The legend row's width at font `size`: its texts, which grow with the size, and its fixed parts
/// (line samples, gaps and, `withBar`, the 50 mm bar), which do not.
struct LegendWidth {
    double text = 0, fixed = 0;
    double total() const { return text + fixed; }
};
LegendWidth legendRowWidth(cairo_t* cr, const PrintTexts& t, double size, bool withBar)
{
    cairo_set_font_size(cr, size);
    LegendWidth w;
    for (const std::string* s : {&t.cut, &t.mountain, &t.valley, &t.outline}) {
        w.text += textWidth(cr, *s);
        w.fixed += 8 + 1.5 + 5;
    }
    if (withBar) {
        w.text += textWidth(cr, t.scaleBar);
        w.fixed += 50 + 1.5;
    }
    return w;
}

/// Shows `text` at (x, y) shrunk so that it is at most `maxWidth` wide.
void fitText(cairo_t* cr, const std::string& text, double x, double y, double size, double maxWidth)
{
    cairo_set_font_size(cr, size);
    const double w = textWidth(cr, text);
    if (w > maxWidth && w > 0) cairo_set_font_size(cr, size * maxWidth / w);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, text.c_str());
}

void checkCairo(cairo_status_t status, const std::filesystem::path& path)
{
    if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(cannotWrite(path, cairo_status_to_string(status)));
}

/// The PDF into `file`, errors naming `path` (the file the user asked for).
void drawPdf(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& file,
             const std::filesystem::path& path, const ExportOptions& options, double pw, double ph)
{
    const double W = outline.widthMm, H = outline.heightMm;
    Surface surface(cairo_pdf_surface_create(file.c_str(), pw * kPointsPerMm, ph * kPointsPerMm));
    checkCairo(cairo_surface_status(surface.get()), path);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, options.texts.title.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "Origamic Studio " ORIGAMIC_VERSION);
    Context cr(cairo_create(surface.get()));
    cairo_scale(cr.get(), kPointsPerMm, kPointsPerMm);  // user units are mm from here on
    cairo_select_font_face(cr.get(), kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    // Roomy pages get a title above and the legend below the sheet; tight ones use the margins.
    const double spare = ph - H - 2 * kMarginMm;
    const bool roomy = spare >= 30;
    PageFrame at;
    at.W = W;
    at.H = H;
    at.ox = (pw - W) / 2;
    at.oy = roomy ? kMarginMm + 9 : (ph - H) / 2;
    const double textWidthMax = pw - 2 * kMarginMm;

    if (options.shadeLayers) drawShading(cr.get(), outline, layout, at);
    drawLines(cr.get(), outline, at, 0);
    drawLabels(cr.get(), layout, at, 3);

    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    const double titleSize = roomy ? 5 : 3.5;
    fitText(cr.get(), options.texts.title, kMarginMm, at.oy - (roomy ? 4 : 2), titleSize, textWidthMax);
    const double bottom = at.oy + H;
    double legendSize = roomy ? 3 : 2.5;
    const LegendWidth row = legendRowWidth(cr.get(), options.texts, legendSize, true);
    bool barBelow = false;
    if (row.total() > textWidthMax) {
        // Smaller type fits the row unless its fixed parts nearly fill it (A5): then the bar goes below.
        const double shrunk = legendSize * textWidthMax / row.total();
        if (legendRowWidth(cr.get(), options.texts, shrunk, true).total() <= textWidthMax) legendSize = shrunk;
        else {
            barBelow = true;
            const LegendWidth items = legendRowWidth(cr.get(), options.texts, legendSize, false);
            if (items.total() > textWidthMax) legendSize *= (textWidthMax - items.fixed) / items.text;
        }
    }
    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    fitText(cr.get(), options.texts.instructions, kMarginMm, bottom + (roomy ? 7 : 3.5), roomy ? 3.5 : 2.5,
            textWidthMax);
    drawLegendRow(cr.get(), options.texts, kMarginMm, bottom + (roomy ? 15 : 7.5), legendSize, barBelow);
    cairo_show_page(cr.get());

    drawAssemblyPage(cr.get(), layout, outline, pw, ph, options);
    cairo_show_page(cr.get());
    cr.reset();
    cairo_surface_finish(surface.get());
    checkCairo(cairo_surface_status(surface.get()), path);
}

} // namespace

PaperSheet paperSheet(PaperSize paper)
{
    switch (paper) {
    case PaperSize::Letter: return {215.9, 279.4, "Letter (215.9 x 279.4 mm)"};
    case PaperSize::A5: return {148, 210, "A5 (148 x 210 mm)"};
    case PaperSize::A4: break;
    }
    return {210, 297, "A4 (210 x 297 mm)"};
}

std::optional<PaperSize> paperSizeNamed(std::string_view name)
{
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "a4") return PaperSize::A4;
    if (lower == "letter") return PaperSize::Letter;
    if (lower == "a5") return PaperSize::A5;
    return std::nullopt;
}

void writePdf(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options)
{
    const double W = outline.widthMm, H = outline.heightMm;
    const PaperSheet paper = paperSheet(options.paper);
    const double shortSide = paper.widthMm, longSide = paper.heightMm;
    const char* paperName = paper.name;
    // Portrait or landscape, whichever fits 1:1 with the margins; prefer more room for the legend.
    double pw = 0, ph = 0;
    for (const auto& [w, h] : {std::pair{shortSide, longSide}, std::pair{longSide, shortSide}}) {
        if (W + 2 * kMarginMm > w || H + 2 * kMarginMm > h) continue;
        if (pw == 0 || h - H > ph - H) pw = w, ph = h;
    }
    if (pw == 0)
        throw std::runtime_error("card " + num(W) + " x " + num(H) + " mm does not fit on " + paperName
                                 + " at 1:1 with " + num(kMarginMm) + " mm margins, portrait or landscape ("
                                 + path.string() + ")");

    replaceFile(path, [&](const std::filesystem::path& temporary) { drawPdf(layout, outline, temporary, path, options, pw, ph); });
}

void writePng(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options)
{
    const double s = options.pngPxPerMm > 0 ? options.pngPxPerMm : 6;
    const int wPx = std::max(1, static_cast<int>(std::lround(outline.widthMm * s)));
    const int hPx = std::max(1, static_cast<int>(std::lround(outline.heightMm * s)));
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, wPx, hPx));
    checkCairo(cairo_surface_status(surface.get()), path);
    Context cr(cairo_create(surface.get()));
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_scale(cr.get(), s, s);
    PageFrame at;
    at.W = outline.widthMm;
    at.H = outline.heightMm;
    if (options.shadeLayers) drawShading(cr.get(), outline, layout, at);
    drawLines(cr.get(), outline, at, 1.0 / s);
    drawLabels(cr.get(), layout, at, 3);
    cr.reset();
    cairo_surface_flush(surface.get());
    replaceFile(path, [&](const std::filesystem::path& temporary) {
        checkCairo(cairo_surface_write_to_png(surface.get(), temporary.c_str()), path);
    });
}

} // namespace origamic

namespace origamic {

void writeContactSheet(const std::vector<ContactSheetCard>& cards, const std::filesystem::path& path, int columns,
                       int thumbnailWidthPx)
{
    using namespace cairodetail;
    const int n = static_cast<int>(cards.size());
    columns = std::max(1, std::min(columns, std::max(1, n)));
    const int rows = std::max(1, (n + columns - 1) / columns);
    std::size_t captionLines = 0;
    double sheetW = 1, sheetH = 1;
    for (const ContactSheetCard& c : cards) {
        captionLines = std::max(captionLines, c.caption.size());
        sheetW = std::max(sheetW, c.outline->widthMm);
        sheetH = std::max(sheetH, c.outline->heightMm);
    }
    const double s = thumbnailWidthPx / sheetW;  // px per mm, one scale for every thumbnail
    const int pad = 12, line = 16;
    const int cellW = thumbnailWidthPx + 2 * pad;
    const int cellH = static_cast<int>(std::lround(sheetH * s)) + 2 * pad + line * static_cast<int>(captionLines);
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, cellW * columns, cellH * rows));
    checkCairo(cairo_surface_status(surface.get()), path);
    Context cr(cairo_create(surface.get()));
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    for (int i = 0; i < n; ++i) {
        const ContactSheetCard& c = cards[static_cast<std::size_t>(i)];
        const double x0 = (i % columns) * cellW + pad, y0 = (i / columns) * cellH + pad;
        cairo_save(cr.get());
        cairo_translate(cr.get(), x0, y0);
        cairo_scale(cr.get(), s, s);
        PageFrame at;
        at.W = c.outline->widthMm;
        at.H = c.outline->heightMm;
        drawShading(cr.get(), *c.outline, *c.layout, at);
        drawLines(cr.get(), *c.outline, at, 1.0 / s);
        cairo_restore(cr.get());
        cairo_select_font_face(cr.get(), kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
        double y = y0 + c.outline->heightMm * s + line;
        for (const std::string& text : c.caption) {
            fitText(cr.get(), text, x0, y, 12, thumbnailWidthPx);
            y += line;
        }
    }
    cr.reset();
    cairo_surface_flush(surface.get());
    replaceFile(path, [&](const std::filesystem::path& temporary) {
        checkCairo(cairo_surface_write_to_png(surface.get(), temporary.c_str()), path);
    });
}

} // namespace origamic
