// The writers: SVG read back textually (and judged by the independent checker), PDF rasterized by
// poppler, DXF read back by dime, PNG size, and the JSON report against docs/report-format.md.
#include "HandLayouts.h"
#include "RunProcess.h"
#include "SvgChecker.h"
#include "output/Export.h"
#include "output/ExportCommon.h"
#include "stability/Stability.h"

#include <dime/Input.h>
#include <dime/Model.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

using namespace origamic;
using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

fs::path outDir()
{
    const fs::path d = fs::temp_directory_path() / "origamic_test_output";
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p)
{
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string attr(const std::string& element, const std::string& name)
{
    std::smatch m;
    const std::regex re("\\s" + name + "=\"([^\"]*)\"");
    return std::regex_search(element, m, re) ? m[1].str() : std::string();
}

std::vector<std::string> elements(const std::string& xml, const std::string& tag)
{
    std::vector<std::string> out;
    const std::regex re("<" + tag + "\\s[^>]*>");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back(it->str());
    return out;
}

StabilityReport handStability()
{
    StabilityReport s;
    LayerStability l;
    l.layer = 1;
    l.paperRule = PaperRule::GroundAndBackdrop;
    l.paperStable = true;
    l.rigid = true;
    l.reason = "stands on the ground and is held by the backdrop";
    s.layers.push_back(l);
    s.linkage.freePatches = 2;
    s.linkage.constraintRows = 6;
    s.linkage.rank = 6;
    s.linkage.degreesOfFreedom = 0;
    s.paperStable = true;
    s.rigid = true;
    return s;
}

/// The box card with a round bump on its right side: straight cuts on the left, curves on the right.
SheetLayout bumpCard()
{
    CardSpec card{100, 100, 4};
    LayoutBuilder b(card);
    const int a = b.layer(10, -20, 20, 0, 30);
    for (int r = 0; r < card.viewHeightPx(); ++r) {
        const double y = card.pixelToCard(0, r).y, dy = y - 15;
        if (std::abs(dy) < 10) b.paint(a, 20 - 1, 20 + std::sqrt(100 - dy * dy), y - 0.1, y + 0.1);
    }
    b.connect(a, 0, 30, -20, 20);
    return b.build();
}

/// The PDF of a card with nothing on it but the border, legend and scale bar.
fs::path blankCardPdf(const CardSpec& card, PaperSize paper, const std::string& name)
{
    LayoutBuilder b(card);
    const SheetLayout l = b.build();
    const fs::path path = outDir() / name;
    ExportOptions opt;
    opt.paper = paper;
    writePdf(l, outlineOf(l), path, opt);
    return path;
}

/// Writes the SVG of `l` into the test folder and reads it back.
std::string svgText(const SheetLayout& l, const CardOutline& o, const std::string& name)
{
    const fs::path path = outDir() / name;
    writeSvg(l, o, path);
    return slurp(path);
}

} // namespace

TEST(Svg, BoxCardHasLayersUnitsAndExactFolds)
{
    const SheetLayout l = boxCard();
    const std::string svg = svgText(l, outlineOf(l), "box.svg");
    const auto roots = elements(svg, "svg");
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_EQ(attr(roots[0], "width"), "100mm");
    EXPECT_EQ(attr(roots[0], "height"), "100mm");
    EXPECT_EQ(attr(roots[0], "viewBox"), "0 0 100 100");
    EXPECT_EQ(attr(roots[0], "xmlns"), "http://www.w3.org/2000/svg");
    EXPECT_EQ(attr(roots[0], "xmlns:inkscape"), "http://www.inkscape.org/namespaces/inkscape");

    // Layers in order, each an Inkscape layer.
    std::vector<std::string> ids;
    for (const std::string& g : elements(svg, "g")) {
        EXPECT_EQ(attr(g, "inkscape:groupmode"), "layer");
        ids.push_back(attr(g, "id"));
    }
    EXPECT_EQ(ids, (std::vector<std::string>{"shading", "cut", "mountain", "valley", "outline", "labels"}));
    EXPECT_NE(svg.find("inkscape:label=\"Cut\""), std::string::npos);
    EXPECT_NE(svg.find("<style>"), std::string::npos);
    EXPECT_NE(svg.find(".mountain{"), std::string::npos);

    int mountains = 0, valleys = 0;
    for (const std::string& line : elements(svg, "line")) {
        const std::string cls = attr(line, "class");
        ASSERT_TRUE(cls == "mountain" || cls == "valley") << line;
        (cls == "mountain" ? mountains : valleys)++;
        EXPECT_EQ(attr(line, "y1"), attr(line, "y2"));
        const double y = std::stod(attr(line, "y1"));
        bool matches = false;
        for (const Fold& f : l.folds)
            matches = matches || ((f.kind == FoldKind::Mountain) == (cls == "mountain") && std::abs(50 - f.vMm - y) < 1e-9);
        EXPECT_TRUE(matches) << line;
        EXPECT_FALSE(attr(line, "stroke").empty());  // styled without CSS too
        EXPECT_FALSE(attr(line, "stroke-dasharray").empty());
    }
    EXPECT_EQ(mountains, 1);  // top of the box
    EXPECT_EQ(valleys, 4);    // ground, backdrop, two central pieces

    const auto paths = elements(svg, "path");
    int cuts = 0;
    for (const std::string& p : paths) {
        if (attr(p, "class") != "cut") continue;
        ++cuts;
        const std::string d = attr(p, "d");
        EXPECT_TRUE(std::regex_match(d, std::regex("[MLCZ0-9. -]+"))) << d;
        EXPECT_FALSE(std::regex_search(d, std::regex("\\.\\d{5}"))) << d;
        EXPECT_EQ(attr(p, "stroke"), "#000000");
        EXPECT_EQ(attr(p, "fill"), "none");
        // The box sides sit at svg x = 30 and 70.
        EXPECT_TRUE(std::regex_search(d, std::regex("^M (30|70) "))) << d;
    }
    EXPECT_GE(cuts, 2);
    const auto rects = elements(svg, "rect");
    ASSERT_EQ(rects.size(), 1u);
    EXPECT_EQ(attr(rects[0], "class"), "outline");
    EXPECT_EQ(attr(rects[0], "width"), "100");
}

TEST(Svg, ShadingIsOneClosedOutlinePerPatch)
{
    const SheetLayout l = supportedStaircaseCard();
    const CardOutline o = outlineOf(l);
    const std::string svg = svgText(l, o, "staircase-shading.svg");
    std::map<std::string, std::string> shades;  // id → d
    for (const std::string& p : elements(svg, "path")) {
        if (attr(p, "class") != "shade") continue;
        EXPECT_EQ(attr(p, "fill-rule"), "evenodd") << p;
        EXPECT_EQ(attr(p, "stroke"), "none") << p;
        EXPECT_TRUE(shades.emplace(attr(p, "id"), attr(p, "d")).second) << "two paths for " << attr(p, "id");
    }
    std::size_t shaded = 0;
    for (const PatchRegion& r : o.regions) {
        if (r.patch < 2) continue;  // the backdrop and the ground are the bare paper
        ++shaded;
        const auto it = shades.find("patch-" + std::to_string(r.patch));
        ASSERT_NE(it, shades.end()) << r.patch;
        const std::string& d = it->second;
        EXPECT_TRUE(std::regex_match(d, std::regex("[MLCZ0-9. -]+"))) << d;
        // One subpath per loop, each closed: no scanline boxes.
        const auto count = [&](char ch) { return static_cast<std::size_t>(std::count(d.begin(), d.end(), ch)); };
        EXPECT_EQ(count('M'), r.loops.size()) << d;
        EXPECT_EQ(count('Z'), r.loops.size()) << d;
    }
    EXPECT_EQ(shades.size(), shaded);
    EXPECT_GE(shaded, 3u);
}

TEST(Svg, UnwritablePathThrowsNamingIt)
{
    const SheetLayout l = boxCard();
    const fs::path bad = outDir() / "no-such-dir" / "x.svg";
    try {
        writeSvg(l, outlineOf(l), bad);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write " + bad.string() + ": "), std::string::npos) << e.what();
    }
}

namespace {

/// The names in `dir`, sorted: what a user sees there after an export.
std::vector<std::string> namesIn(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// A folder of its own for one test, empty.
fs::path emptyFolder(const std::string& name)
{
    const fs::path dir = outDir() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST(Export, AFailedWriteLeavesTheOldFileWhole)
{
    const fs::path dir = emptyFolder("replace-failed");
    const fs::path card = dir / "card.svg";
    std::ofstream(card) << "the card the user printed last week";
    try {
        exportdetail::replaceFile(card, [](const fs::path& temporary) {
            std::ofstream(temporary) << "half a card";  // the disk fills up here
            throw std::runtime_error("cannot write: No space left on device");
        });
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(card), "the card the user printed last week");
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"card.svg"});  // no temporary left behind
}

TEST(Export, AFolderClosedToNewFilesStillTakesTheExistingFileInPlace)
{
    const fs::path dir = emptyFolder("replace-closed");
    const fs::path card = dir / "card.svg";
    std::ofstream(card) << "last week's card";
    // The folder refuses the temporary (as a folder the user may not add to does); the card itself is writable.
    exportdetail::replaceFile(card, [&](const fs::path& p) {
        if (p != card) throw std::runtime_error("cannot write " + p.string() + ": Permission denied");
        std::ofstream(p) << "this week's card";
    });
    EXPECT_EQ(slurp(card), "this week's card");
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{"card.svg"});
    // Without a file there, the refusal stands.
    EXPECT_THROW(exportdetail::replaceFile(dir / "new.svg", [&](const fs::path& p) {
                     throw std::runtime_error("cannot write " + p.string() + ": Permission denied");
                 }),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(dir / "new.svg"));
}

TEST(Export, EveryWriterReplacesAnExistingFileKeepingItsModeAndLinks)
{
    const fs::path dir = emptyFolder("replace-ok");
    const SheetLayout l = boxCard();
    const CardOutline outline = outlineOf(l);
    const std::vector<std::pair<std::string, std::function<void(const fs::path&)>>> writers{
        {"card.svg", [&](const fs::path& p) { writeSvg(l, outline, p); }},
        {"card.pdf", [&](const fs::path& p) { writePdf(l, outline, p); }},
        {"card.dxf", [&](const fs::path& p) { writeDxf(outline, p); }},
        {"card.png", [&](const fs::path& p) { writePng(l, outline, p); }},
        {"card.json", [&](const fs::path& p) { writeReport(l, handStability(), {}, p); }},
    };
    for (const auto& [name, write] : writers) {
        std::ofstream(dir / name) << "old";
        fs::permissions(dir / name, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
        write(dir / name);
        EXPECT_GT(fs::file_size(dir / name), 3u) << name;
        EXPECT_EQ(fs::status(dir / name).permissions() & fs::perms::all,
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read)
            << name;
    }
    // A link to the card in another folder stays a link, and the card it names is the new one.
    const fs::path elsewhere = outDir() / "replace-ok-target.svg";
    std::ofstream(elsewhere) << "old";
    fs::create_symlink(elsewhere, dir / "linked.svg");
    writeSvg(l, outline, dir / "linked.svg");
    EXPECT_TRUE(fs::is_symlink(dir / "linked.svg"));
    EXPECT_NE(slurp(elsewhere).find("<svg"), std::string::npos);
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"card.dxf", "card.json", "card.pdf", "card.png", "card.svg", "linked.svg"}));
    fs::remove(elsewhere);
}

TEST(Svg, SupportedStaircaseRendersWithRsvg)
{
    const SheetLayout l = supportedStaircaseCard();
    const fs::path svg = outDir() / "supported-staircase.svg", png = outDir() / "supported-staircase-rsvg.png";
    writeSvg(l, outlineOf(l), svg);
    const ProcessResult r = runCommand("command -v rsvg-convert >/dev/null || exit 77; rsvg-convert -d 150 -p 150 -o "
                                       + quoted(png.string()) + " " + quoted(svg.string()));
    if (r.exitCode == 77) GTEST_SKIP() << "rsvg-convert not installed";
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(png));
}

TEST(Pdf, BoxCardIsAPdfThatPopplerRenders)
{
    const SheetLayout l = supportedStaircaseCard();
    const fs::path path = outDir() / "staircase.pdf";
    ExportOptions opt;
    opt.texts.title = "支撑楼梯 — supported staircase";
    opt.texts.cut = "剪切";
    writePdf(l, outlineOf(l), path, opt);
    EXPECT_EQ(slurp(path).substr(0, 5), "%PDF-");
    const fs::path prefix = outDir() / "staircase-pdf";
    const ProcessResult r = runCommand("pdftoppm -png -r 50 -singlefile " + quoted(path.string()) + " "
                                       + quoted(prefix.string()));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(prefix.string() + ".png"));
    // A4 portrait at 50 dpi: 210 mm → 413 px wide.
    const ProcessResult info = runCommand("pdfinfo " + quoted(path.string()));
    EXPECT_NE(info.output.find("595.276 x 841.89"), std::string::npos) << info.output;
}

TEST(Pdf, LetterLandscapeWhenOnlyThatFits)
{
    const ProcessResult info = runCommand("pdfinfo " + quoted(blankCardPdf({250, 150, 1}, PaperSize::Letter, "wide.pdf").string()));
    EXPECT_NE(info.output.find("792 x 612"), std::string::npos) << info.output;
}

TEST(Pdf, PostcardOnA5Portrait)
{
    // 100 x 148 mm with 10 mm margins fits A5 (148 x 210 mm) upright: 419.528 x 595.276 pt.
    const fs::path path = blankCardPdf({100, 148, 1}, PaperSize::A5, "postcard.pdf");
    const ProcessResult info = runCommand("pdfinfo " + quoted(path.string()));
    EXPECT_NE(info.output.find("419.528 x 595.276"), std::string::npos) << info.output;
    // Nothing is printed in the 10 mm margins: the legend and its 50 mm scale bar stay on the page
    // (on A5 the bar goes on a row of its own). 1 px = 0.254 mm at 100 dpi.
    const fs::path prefix = outDir() / "postcard-pdf";
    ASSERT_EQ(runCommand("pdftoppm -r 100 -gray -singlefile " + quoted(path.string()) + " " + quoted(prefix.string())).exitCode, 0);
    const std::string pgm = slurp(prefix.string() + ".pgm");
    int w = 0, h = 0, maxValue = 0, used = 0;
    ASSERT_EQ(std::sscanf(pgm.c_str(), "P5 %d %d %d%n", &w, &h, &maxValue, &used), 3);
    const std::size_t start = static_cast<std::size_t>(used) + 1;
    ASSERT_EQ(pgm.size(), start + static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    const int margin = static_cast<int>(9.5 / 0.254);
    int inkInMargins = 0, ink = 0;
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const bool dark = static_cast<unsigned char>(pgm[start + static_cast<std::size_t>(r * w + c)]) < 200;
            ink += dark;
            inkInMargins += dark && (c < margin || c >= w - margin || r < margin || r >= h - margin);
        }
    EXPECT_GT(ink, 1000);
    EXPECT_EQ(inkInMargins, 0);
    EXPECT_STREQ(paperSheet(PaperSize::A5).name, "A5 (148 x 210 mm)");
    EXPECT_EQ(paperSizeNamed("A5"), PaperSize::A5);  // the studio's setting
    EXPECT_EQ(paperSizeNamed("letter"), PaperSize::Letter);  // the CLI's --paper
    EXPECT_EQ(paperSizeNamed("Letter"), PaperSize::Letter);
    EXPECT_EQ(paperSizeNamed("a4"), PaperSize::A4);
    EXPECT_EQ(paperSizeNamed("a3"), std::nullopt);
    EXPECT_EQ(paperSheet(PaperSize::Letter).widthMm, 215.9);
}

/// The PDF's text on page `page` (pdftotext), with every run of white space made one space.
std::string pdfPageText(const fs::path& pdf, int page)
{
    const std::string p = std::to_string(page);
    const ProcessResult r = runCommand("pdftotext -f " + p + " -l " + p + " " + quoted(pdf.string()) + " -");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return std::regex_replace(r.output, std::regex("\\s+"), " ");
}

/// Page `page` of `pdf` rendered in colour at `dpi` (pdftoppm), as RGB bytes row by row.
struct Rendered {
    int w = 0, h = 0;
    std::string rgb;
    const unsigned char* at(int c, int r) const
    {
        return reinterpret_cast<const unsigned char*>(rgb.data()) + 3 * (static_cast<std::size_t>(r) * w + c);
    }
};
Rendered renderPage(const fs::path& pdf, int page, int dpi, const std::string& name)
{
    const fs::path prefix = outDir() / name;
    const std::string p = std::to_string(page);
    const ProcessResult r = runCommand("pdftoppm -f " + p + " -l " + p + " -r " + std::to_string(dpi)
                                       + " -singlefile " + quoted(pdf.string()) + " " + quoted(prefix.string()));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const std::string ppm = slurp(prefix.string() + ".ppm");
    Rendered out;
    int maxValue = 0, used = 0;
    if (std::sscanf(ppm.c_str(), "P6 %d %d %d%n", &out.w, &out.h, &maxValue, &used) != 3) return {};
    out.rgb = ppm.substr(static_cast<std::size_t>(used) + 1);
    if (out.rgb.size() != 3 * static_cast<std::size_t>(out.w) * static_cast<std::size_t>(out.h)) return {};
    return out;
}

/// Pixels of the layer shades (blue above red, ExportCommon's patchShades) in columns [c0, c1), rows [r0, r1).
int layerShadedPixels(const Rendered& img, int c0, int c1, int r0, int r1)
{
    int n = 0;
    for (int r = r0; r < r1; ++r)
        for (int c = c0; c < c1; ++c) {
            const unsigned char* px = img.at(c, r);
            n += px[2] > px[0] + 20 && px[2] < 250;
        }
    return n;
}

TEST(Popup, RenderPoseDrawsTheCardStandingAtNinetyAndFlatWhenOpen)
{
    const SheetLayout l = supportedStaircaseCard();
    const CardOutline outline = outlineOf(l);
    const int w = 160, h = 120;
    const std::vector<std::uint32_t> standing = renderPose(l, outline, 90, w, h);
    const std::vector<std::uint32_t> flat = renderPose(l, outline, 180, w, h);
    ASSERT_EQ(standing.size(), std::size_t(w * h));
    ASSERT_EQ(flat.size(), std::size_t(w * h));
    const auto inked = [](const std::vector<std::uint32_t>& px) {
        return std::count_if(px.begin(), px.end(), [](std::uint32_t c) { return c != 0xFFFFFFu; });
    };
    EXPECT_GT(inked(standing), w * h / 10) << "the card fills its picture";
    std::size_t differ = 0;
    for (std::size_t i = 0; i < standing.size(); ++i) differ += standing[i] != flat[i];
    EXPECT_GT(differ, std::size_t(w * h / 20)) << "a standing card and a flat one look different";
    EXPECT_TRUE(renderPose(l, outline, 90, 0, h).empty());
}

TEST(Pdf, AssemblyPageHasStepsSizeAndBothPoses)
{
    const SheetLayout l = supportedStaircaseCard();
    const fs::path path = outDir() / "assembly.pdf";
    writePdf(l, outlineOf(l), path);
    const ProcessResult info = runCommand("pdfinfo " + quoted(path.string()));
    EXPECT_TRUE(std::regex_search(info.output, std::regex("Pages:\\s+2\\n"))) << info.output;

    const std::string text = pdfPageText(path, 2);
    const PrintTexts t;
    EXPECT_NE(text.find(t.assemblyTitle), std::string::npos) << text;
    EXPECT_NE(text.find("Open at 90°"), std::string::npos) << text;
    EXPECT_NE(text.find("Half open (45°)"), std::string::npos) << text;
    for (const char* words : {"Cut the solid black lines", "Score every dashed line", "Fold the valley folds",
                              "Fold the mountain folds", "Open the card to 90°"})
        EXPECT_NE(text.find(words), std::string::npos) << words << "\nin: " << text;
    // Steps numbered in order: cut, score, valley, mountain, open.
    EXPECT_LT(text.find("1. "), text.find("2. ")) << text;
    EXPECT_LT(text.find("Fold the valley folds"), text.find("Fold the mountain folds")) << text;
    EXPECT_NE(text.find("Sheet 100 mm × 100 mm; folded card 100 mm × 50 mm."), std::string::npos) << text;
    EXPECT_NE(text.find("160–220 g/m²"), std::string::npos) << text;
    EXPECT_EQ(pdfPageText(path, 1).find("Fold the valley folds"), std::string::npos) << "the steps belong on page 2";

    // Both pictures (left: 90°, right: 45°) in the upper half of the A4 page show the layers' shades;
    // page 1 at the same place shows them only where the flat card is, not in the right picture's place.
    const Rendered page = renderPage(path, 2, 50, "assembly-page2");
    ASSERT_GT(page.w, 0);
    const int mid = page.w / 2, top = page.h / 10, bottom = page.h / 2;
    const int left = layerShadedPixels(page, 0, mid, top, bottom), right = layerShadedPixels(page, mid, page.w, top, bottom);
    EXPECT_GT(left, 300) << "no layers drawn in the 90° picture";
    EXPECT_GT(right, 300) << "no layers drawn in the half-open picture";
    EXPECT_EQ(layerShadedPixels(page, 0, page.w, page.h * 3 / 4, page.h), 0) << "shades below the pictures";
    // Half open, the layers lean over the ground and their faces are seen more from the front than at 90°.
    EXPECT_NE(left, right);
}

TEST(Pdf, AssemblyPageInChineseUsesACjkFont)
{
    const SheetLayout l = boxCard();
    const fs::path path = outDir() / "assembly-zh.pdf";
    ExportOptions opt;
    opt.texts.assemblyTitle = "制作方法";
    opt.texts.steps = {"用美工刀沿实线剪开，虚线不要剪。", "沿直尺用钝头在每条虚线上压出折痕。", "谷折（蓝色虚线）向自己折。",
                       "山折（红色点划线）向外折。", "把卡片打开到90°，把每一层按到位。"};
    opt.texts.cardSize = "纸张 %1 × %2；折好后 %1 × %3。";
    writePdf(l, outlineOf(l), path, opt);
    const std::string text = pdfPageText(path, 2);
    for (const std::string& step : opt.texts.steps) {
        // pdftotext may break a long line; compare without white space.
        const std::string squeezed = std::regex_replace(text, std::regex(" "), "");
        EXPECT_NE(squeezed.find(step), std::string::npos) << step << "\nin: " << text;
    }
    EXPECT_NE(text.find("制作方法"), std::string::npos) << text;
    EXPECT_NE(text.find("纸张 100 mm × 100 mm；折好后 100 mm × 50 mm。"), std::string::npos) << text;
    const ProcessResult fonts = runCommand("pdffonts -f 2 -l 2 " + quoted(path.string()));
    EXPECT_NE(fonts.output.find("CJK"), std::string::npos) << "page 2 has no CJK font:\n" << fonts.output;
}

TEST(Pdf, AssemblyPageGivesInchesOnLetter)
{
    LayoutBuilder b(CardSpec{127, 177.8, 1});  // 5 x 7 in
    const SheetLayout l = b.build();
    const fs::path path = outDir() / "assembly-letter.pdf";
    ExportOptions opt;
    opt.paper = PaperSize::Letter;
    writePdf(l, outlineOf(l), path, opt);
    const std::string text = pdfPageText(path, 2);
    EXPECT_NE(text.find("Sheet 5 in × 7 in; folded card 5 in × 3.5 in."), std::string::npos) << text;
    EXPECT_EQ(text.find(" mm"), std::string::npos) << text;
}

TEST(Pdf, SheetLargerThanThePageThrows)
{
    LayoutBuilder b(CardSpec{300, 300, 1});
    const SheetLayout l = b.build();
    for (PaperSize paper : {PaperSize::A4, PaperSize::Letter, PaperSize::A5}) {
        ExportOptions opt;
        opt.paper = paper;
        try {
            writePdf(l, outlineOf(l), outDir() / "big.pdf", opt);
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("300 x 300 mm"), std::string::npos) << what;
            EXPECT_NE(what.find(paperSheet(paper).name), std::string::npos) << what;
        }
    }
}

TEST(Dxf, LayersLinesAndReadBack)
{
    const SheetLayout l = bumpCard();
    const fs::path path = outDir() / "bump.dxf";
    writeDxf(outlineOf(l), path);
    writePng(l, outlineOf(l), outDir() / "bump.png");  // for a look at the curves
    const std::string dxf = slurp(path);
    for (const char* layer : {"CUT", "MOUNTAIN", "VALLEY", "OUTLINE"})
        EXPECT_NE(dxf.find(std::string("\n") + layer + "\n"), std::string::npos) << layer;
    EXPECT_NE(dxf.find("\nLINE\n"), std::string::npos);
    EXPECT_NE(dxf.find("\nPOLYLINE\n"), std::string::npos);
    EXPECT_NE(dxf.find("$INSUNITS"), std::string::npos);

    dimeInput in;
    ASSERT_TRUE(in.setFile(path.c_str()));
    dimeModel model;
    EXPECT_TRUE(model.read(&in));
    EXPECT_GE(model.getNumLayers(), 4);
    EXPECT_NE(model.getLayer("VALLEY"), nullptr);
}

TEST(Png, PixelSizeFollowsTheOption)
{
    const SheetLayout l = supportedStaircaseCard();
    const fs::path path = outDir() / "staircase.png";
    ExportOptions opt;
    opt.pngPxPerMm = 4;
    writePng(l, outlineOf(l), path, opt);
    const std::string bytes = slurp(path);
    ASSERT_GE(bytes.size(), 24u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    auto be32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
        return v;
    };
    EXPECT_EQ(be32(16), 400u);
    EXPECT_EQ(be32(20), 400u);
}

TEST(Report, HasEveryDocumentedKey)
{
    const SheetLayout l = boxCard();
    ReportContext ctx;
    ctx.modelPath = "models/box.off";
    ctx.modelToCard(0, 3) = 12.5;
    ctx.parameters["kappa"] = 6;
    ctx.textParameters["depth-mode"] = "rank";
    ctx.times = {{"mesh", 1.5}, {"layout", 2.5}};
    ctx.silhouetteIoU = 0.93;
    const fs::path path = outDir() / "box.json";
    writeReport(l, handStability(), ctx, path);
    const std::string text = slurp(path);
    EXPECT_NE(text.find("\n  \"central_fold\""), std::string::npos);  // pretty, 2-space
    const nlohmann::json j = nlohmann::json::parse(text);
    for (const char* key : {"format", "version", "units", "sheet", "central_fold", "model", "model_to_card", "layers",
                            "connections", "patches", "folds", "cuts", "stability", "parameters", "times_ms",
                            "silhouette_iou", "notes"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["format"], "origamic-card-report");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["units"], "mm");
    EXPECT_EQ(j["sheet"]["width"], 100.0);
    EXPECT_EQ(j["sheet"]["height"], 100.0);
    EXPECT_EQ(j["sheet"]["px_per_mm"], 2.0);
    EXPECT_EQ(j["central_fold"]["v"], 0);
    EXPECT_EQ(j["central_fold"]["y_svg"], 50.0);
    ASSERT_EQ(j["model_to_card"].size(), 16u);
    EXPECT_EQ(j["model_to_card"][3], 12.5);
    ASSERT_EQ(j["layers"].size(), 1u);
    for (const char* key : {"id", "depth_rank", "distance", "mean_depth", "area_mm2", "touches_ground", "anchor",
                            "paper_rule", "paper_stable", "rigid", "moving_patches", "reason"})
        EXPECT_TRUE(j["layers"][0].contains(key)) << key;
    EXPECT_DOUBLE_EQ(j["layers"][0]["anchor"]["x"].get<double>(), l.layers.layers[0].anchorMm.x);
    EXPECT_DOUBLE_EQ(j["layers"][0]["anchor"]["y"].get<double>(), l.layers.layers[0].anchorMm.y);
    EXPECT_FALSE(j.contains("initial_layers")) << "written only when the context has them";
    EXPECT_EQ(j["layers"][0]["paper_rule"], 1);
    EXPECT_DOUBLE_EQ(j["layers"][0]["area_mm2"].get<double>(), 40.0 * 30.0);
    ASSERT_EQ(j["connections"].size(), 1u);
    for (const char* key : {"index", "source", "target", "kind", "height", "x0", "x1", "width", "score", "erosion", "reinforcement"})
        EXPECT_TRUE(j["connections"][0].contains(key)) << key;
    EXPECT_EQ(j["connections"][0]["kind"], "horizontal");
    EXPECT_EQ(j["patches"].size(), l.patches.size());
    for (const auto& p : j["patches"]) {
        for (const char* key : {"id", "kind", "vertical", "layer", "connection", "area_mm2"})
            EXPECT_TRUE(p.contains(key)) << key;
        EXPECT_TRUE(p.contains("distance") || p.contains("height"));
    }
    ASSERT_EQ(j["folds"].size(), l.folds.size());
    for (const auto& f : j["folds"])
        for (const char* key : {"kind", "v", "x0", "x1", "vertical_patch", "horizontal_patch"})
            EXPECT_TRUE(f.contains(key)) << key;
    for (const char* key : {"rigid", "paper_stable", "degrees_of_freedom", "free_patches", "constraint_rows", "rank",
                            "moving_patches"})
        EXPECT_TRUE(j["stability"].contains(key)) << key;
    EXPECT_EQ(j["parameters"]["kappa"], 6.0);
    EXPECT_EQ(j["parameters"]["depth-mode"], "rank");
    EXPECT_DOUBLE_EQ(j["times_ms"]["total"].get<double>(), 4.0);
    EXPECT_DOUBLE_EQ(j["silhouette_iou"].get<double>(), 0.93);
}

TEST(Report, ListsEveryCutWithItsNodes)
{
    // The box's two sides are straight cuts of two nodes each; a round bump's side is curves.
    const SheetLayout l = bumpCard();
    const CardOutline o = outlineOf(l);
    ReportContext ctx;
    ctx.outline = &o;
    const fs::path path = outDir() / "bump.json";
    writeReport(l, assessStability(l), ctx, path);
    const nlohmann::json j = nlohmann::json::parse(slurp(path));
    ASSERT_EQ(j["cuts"].size(), o.cuts.size());
    int curves = 0;
    double leftSide = 0;
    for (std::size_t k = 0; k < o.cuts.size(); ++k) {
        const auto& c = j["cuts"][k];
        for (const char* key : {"nodes", "curves", "lines", "closed", "length"}) EXPECT_TRUE(c.contains(key)) << key;
        EXPECT_EQ(c["nodes"], o.cuts[k].segments.size() + 1) << "open cuts: one node more than pieces";
        EXPECT_EQ(c["curves"].get<int>() + c["lines"].get<int>(), static_cast<int>(o.cuts[k].segments.size()));
        EXPECT_FALSE(c["closed"].get<bool>());
        curves += c["curves"].get<int>();
        const SheetPoint p0 = o.cuts[k].segments.front().p0, p1 = o.cuts[k].segments.back().p1;
        // No shorter than the chord between its ends, and no longer than a staircase between them.
        const double chord = std::hypot(p1.x - p0.x, p1.v - p0.v);
        EXPECT_GE(c["length"].get<double>(), chord - 1e-9);
        EXPECT_LE(c["length"].get<double>(), std::abs(p1.x - p0.x) + std::abs(p1.v - p0.v) + 1e-9);
        if (p0.x == -20 && p1.x == -20) {  // the straight left side: lines
            EXPECT_EQ(c["nodes"], 2);
            EXPECT_EQ(c["lines"], 1);
            EXPECT_NEAR(c["length"].get<double>(), std::abs(p1.v - p0.v), 1e-9);
            leftSide += c["length"].get<double>();
        }
    }
    EXPECT_GT(curves, 0);
    // The layer's side from the ground fold (v = -10) to its top (v = 20), then the connection's to the
    // backdrop (v = 30), split where the paper beside it changes.
    EXPECT_NEAR(leftSide, 40, 1e-9);
    // Without the drawing (a card that was not drawn) the list is there and empty.
    writeReport(l, assessStability(l), ReportContext{}, path);
    EXPECT_TRUE(nlohmann::json::parse(slurp(path))["cuts"].empty());
}

TEST(Report, CarriesTheLinkageVerdict)
{
    // With the colleague's assessStability: the two-step staircase is not rigid, and the report says so.
    const SheetLayout l = staircaseCard();
    const fs::path path = outDir() / "staircase.json";
    writeReport(l, assessStability(l), ReportContext{}, path);
    const nlohmann::json j = nlohmann::json::parse(slurp(path));
    EXPECT_FALSE(j["stability"]["rigid"].get<bool>());
    EXPECT_EQ(j["stability"]["degrees_of_freedom"], 2);
    EXPECT_EQ(j["layers"].size(), 2u);
}

TEST(Report, ListsTheLayersBeforeTheRefinement)
{
    // The staircase's two layers as the refinement started from them, after a merge left one.
    const SheetLayout l = boxCard();
    ReportContext ctx;
    Layer a = staircaseCard().layers.layers[0], b = staircaseCard().layers.layers[1];
    a.anchorMm = {-3, 7};
    b.anchorMm = {4, 22};
    ctx.initialLayers = {a, b};
    const fs::path path = outDir() / "initial.json";
    writeReport(l, assessStability(l), ctx, path);
    const nlohmann::json j = nlohmann::json::parse(slurp(path));
    ASSERT_EQ(j["initial_layers"].size(), 2u);
    EXPECT_EQ(j["layers"].size(), 1u);
    EXPECT_EQ(j["initial_layers"][1]["id"], b.id);
    EXPECT_EQ(j["initial_layers"][1]["depth_rank"], b.rank);
    EXPECT_DOUBLE_EQ(j["initial_layers"][1]["distance"].get<double>(), b.distanceMm);
    EXPECT_DOUBLE_EQ(j["initial_layers"][1]["anchor"]["x"].get<double>(), 4);
    EXPECT_DOUBLE_EQ(j["initial_layers"][1]["anchor"]["y"].get<double>(), 22);
    EXPECT_DOUBLE_EQ(j["initial_layers"][0]["area_mm2"].get<double>(), a.pixelCount / 4.0);  // 2 px/mm
}

TEST(Svg, TheCheckerAndTheLinkageAgreeOnANarrowShoulder)
{
    // A shelf (GEOMETRY.md) whose shoulder is a column w mm wide between the upper layer and the
    // lower one rising beside it, at 5 px/mm, as on the bunny's banded card: at 0.8 mm the linkage
    // once counted the shoulder's fold to the backdrop, which the SVG's cuts at both its ends cover.
    const double x0 = -23.4;  // the upper layer's left side: the column's ends off the checker's pixels, as there
    for (const double w : {0.8, 1.2, 3.0}) {
        LayoutBuilder b(CardSpec{100, 100, 5});
        const int lower = b.layer(20, x0 - w - 5, 20, 0, 15);
        b.paint(lower, x0 - w - 5, x0 - w, 15, 40);
        const int upper = b.layer(10, x0, 20, 15, 30);
        b.connect(lower, upper, 15, x0 - w, 20);
        b.connect(upper, 0, 30, x0, 20);
        const SheetLayout l = b.build();
        const std::string name = "shoulder-" + std::to_string(static_cast<int>(w * 10)) + ".svg";
        const auto check = origamic::checker::checkCardSvg(svgText(l, outlineOf(l), name));
        EXPECT_TRUE(check.valid) << w << " mm\n" << origamic::checker::formatReport(check);
        const bool rigid = assessStability(l).rigid;
        EXPECT_EQ(rigid, w > 1) << w << " mm: a shoulder's fold holds from 1.1 mm (0.6 mm clear of the fitted cuts)";
        EXPECT_EQ(check.rigid, rigid) << w << " mm\n" << origamic::checker::formatReport(check);
    }
}
