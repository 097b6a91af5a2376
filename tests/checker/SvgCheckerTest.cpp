// Hand-drawn card layouts with known physics, checked by the independent SVG checker.
#include "SvgChecker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

using origamic::checker::CheckResult;
using origamic::checker::checkCardSvg;
using origamic::checker::FaceInfo;
using origamic::checker::Orientation;

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// Builds an SVG the way the exporter lays it out: one Inkscape layer per line class plus decoys.
struct Card {
  double width = 100, height = 100;
  bool outline = true;
  std::string groupTransform;
  std::vector<std::string> cuts, mountains, valleys, extra;

  Card& cut(double x1, double y1, double x2, double y2) {
    cuts.push_back("<path class=\"cut\" d=\"M " + num(x1) + " " + num(y1) + " L " + num(x2) + " " + num(y2) + "\"/>");
    return *this;
  }
  Card& cutPath(const std::string& d) {
    cuts.push_back("<path class=\"cut\" d=\"" + d + "\"/>");
    return *this;
  }
  // A fold at svg y from x1 to x2 (y2 lets a test tilt it).
  Card& fold(bool mountain, double y, double x1, double x2, double y2 = -1) {
    const std::string line = std::string("<line class=\"") + (mountain ? "mountain" : "valley") + "\" x1=\"" +
                             num(x1) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x2) + "\" y2=\"" +
                             num(y2 < 0 ? y : y2) + "\"/>";
    (mountain ? mountains : valleys).push_back(line);
    return *this;
  }
  Card& mountain(double y, double x1, double x2) { return fold(true, y, x1, x2); }
  Card& valley(double y, double x1, double x2) { return fold(false, y, x1, x2); }

  std::string svg() const {
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                    "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"" +
                    num(width) + "mm\" height=\"" + num(height) + "mm\" viewBox=\"0 0 " + num(width) + " " +
                    num(height) + "\">\n";
    s += "<g" + (groupTransform.empty() ? std::string() : " transform=\"" + groupTransform + "\"") + ">\n";
    // Decoys the checker must ignore: shading rectangles, labels and registration marks.
    s += "<g inkscape:groupmode=\"layer\" inkscape:label=\"Shading\" id=\"shading\"><rect x=\"45\" y=\"35\" "
         "width=\"10\" height=\"10\" fill=\"#ccc\"/><path d=\"M 0 0 L 100 100\" stroke=\"#eee\"/></g>\n";
    s += "<g inkscape:groupmode=\"layer\" inkscape:label=\"Labels\" id=\"labels\"><text x=\"5\" y=\"95\">card"
         "</text><line x1=\"2\" y1=\"98\" x2=\"98\" y2=\"98\" class=\"label\"/></g>\n";
    auto layer = [&](const char* label, const char* id, const std::vector<std::string>& items) {
      s += std::string("<g inkscape:groupmode=\"layer\" inkscape:label=\"") + label + "\" id=\"" + id + "\">\n";
      for (const std::string& item : items) s += "  " + item + "\n";
      s += "</g>\n";
    };
    layer("Cut", "cut", cuts);
    layer("Mountain", "mountain", mountains);
    layer("Valley", "valley", valleys);
    if (outline)
      layer("Outline", "outline",
            {"<rect class=\"outline\" x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
             "\" fill=\"none\"/>"});
    for (const std::string& item : extra) s += item + "\n";
    s += "</g>\n</svg>\n";
    return s;
  }
};

// Layer at d = 10 on the ground (v = −10), 30 high, with a connection back to the backdrop at h = 30.
Card box() {
  Card c;
  c.valley(50, 0, 40).valley(50, 60, 100);  // central fold beside the pop-up
  c.valley(60, 40, 60);                     // layer stands on the ground
  c.mountain(30, 40, 60);                   // layer top turns into the connection
  c.valley(20, 40, 60);                     // connection meets the backdrop
  c.cut(40, 20, 40, 60).cut(60, 20, 60, 60);
  return c;
}

// Ground → A (d = 20) → C1 (h = 25) → B (d = 10) → C2 (h = 40) → backdrop, all in x ∈ [40, 60].
// Supported: A and C1 are wider (x ∈ [30, 70]) and C1's side columns run back to the backdrop.
Card staircase(bool supported) {
  Card c;
  const double l = supported ? 30 : 40, r = supported ? 70 : 60;
  c.valley(50, 0, l).valley(50, r, 100);
  c.valley(70, l, r);    // ground / A
  c.mountain(45, l, r);  // A / C1
  c.valley(35, 40, 60);  // C1 / B
  c.mountain(20, 40, 60);  // B / C2
  c.valley(10, 40, 60);  // C2 / backdrop
  if (supported) {
    c.valley(25, 30, 40).valley(25, 60, 70);  // C1 / backdrop beside B
    c.cut(30, 25, 30, 70).cut(70, 25, 70, 70);
    c.cut(40, 10, 40, 35).cut(60, 10, 60, 35);
  } else {
    c.cut(40, 10, 40, 70).cut(60, 10, 60, 70);
  }
  return c;
}

const FaceInfo* popUpFace(const CheckResult& r, Orientation o, double value) {
  for (const FaceInfo& f : r.faces)
    if (f.reached && !f.isGround && !f.isBackdrop && f.orientation == o && std::abs(f.value - value) < 0.05) return &f;
  return nullptr;
}

bool anyErrorContains(const CheckResult& r, const std::string& a, const std::string& b = "") {
  return std::any_of(r.errors.begin(), r.errors.end(), [&](const std::string& e) {
    return e.find(a) != std::string::npos && (b.empty() || e.find(b) != std::string::npos);
  });
}

std::string report(const CheckResult& r) { return origamic::checker::formatReport(r); }

TEST(SvgChecker, BoxIsValidAndRigid) {
  const CheckResult r = checkCardSvg(box().svg());
  ASSERT_TRUE(r.readable) << report(r);
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_TRUE(r.rigid) << report(r);
  EXPECT_EQ(r.dof, 0);
  EXPECT_EQ(r.faces.size(), 4u) << report(r);
  EXPECT_EQ(r.cutOutPieces, 0);
  EXPECT_TRUE(r.movingFaces.empty());
  const FaceInfo* layer = popUpFace(r, Orientation::Vertical, 10.0);
  const FaceInfo* connection = popUpFace(r, Orientation::Horizontal, 30.0);
  ASSERT_NE(layer, nullptr) << report(r);
  ASSERT_NE(connection, nullptr) << report(r);
  EXPECT_NEAR(layer->xMin, -10.0, 0.2);
  EXPECT_NEAR(layer->xMax, 10.0, 0.2);
  EXPECT_NEAR(layer->vMin, -10.0, 0.2);
  EXPECT_NEAR(layer->vMax, 20.0, 0.2);
  EXPECT_NEAR(layer->areaMm2, 20.0 * 30.0, 20.0);
  EXPECT_NEAR(r.sheetWidth, 100.0, 1e-9);
  // Central fold (2 segments) + 3 pop-up folds, each one piece.
  EXPECT_EQ(r.foldLines, 5);
  EXPECT_EQ(r.folds.size(), 5u);
}

TEST(SvgChecker, SwappedFoldTypeIsNamed) {
  Card c = box();
  c.mountains.clear();
  c.valley(30, 40, 60);  // the layer top drawn as a valley
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid) << report(r);
  EXPECT_TRUE(anyErrorContains(r, "v=20.00", "must be a mountain")) << report(r);
  EXPECT_TRUE(r.rigid) << "swapping the type does not change the linkage\n" << report(r);
}

TEST(SvgChecker, SwappedGroundFoldIsNamed) {
  Card c = box();
  c.valleys.erase(c.valleys.begin() + 2);  // the layer/ground valley at svg y 60
  c.mountain(60, 40, 60);
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "v=-10.00", "must be a valley")) << report(r);
}

TEST(SvgChecker, FoldAtWrongHeightIsInconsistent) {
  Card c;
  c.valley(50, 0, 40).valley(50, 60, 100).valley(60, 40, 60).mountain(30, 40, 60);
  c.valley(18, 40, 60);  // v = 32, but ground fold −10 and layer top 20 give the connection h = 30
  c.cut(40, 18, 40, 60).cut(60, 18, 60, 60);
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "inconsistent", "v=32.00")) << report(r);
}

TEST(SvgChecker, TwoStepStaircaseHasTwoDegreesOfFreedom) {
  const CheckResult r = checkCardSvg(staircase(false).svg());
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_FALSE(r.rigid);
  EXPECT_EQ(r.dof, 2) << report(r);
  EXPECT_EQ(r.movingFaces.size(), 4u) << report(r);
  EXPECT_NE(popUpFace(r, Orientation::Vertical, 20.0), nullptr) << report(r);
  EXPECT_NE(popUpFace(r, Orientation::Horizontal, 25.0), nullptr);
  EXPECT_NE(popUpFace(r, Orientation::Vertical, 10.0), nullptr);
  EXPECT_NE(popUpFace(r, Orientation::Horizontal, 40.0), nullptr);
}

TEST(SvgChecker, SupportedStaircaseIsRigid) {
  const CheckResult r = checkCardSvg(staircase(true).svg());
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_TRUE(r.rigid) << report(r);
  EXPECT_EQ(r.dof, 0);
  // C1 is one face spanning its middle (to B) and side columns (to the backdrop).
  const FaceInfo* c1 = popUpFace(r, Orientation::Horizontal, 25.0);
  ASSERT_NE(c1, nullptr) << report(r);
  EXPECT_NEAR(c1->xMin, -20.0, 0.2);
  EXPECT_NEAR(c1->xMax, 20.0, 0.2);
  EXPECT_EQ(r.faces.size(), 6u) << report(r);
}

// Layer x ∈ [40, 60] hanging from two connections (split by a cut at x = 50), its bottom cut free.
Card hangingLayer(double bottomSvgY) {
  Card c;
  c.valley(50, 0, 40).valley(50, 60, 100).mountain(30, 40, 60).valley(20, 40, 60);
  c.cut(40, 20, 40, bottomSvgY).cut(60, 20, 60, bottomSvgY).cut(40, bottomSvgY, 60, bottomSvgY);
  c.cut(50, 20, 50, 30);
  return c;
}

TEST(SvgChecker, LayerHeldOnlyByConnectionsSlides) {
  const CheckResult r = checkCardSvg(hangingLayer(55).svg());
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_FALSE(r.rigid);
  EXPECT_GE(r.dof, 1);
  const FaceInfo* layer = popUpFace(r, Orientation::Vertical, 10.0);
  ASSERT_NE(layer, nullptr) << report(r);
  EXPECT_TRUE(layer->moving);
  EXPECT_NE(std::find(r.movingFaces.begin(), r.movingFaces.end(), layer->id), r.movingFaces.end());
  EXPECT_EQ(r.faces.size(), 5u) << report(r);
}

TEST(SvgChecker, LayerReachingBelowTheGroundIsInvalid) {
  const CheckResult r = checkCardSvg(hangingLayer(65).svg());  // bottom at v = −15 with d = 10
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "below the ground")) << report(r);
}

TEST(SvgChecker, NonHorizontalFoldIsInvalid) {
  Card c = box();
  c.valleys.erase(c.valleys.begin() + 2);
  c.fold(false, 60, 40, 60, 61);
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "not horizontal")) << report(r);
}

// Found by fuzz_svg_checker: such drawings once overflowed the raster walk (undefined behaviour).
TEST(SvgChecker, ACutFarOutsideTheSheetLeavesTheCardAsItWas) {
  const CheckResult plain = checkCardSvg(box().svg());
  Card far = box();
  far.cut(1e30, 10, 2e30, 20).cutPath("M 1e30 10 C 1e55 0 1e55 1e55 1e30 20");  // a curve 1e55 mm long
  const CheckResult r = checkCardSvg(far.svg());
  ASSERT_TRUE(r.readable) << report(r);
  EXPECT_EQ(r.cutLines, plain.cutLines + 2) << report(r);
  EXPECT_EQ(r.faces.size(), plain.faces.size()) << report(r);
  EXPECT_EQ(r.valid, plain.valid) << report(r);
  EXPECT_EQ(r.rigid, plain.rigid) << report(r);
  // A cut from a kilometre below to a kilometre above is clipped to the sheet, not walked pixel by pixel
  // over two million rows, and still cuts the card in two at x = 50.
  Card across = box();
  across.cut(50, -1e6, 50, 1e6);
  const CheckResult cutInTwo = checkCardSvg(across.svg());
  EXPECT_GT(cutInTwo.faces.size(), plain.faces.size()) << report(cutInTwo);
  EXPECT_GT(cutInTwo.cutOutPieces, 0) << report(cutInTwo);
}

TEST(SvgChecker, ASheetLargerThanAnyCutterIsNotACard) {
  Card c = box();
  c.outline = false;
  c.extra.push_back("<rect class=\"outline\" x=\"0\" y=\"0\" width=\"1e30\" height=\"100\" fill=\"none\"/>");
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_TRUE(r.readable);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "spans 1e+30 x 100 mm: not a card")) << report(r);
}

TEST(SvgChecker, UnreadableXmlIsReported) {
  const CheckResult r = checkCardSvg("<svg width=\"10mm\"><g><path d=\"M 0 0\"></svg");
  EXPECT_FALSE(r.readable);
  EXPECT_FALSE(r.valid);
  ASSERT_FALSE(r.errors.empty());
  EXPECT_NE(r.errors.front().find("XML"), std::string::npos);
  EXPECT_FALSE(checkCardSvg("<html/>").readable);
  EXPECT_FALSE(checkCardSvg("<svg/>").readable);
}

TEST(SvgChecker, MissingOutlineIsAnError) {
  Card c = box();
  c.outline = false;
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_TRUE(r.readable);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "outline")) << report(r);
}

TEST(SvgChecker, CurvedAndRelativePathsAndHoles) {
  Card c;
  c.valley(50, 0, 40).valley(50, 60, 100);
  c.mountains.push_back("<path class=\"mountain\" d=\"M 40 30 L 60 30\"/>");
  c.valleys.push_back("<path class=\"valley\" d=\"m 40,60 h 20\"/>");
  c.valleys.push_back("<polyline class=\"valley\" points=\"40,20 60,20\"/>");
  c.cutPath("m 40 20 c 0 10 0 30 0 40");  // straight line written as a relative cubic
  c.cutPath("M60 20V60");
  // A round hole in the backdrop (two arcs) and a Bézier blob in the ground: both fall out.
  c.cutPath("M 75 20 a 5 5 0 1 0 10 0 a 5 5 0 1 0 -10 0 z");
  c.cutPath("M 20 70 C 20 60 30 60 30 70 S 20 80 20 70 Z");
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_TRUE(r.rigid) << report(r);
  EXPECT_EQ(r.cutOutPieces, 2) << report(r);
  EXPECT_NE(popUpFace(r, Orientation::Horizontal, 30.0), nullptr) << report(r);
}

TEST(SvgChecker, TransformedGroupIsFollowed) {
  Card c;
  c.groupTransform = "translate(5, 0)";  // everything drawn 5 mm to the left, then shifted back
  c.valley(50, -5, 35).valley(50, 55, 95).valley(60, 35, 55).mountain(30, 35, 55).valley(20, 35, 55);
  c.cut(35, 20, 35, 60).cut(55, 20, 55, 60);
  c.outline = false;
  c.extra.push_back("<rect class=\"outline\" x=\"-5\" y=\"0\" width=\"100\" height=\"100\"/>");
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_TRUE(r.valid) << report(r);
  EXPECT_TRUE(r.rigid);
  const FaceInfo* layer = popUpFace(r, Orientation::Vertical, 10.0);
  ASSERT_NE(layer, nullptr) << report(r);
  EXPECT_NEAR(layer->xMin, -10.0, 0.2);
}

TEST(SvgChecker, FoldEndingInsideAFaceIsInvalid) {
  Card c = box();
  c.mountain(15, 70, 90);  // in the middle of the backdrop, no cut around it
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "on both sides")) << report(r);
}

TEST(SvgChecker, FoldSplitIntoPiecesPerFacePair) {
  // One central fold drawn across the whole sheet: beside the pop-up it joins ground/backdrop,
  // inside x ∈ [40, 60] it splits the layer into two vertical faces, which no fold may join.
  Card c = box();
  c.valleys.erase(c.valleys.begin(), c.valleys.begin() + 2);
  c.valley(50, 0, 100);
  const CheckResult r = checkCardSvg(c.svg());
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(anyErrorContains(r, "must join one vertical and one horizontal", "v=0.00")) << report(r);
  const auto pieces = std::count_if(r.folds.begin(), r.folds.end(),
                                    [](const origamic::checker::FoldInfo& f) { return std::abs(f.v) < 1e-9; });
  EXPECT_EQ(pieces, 3) << report(r);
}

int runCli(const std::string& svg, const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << svg;
  const int status = std::system((std::string(CHECK_CARD_SVG_EXE) + " " + path.string() + " > /dev/null").c_str());
  std::filesystem::remove(path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SvgChecker, CliExitCodes) {
  Card swapped = box();
  swapped.mountains.clear();
  swapped.valley(30, 40, 60);
  EXPECT_EQ(runCli(box().svg(), "origamic_check_box.svg"), 0);
  EXPECT_EQ(runCli(swapped.svg(), "origamic_check_swapped.svg"), 1);
  EXPECT_EQ(runCli("<svg", "origamic_check_broken.svg"), 2);
  EXPECT_EQ(runCli(staircase(false).svg(), "origamic_check_stairs.svg"), 3);
}

}  // namespace
