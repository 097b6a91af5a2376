// SVG in millimetres with one Inkscape layer per line kind (Export.h).
#include "output/Export.h"
#include "output/ExportCommon.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace origamic {

namespace {

using namespace exportdetail;

std::string hex(const Rgb& c)
{
    auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return buf;
}

std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char ch : s) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += ch;
        }
    }
    return out;
}

} // namespace

void writeSvg(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options)
{
    const double W = outline.widthMm, H = outline.heightMm;
    auto sx = [&](double x) { return num(x + W / 2); };
    auto sy = [&](double v) { return num(H / 2 - v); };
    auto pt = [&](SheetPoint p) { return sx(p.x) + " " + sy(p.v); };

    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\""
      << " width=\"" << num(W) << "mm\" height=\"" << num(H) << "mm\" viewBox=\"0 0 " << num(W) << " " << num(H)
      << "\">\n";
    const std::string cutStyle = "fill:none;stroke:#000000;stroke-width:" + num(kLineWidthMm);
    const std::string mountainStyle = "fill:none;stroke:#d00000;stroke-width:" + num(kLineWidthMm)
        + ";stroke-dasharray:3 1 0.6 1";
    const std::string valleyStyle = "fill:none;stroke:#0050d0;stroke-width:" + num(kLineWidthMm) + ";stroke-dasharray:2 1";
    const std::string outlineStyle = "fill:none;stroke:#999999;stroke-width:" + num(kOutlineWidthMm);
    o << "<title>" << xmlEscape(options.texts.title) << "</title>\n"
      << "<style>\n"
      << ".cut{" << cutStyle << "}\n.mountain{" << mountainStyle << "}\n.valley{" << valleyStyle << "}\n"
      << ".outline{" << outlineStyle << "}\n"
      << ".label{font-family:'Noto Sans CJK SC','Noto Sans',sans-serif;font-size:3px;fill:#606060}\n"
      << "</style>\n";

    auto pathData = [&](const std::vector<CubicSegment>& segments, bool closed) {
        std::string d = "M " + pt(segments.front().p0);
        for (const CubicSegment& s : segments) {
            // Straight pieces as L: plotter software then cuts them as lines, not as flattened curves.
            if (isStraight(s)) d += " L " + pt(s.p1);
            else d += " C " + pt(s.c0) + " " + pt(s.c1) + " " + pt(s.p1);
        }
        if (closed) d += " Z";
        return d;
    };

    // Shading first so every line is drawn over it: each patch one path, bounded by the very curves
    // the cuts are drawn with, holes by the even-odd rule.
    o << "<g inkscape:groupmode=\"layer\" inkscape:label=\"Shading\" id=\"shading\">\n";
    if (options.shadeLayers) {
        const auto shades = patchShades(layout);
        for (const PatchRegion& region : outline.regions) {
            const auto i = static_cast<std::size_t>(region.patch);
            if (i >= shades.size() || !shades[i] || region.loops.empty()) continue;
            std::string d;
            for (const auto& loop : region.loops) {
                // The closepath draws a last straight piece itself.
                const bool lastStraight = loop.size() > 1 && isStraight(loop.back());
                const std::vector<CubicSegment> drawn(loop.begin(), loop.end() - (lastStraight ? 1 : 0));
                d += (d.empty() ? "" : " ") + pathData(drawn, true);
            }
            o << "<path class=\"shade\" id=\"patch-" << i << "\" fill=\"" << hex(*shades[i])
              << "\" fill-rule=\"evenodd\" stroke=\"none\" d=\"" << d << "\"/>\n";
        }
    }
    o << "</g>\n";

    o << "<g inkscape:groupmode=\"layer\" inkscape:label=\"Cut\" id=\"cut\">\n";
    for (const CutPath& c : outline.cuts) {
        if (c.segments.empty()) continue;
        o << "<path class=\"cut\" fill=\"none\" stroke=\"#000000\" stroke-width=\"" << num(kLineWidthMm) << "\" d=\""
          << pathData(c.segments, c.closed) << "\"/>\n";
    }
    o << "</g>\n";

    auto folds = [&](FoldKind kind, const char* id, const char* label, const char* colour, const char* dash) {
        o << "<g inkscape:groupmode=\"layer\" inkscape:label=\"" << label << "\" id=\"" << id << "\">\n";
        for (const FoldLine& f : outline.folds) {
            if (f.kind != kind) continue;
            o << "<line class=\"" << id << "\" x1=\"" << sx(f.a.x) << "\" y1=\"" << sy(f.a.v) << "\" x2=\"" << sx(f.b.x)
              << "\" y2=\"" << sy(f.b.v) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
              << num(kLineWidthMm) << "\" stroke-dasharray=\"" << dash << "\"/>\n";
        }
        o << "</g>\n";
    };
    folds(FoldKind::Mountain, "mountain", "Mountain", "#d00000", "3 1 0.6 1");
    folds(FoldKind::Valley, "valley", "Valley", "#0050d0", "2 1");

    o << "<g inkscape:groupmode=\"layer\" inkscape:label=\"Outline\" id=\"outline\">\n"
      << "<rect class=\"outline\" x=\"0\" y=\"0\" width=\"" << num(W) << "\" height=\"" << num(H)
      << "\" fill=\"none\" stroke=\"#999999\" stroke-width=\"" << num(kOutlineWidthMm) << "\"/>\n</g>\n";

    o << "<g inkscape:groupmode=\"layer\" inkscape:label=\"Labels\" id=\"labels\">\n";
    for (const LayerLabel& l : layerLabels(layout))
        o << "<text class=\"label\" x=\"" << sx(l.at.x) << "\" y=\"" << sy(l.at.v)
          << "\" font-family=\"Noto Sans CJK SC, Noto Sans, sans-serif\" font-size=\"3\" fill=\"#606060\""
          << " text-anchor=\"middle\" dominant-baseline=\"central\">" << l.layer << "</text>\n";
    o << "</g>\n</svg>\n";

    const std::string text = o.str();
    replaceFile(path, [&](const std::filesystem::path& temporary) {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) throw std::runtime_error(cannotWrite(path, std::strerror(errno)));
        file.write(text.data(), static_cast<std::streamsize>(text.size()));
        file.close();
        if (!file) throw std::runtime_error(cannotWrite(path, "write failed"));
    });
}

} // namespace origamic
