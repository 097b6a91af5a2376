// Our SVG in the real Inkscape: it finds every layer and patch, and its render of the bunny's card
// agrees with our own PNG export (cairo) pixel for pixel, but for antialiasing and glyphs.
#include "RunProcess.h"
#include "TestPaths.h"
#include "mesh/Mesh.h"
#include "output/Export.h"
#include "pipeline/Pipeline.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <sstream>

using namespace origamic;
using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

// A pixel agrees when no channel differs by more than this (of 255): the two renderers antialias
// edges differently, and the labels' glyphs come from different font engines.
constexpr int kChannelTolerance = 48;
// Shares of agreeing pixels required, of the sheet and of the pixels drawn on; measured on the bunny
// with Inkscape 1.2.2: 0.99995 and 0.9997.
constexpr double kMinAgreement = 0.999;
constexpr double kMinInkAgreement = 0.995;

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint32_t> pixels;  // 0xRRGGBB
};

Image readPng(const fs::path& path)
{
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(
        cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);
    Image img;
    if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) return img;
    img.width = cairo_image_surface_get_width(s.get());
    img.height = cairo_image_surface_get_height(s.get());
    const int stride = cairo_image_surface_get_stride(s.get());
    const unsigned char* data = cairo_image_surface_get_data(s.get());
    const bool alpha = cairo_image_surface_get_format(s.get()) == CAIRO_FORMAT_ARGB32;
    for (int r = 0; r < img.height; ++r)
        for (int c = 0; c < img.width; ++c) {
            std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + r * stride)[c];
            if (alpha) {  // premultiplied: composite on white, as a page shows it
                const std::uint32_t a = p >> 24;
                auto ch = [&](int shift) { return ((p >> shift) & 0xff) + (255 - a); };
                p = (ch(16) << 16) | (ch(8) << 8) | ch(0);
            }
            img.pixels.push_back(p & 0xffffff);
        }
    return img;
}

bool agree(std::uint32_t a, std::uint32_t b)
{
    for (int shift : {0, 8, 16})
        if (std::abs(int((a >> shift) & 0xff) - int((b >> shift) & 0xff)) > kChannelTolerance) return false;
    return true;
}

} // namespace

TEST(Inkscape, OpensTheBunnyCardAndRendersItAsOurPngDoes)
{
    if (runCommand("command -v inkscape >/dev/null").exitCode != 0)
        GTEST_SKIP() << "inkscape is not installed (Debian package inkscape; scripts/setup.sh --test installs it)";
    Scene scene;
    scene.models.push_back({loadMesh(sampleModel()), {}});
    const CardResult card = generateCard(scene, PipelineParams{});
    ASSERT_TRUE(card.rigid()) << card.failure;
    const CardOutline outline = outlineOf(card.layout);
    const fs::path dir = fs::temp_directory_path() / "origamic_test_inkscape";
    fs::create_directories(dir);
    const fs::path svg = dir / "bunny.svg", ours = dir / "bunny-cairo.png", theirs = dir / "bunny-inkscape.png";
    fs::remove(theirs);
    writeSvg(card.layout, outline, svg);
    writePng(card.layout, outline, ours);
    const Image a = readPng(ours);
    ASSERT_GT(a.width, 0);

    // Inkscape reads every layer and every shaded patch by its id.
    const ProcessResult query = runCommand("inkscape --query-all " + quoted(svg.string()) + " 2>/dev/null");
    ASSERT_EQ(query.exitCode, 0) << query.output;
    std::set<std::string> ids;
    std::istringstream lines(query.output);
    for (std::string line; std::getline(lines, line);)
        if (const auto comma = line.find(','); comma != std::string::npos) ids.insert(line.substr(0, comma));
    for (const char* id : {"shading", "cut", "mountain", "valley", "outline", "labels"}) EXPECT_TRUE(ids.count(id)) << id;
    int shaded = 0;
    for (const PatchRegion& r : outline.regions)
        if (r.patch >= 2) {  // layers and connections; the backdrop and ground are the bare paper
            ++shaded;
            EXPECT_TRUE(ids.count("patch-" + std::to_string(r.patch))) << r.patch;
        }
    EXPECT_GE(shaded, 4);

    const ProcessResult render = runCommand(
        "inkscape --export-type=png --export-background=white --export-background-opacity=1 --export-width="
        + std::to_string(a.width) + " --export-height=" + std::to_string(a.height) + " --export-filename="
        + quoted(theirs.string()) + " " + quoted(svg.string()));
    ASSERT_EQ(render.exitCode, 0) << render.output;
    const Image b = readPng(theirs);
    ASSERT_EQ(b.width, a.width);
    ASSERT_EQ(b.height, a.height);
    // Over the whole sheet, and over the pixels either renderer drew on (the white paper would
    // otherwise make any two renders of the same size look alike).
    std::size_t same = 0, ink = 0, inkSame = 0, theirInk = 0;
    for (std::size_t k = 0; k < a.pixels.size(); ++k) {
        const bool agrees = agree(a.pixels[k], b.pixels[k]);
        same += agrees;
        theirInk += b.pixels[k] != 0xffffff;
        if (a.pixels[k] != 0xffffff || b.pixels[k] != 0xffffff) {
            ++ink;
            inkSame += agrees;
        }
    }
    const double agreement = double(same) / double(a.pixels.size());
    const double inkAgreement = double(inkSame) / double(ink);
    std::cout << "pixel agreement Inkscape vs cairo: " << agreement << " of " << a.pixels.size() << " pixels, "
              << inkAgreement << " of the " << ink << " drawn on\n";
    EXPECT_GE(agreement, kMinAgreement);
    EXPECT_GE(inkAgreement, kMinInkAgreement);
    EXPECT_GT(theirInk, a.pixels.size() / 10) << "Inkscape drew the card, not a blank page";
}
