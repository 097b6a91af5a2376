// The PDF's second page: the card popped up at 90° and half open, drawn from core/popup's poses
// (panels projected obliquely, painted back to front), the numbered steps, the size and the paper.
#include "output/CairoDrawing.h"
#include "popup/Popup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace origamic::cairodetail {

namespace {

using namespace exportdetail;

constexpr double kHalfOpenDeg = 45;
constexpr double kFlattenMm = 0.2;      // chord error of the curves drawn in the pictures
constexpr double kSideView = 0.55;      // sideways part of the view direction: panels seen at a slant
constexpr double kEpsMm = 1e-6;
constexpr Rgb kPaper{0.97, 0.955, 0.92};  // backdrop and ground: the bare card stock
constexpr Rgb kEdge{0.25, 0.25, 0.25};

struct Point2 {
    double x = 0, y = 0;
};

/// One patch of the pose as drawn: its loops on the page plane, and where it sits in the linkage.
struct DrawnPatch {
    int patch = 0;
    bool vertical = true;
    double offset = 0;          ///< d (vertical) or h (horizontal), as the pose places it.
    double across0 = 0, across1 = 0;  ///< Vertical: heights h' = v + d; horizontal: distances d' = h − v.
    std::vector<std::vector<Point2>> loops;
    Rgb fill;
};

/// Whether `b` must be painted after `a` (it hides part of `a` from a viewer inside the card's wedge,
/// above and in front). Parallel panels: the nearer (larger d) or higher (larger h) one. A vertical
/// panel and a horizontal one: the panel after when the horizontal lies below it and reaches behind
/// it, the horizontal after when it lies above and reaches in front; between, the side it lies on.
bool paintsOver(const DrawnPatch& a, const DrawnPatch& b)
{
    if (a.vertical == b.vertical) return b.offset > a.offset + kEpsMm;
    if (b.vertical) {
        const DrawnPatch& v = b;
        const DrawnPatch& h = a;
        if (h.offset >= v.across1 - kEpsMm) return false;
        if (h.offset <= v.across0 + kEpsMm) return h.across0 < v.offset - kEpsMm;
        return h.across1 <= v.offset + kEpsMm;
    }
    const DrawnPatch& v = a;
    const DrawnPatch& h = b;
    if (h.offset <= v.across0 + kEpsMm) return false;
    return h.across1 > v.offset + kEpsMm;
}

/// Painter's order: a topological order of paintsOver; on a cycle (a linkage that had to be solved)
/// the patch painted over by the fewest of the rest goes next.
std::vector<std::size_t> paintingOrder(const std::vector<DrawnPatch>& patches)
{
    const std::size_t n = patches.size();
    std::vector<std::vector<bool>> after(n, std::vector<bool>(n, false));  // after[i][j]: j over i
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) after[i][j] = i != j && paintsOver(patches[i], patches[j]);
    std::vector<bool> done(n, false);
    std::vector<std::size_t> order;
    while (order.size() < n) {
        std::size_t best = n;
        int bestBlockers = std::numeric_limits<int>::max();
        for (std::size_t j = 0; j < n; ++j) {
            if (done[j]) continue;
            int blockers = 0;
            for (std::size_t i = 0; i < n; ++i) blockers += !done[i] && after[i][j];
            if (blockers < bestBlockers) best = j, bestBlockers = blockers;
        }
        done[best] = true;
        order.push_back(best);
    }
    return order;
}

/// A card point turned so that the ground lies on the table (y up, z towards the viewer): the pose
/// holds the backdrop upright, so the whole card turns about the central fold by 90° − θ.
Vec3 onTable(const Vec3& p, double openingDeg)
{
    const double phi = (90 - openingDeg) * std::numbers::pi / 180;
    return {p.x, p.y * std::cos(phi) - p.z * std::sin(phi), p.y * std::sin(phi) + p.z * std::cos(phi)};
}

/// The card at one opening, projected orthographically along a direction inside the wedge between
/// backdrop and ground (so both printed sides face the viewer), in page-plane units before fitting.
std::vector<DrawnPatch> projectedPose(const SheetLayout& layout, const CardOutline& outline, double openingDeg)
{
    const CardPose pose = poseAt(layout, openingDeg);
    const FoldPlacement place = placeFromFolds(layout);
    const auto shades = patchShades(layout);
    const double half = openingDeg / 2 * std::numbers::pi / 180;
    const Vec3 toViewer = normalized({kSideView, std::sin(half), std::cos(half)});
    const Vec3 right = normalized(cross({0, 1, 0}, toViewer));
    const Vec3 up = cross(toViewer, right);

    std::vector<DrawnPatch> out;
    for (const PatchRegion& region : outline.regions) {
        const auto id = static_cast<std::size_t>(region.patch);
        if (id >= layout.patches.size() || id >= pose.patches.size() || region.loops.empty()) continue;
        const Patch& patch = layout.patches[id];
        DrawnPatch d;
        d.patch = region.patch;
        d.vertical = patch.vertical();
        d.offset = id < place.offsetMm.size() ? place.offsetMm[id] : 0;
        d.fill = id < shades.size() && shades[id] ? *shades[id] : kPaper;
        double vMin = std::numeric_limits<double>::max(), vMax = -vMin;
        for (const auto& loop : region.loops) {
            std::vector<SheetPoint> sheet{loop.front().p0};
            for (const CubicSegment& s : loop) flatten(s, kFlattenMm, sheet);
            std::vector<Point2> drawn;
            drawn.reserve(sheet.size());
            for (const SheetPoint& p : sheet) {
                vMin = std::min(vMin, p.v);
                vMax = std::max(vMax, p.v);
                const Vec3 q = onTable(pose.patches[id].map(p.x, p.v), openingDeg);
                drawn.push_back({dot(q, right), -dot(q, up)});  // page y grows downwards
            }
            d.loops.push_back(std::move(drawn));
        }
        if (d.vertical) d.across0 = vMin + d.offset, d.across1 = vMax + d.offset;
        else d.across0 = d.offset - vMax, d.across1 = d.offset - vMin;
        out.push_back(std::move(d));
    }
    return out;
}

/// The card at `openingDeg`, fitted into the box (x, y, w, h) mm and centred; false when nothing to draw.
bool drawPose(cairo_t* cr, const SheetLayout& layout, const CardOutline& outline, double openingDeg, double x,
              double y, double w, double h)
{
    const std::vector<DrawnPatch> patches = projectedPose(layout, outline, openingDeg);
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const DrawnPatch& p : patches)
        for (const auto& loop : p.loops)
            for (const Point2& q : loop) {
                x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
                y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
            }
    if (patches.empty() || x1 <= x0 || y1 <= y0) return false;
    const double scale = std::min(w / (x1 - x0), h / (y1 - y0));
    const double ox = x + (w - (x1 - x0) * scale) / 2 - x0 * scale;
    const double oy = y + (h - (y1 - y0) * scale) / 2 - y0 * scale;

    cairo_save(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);  // holes where layers were cut out of the sheet
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, 0.15);
    for (const std::size_t i : paintingOrder(patches)) {
        const DrawnPatch& p = patches[i];
        for (const auto& loop : p.loops) {
            cairo_move_to(cr, ox + loop.front().x * scale, oy + loop.front().y * scale);
            for (const Point2& q : loop) cairo_line_to(cr, ox + q.x * scale, oy + q.y * scale);
            cairo_close_path(cr);
        }
        // Horizontal patches face the light from above; the upright ones are a shade darker.
        const double lit = p.vertical ? 0.9 : 1.0;
        cairo_set_source_rgb(cr, p.fill.r * lit, p.fill.g * lit, p.fill.b * lit);
        cairo_fill_preserve(cr);
        setColour(cr, kEdge);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
    return true;
}

/// Byte length of the UTF-8 sequence starting with `lead`.
std::size_t utf8Length(unsigned char lead)
{
    if (lead >= 0xf0) return 4;
    if (lead >= 0xe0) return 3;
    if (lead >= 0xc0) return 2;
    return 1;
}

/// Pieces a line may break after: words with their trailing spaces, and single CJK characters
/// (which break anywhere) with any closing punctuation that follows them.
std::vector<std::string> breakUnits(const std::string& text)
{
    std::vector<std::string> units;
    std::string word;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = std::min(utf8Length(static_cast<unsigned char>(text[i])), text.size() - i);
        const std::string ch = text.substr(i, n);
        i += n;
        // Three-byte sequences from U+2E80 up are CJK (and CJK punctuation such as ，。：).
        const bool cjk = n == 3 && static_cast<unsigned char>(ch[0]) >= 0xe2
                         && !(static_cast<unsigned char>(ch[0]) == 0xe2 && static_cast<unsigned char>(ch[1]) < 0xba);
        const bool closing = ch == "，" || ch == "。" || ch == "、" || ch == "；" || ch == "：" || ch == "）"
                             || ch == "！" || ch == "？" || ch == "」";
        if (closing && !word.empty()) {
            word += ch;
            continue;
        }
        if (closing && !units.empty()) {
            units.back() += ch;
            continue;
        }
        if (cjk) {
            if (!word.empty()) units.push_back(word);
            units.push_back(ch);
            word.clear();
            continue;
        }
        word += ch;
        if (ch == " ") {
            units.push_back(word);
            word.clear();
        }
    }
    if (!word.empty()) units.push_back(word);
    return units;
}

/// `text` broken into lines at most `maxWidth` wide at the current font size.
std::vector<std::string> wrapped(cairo_t* cr, const std::string& text, double maxWidth)
{
    std::vector<std::string> lines;
    std::string line;
    for (const std::string& unit : breakUnits(text)) {
        if (!line.empty() && textWidth(cr, line + unit) > maxWidth && textWidth(cr, line) > 0) {
            while (!line.empty() && line.back() == ' ') line.pop_back();
            lines.push_back(line);
            line.clear();
        }
        line += unit;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (!line.empty()) lines.push_back(line);
    return lines;
}

/// "%1", "%2", … in `pattern` replaced by `args`.
std::string filledIn(std::string pattern, const std::vector<std::string>& args)
{
    for (std::size_t k = args.size(); k-- > 0;) {
        const std::string mark = "%" + std::to_string(k + 1);
        for (std::size_t at = pattern.find(mark); at != std::string::npos; at = pattern.find(mark, at + args[k].size()))
            pattern.replace(at, mark.size(), args[k]);
    }
    return pattern;
}

/// A length for the card maker: mm to a tenth, or inches to a hundredth on Letter paper.
std::string lengthText(double mm, bool inches)
{
    if (inches) return num(std::round(mm / 25.4 * 100) / 100) + " in";
    return num(std::round(mm * 10) / 10) + " mm";
}

/// The line sample that goes with a step (cut, valley, mountain), if any.
struct StepSample {
    Rgb colour;
    const std::vector<double>* dash = nullptr;
};
std::optional<StepSample> sampleOfStep(std::size_t step)
{
    static const std::vector<double> solid;
    switch (step) {
    case 0: return StepSample{kCutColour, &solid};
    case 2: return StepSample{kValleyColour, &kValleyDash};
    case 3: return StepSample{kMountainColour, &kMountainDash};
    default: return std::nullopt;
    }
}

/// The step list, the size and the paper lines at font `size`, from baseline y; returns the y below
/// them. Measures only (nothing drawn) when `draw` is false.
double drawSteps(cairo_t* cr, const PrintTexts& t, const std::string& sizeLine, double x, double y, double width,
                 double size, bool draw)
{
    cairo_set_font_size(cr, size);
    const double lineStep = size * 1.45, numberWidth = size * 2, sampleWidth = size * 3;
    const double textX = x + numberWidth + sampleWidth + size * 0.8;
    for (std::size_t k = 0; k < t.steps.size(); ++k) {
        const auto lines = wrapped(cr, t.steps[k], x + width - textX);
        if (draw) {
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_move_to(cr, x, y);
            cairo_show_text(cr, (std::to_string(k + 1) + ".").c_str());
            if (const auto sample = sampleOfStep(k)) {
                setColour(cr, sample->colour);
                setDash(cr, *sample->dash);
                cairo_set_line_width(cr, kLineWidthMm * 2);
                cairo_move_to(cr, x + numberWidth, y - size * 0.35);
                cairo_line_to(cr, x + numberWidth + sampleWidth, y - size * 0.35);
                cairo_stroke(cr);
                cairo_set_dash(cr, nullptr, 0, 0);
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            for (std::size_t i = 0; i < lines.size(); ++i) {
                cairo_move_to(cr, textX, y + static_cast<double>(i) * lineStep);
                cairo_show_text(cr, lines[i].c_str());
            }
        }
        y += static_cast<double>(std::max<std::size_t>(lines.size(), 1)) * lineStep + size * 0.5;
    }
    y += size * 0.8;
    for (const std::string* paragraph : {&sizeLine, &t.paperAdvice}) {
        const auto lines = wrapped(cr, *paragraph, width);
        for (std::size_t i = 0; i < lines.size() && draw; ++i) {
            cairo_move_to(cr, x, y + static_cast<double>(i) * lineStep);
            cairo_show_text(cr, lines[i].c_str());
        }
        y += static_cast<double>(lines.size()) * lineStep;
    }
    return y;
}

/// A caption centred under a picture, shrunk to its width.
void drawCaption(cairo_t* cr, const std::string& text, double centreX, double y, double size, double maxWidth)
{
    cairo_set_font_size(cr, size);
    double w = textWidth(cr, text);
    if (w > maxWidth && w > 0) {
        cairo_set_font_size(cr, size * maxWidth / w);
        w = maxWidth;
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, centreX - w / 2, y);
    cairo_show_text(cr, text.c_str());
}

} // namespace

void drawAssemblyPage(cairo_t* cr, const SheetLayout& layout, const CardOutline& outline, double pageW,
                      double pageH, const ExportOptions& options)
{
    const PrintTexts& t = options.texts;
    const double width = pageW - 2 * kMarginMm;
    cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const double titleSize = pageW < 160 ? 4.5 : 5.5;
    cairo_set_font_size(cr, titleSize);
    const double tw = textWidth(cr, t.assemblyTitle);
    if (tw > width) cairo_set_font_size(cr, titleSize * width / tw);
    cairo_move_to(cr, kMarginMm, kMarginMm + titleSize);
    cairo_show_text(cr, t.assemblyTitle.c_str());
    cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    // Two pictures side by side under the title, as tall as the text below leaves room for.
    const double gap = 8, captionSize = pageW < 160 ? 3 : 3.5;
    const double pictureW = (width - gap) / 2;
    const double pictureTop = kMarginMm + titleSize + 6;
    const double pictureH = std::min(pictureW * 0.85, (pageH - 2 * kMarginMm) * 0.42);
    const double angles[] = {90, kHalfOpenDeg};
    const std::string* captions[] = {&t.openedCaption, &t.halfOpenCaption};
    for (int k = 0; k < 2; ++k) {
        const double px = kMarginMm + k * (pictureW + gap);
        drawPose(cr, layout, outline, angles[k], px, pictureTop, pictureW, pictureH);
        drawCaption(cr, *captions[k], px + pictureW / 2, pictureTop + pictureH + captionSize + 2, captionSize,
                    pictureW);
    }

    // The steps in the largest type (up to 3.5 mm) that fits above the bottom margin.
    const bool inches = options.paper == PaperSize::Letter;
    const std::string sizeLine = filledIn(t.cardSize, {lengthText(outline.widthMm, inches),
                                                       lengthText(outline.heightMm, inches),
                                                       lengthText(outline.heightMm / 2, inches)});
    const double stepsTop = pictureTop + pictureH + captionSize + 12;
    double size = pageW < 160 ? 3 : 3.5;
    while (size > 1.5 && drawSteps(cr, t, sizeLine, kMarginMm, stepsTop, width, size, false) > pageH - kMarginMm)
        size *= 0.92;
    drawSteps(cr, t, sizeLine, kMarginMm, stepsTop, width, size, true);
}

} // namespace origamic::cairodetail

namespace origamic {

std::vector<std::uint32_t> renderPose(const SheetLayout& layout, const CardOutline& outline, double openingDeg,
                                      int widthPx, int heightPx)
{
    if (widthPx <= 0 || heightPx <= 0 || widthPx > 8192 || heightPx > 8192) return {};
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, widthPx, heightPx);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    // drawPose works in mm; one unit a pixel here, with a pixel's margin.
    const bool drawn = cairodetail::drawPose(cr, layout, outline, openingDeg, 1, 1, widthPx - 2, heightPx - 2);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    std::vector<std::uint32_t> pixels;
    if (drawn) {
        pixels.resize(static_cast<std::size_t>(widthPx) * static_cast<std::size_t>(heightPx));
        const unsigned char* data = cairo_image_surface_get_data(surface);
        const int stride = cairo_image_surface_get_stride(surface);
        for (int y = 0; y < heightPx; ++y) {
            const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
            for (int x = 0; x < widthPx; ++x)
                pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(widthPx) + static_cast<std::size_t>(x)] = row[x] & 0xFFFFFFu;
        }
    }
    cairo_surface_destroy(surface);
    return pixels;
}

} // namespace origamic
