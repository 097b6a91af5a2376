#pragma once
// Writers for the card: SVG (mm, Inkscape layers per line kind), PDF (1:1 with scale bar and
// legend), DXF (layers CUT, MOUNTAIN, VALLEY, OUTLINE), PNG preview, and the JSON report.

#include "common/Geometry.h"
#include "common/Stopwatch.h"
#include "layout/SheetLayout.h"
#include "refinement/Refinement.h"
#include "output/CardOutline.h"
#include "stability/Stability.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace origamic {

enum class PaperSize { A4, Letter, A5 };

/// A paper's portrait size in mm and its name as the PDF's error messages give it.
struct PaperSheet {
    double widthMm = 0, heightMm = 0;
    const char* name = "";
};
PaperSheet paperSheet(PaperSize paper);
/// The paper called "a4", "letter" or "a5" (any case: the CLI's --paper, the studio's setting).
std::optional<PaperSize> paperSizeNamed(std::string_view name);

/// Texts printed on the PDF, passed in already translated (core has no Qt).
struct PrintTexts {
    std::string title = "Origamic architecture card";
    std::string cut = "Cut";
    std::string mountain = "Mountain fold";
    std::string valley = "Valley fold";
    std::string outline = "Sheet border";
    std::string scaleBar = "50 mm";
    std::string instructions = "Cut the solid lines, score and fold the dashed lines, open to 90°.";
    // The assembly page (the PDF's second page).
    std::string assemblyTitle = "How to make the card";
    std::string openedCaption = "Open at 90°";
    std::string halfOpenCaption = "Half open (45°)";
    /// In this order: cut, score, valley folds, mountain folds, open.
    std::vector<std::string> steps = {
        "Cut the solid black lines with a craft knife on a cutting mat; do not cut the dashed lines.",
        "Score every dashed line along a ruler with a blunt point (an empty ballpoint pen).",
        "Fold the valley folds (blue, dashed) towards you.",
        "Fold the mountain folds (red, dash-dot) away from you.",
        "Open the card to 90° and press each layer into place; close it flat to keep it."};
    /// %1 sheet width, %2 sheet height, %3 the folded card's height; each with its unit (mm or in).
    std::string cardSize = "Sheet %1 × %2; folded card %1 × %3.";
    std::string paperAdvice = "Paper: card stock of 160–220 g/m² (about 60–80 lb cover). Thinner paper sags, "
                              "thicker paper cracks along the folds.";
};

struct ExportOptions {
    PaperSize paper = PaperSize::A4;
    PrintTexts texts;
    double pngPxPerMm = 6;
    bool shadeLayers = true;  ///< Fill layers by depth in the preview and in the SVG's shading group.
};

/// Throws std::runtime_error naming the file when it cannot be written.
void writeSvg(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options = {});
/// Throws when the card does not fit the page at 1:1.
void writePdf(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options = {});
void writeDxf(const CardOutline& outline, const std::filesystem::path& path);
void writePng(const SheetLayout& layout, const CardOutline& outline, const std::filesystem::path& path,
              const ExportOptions& options = {});

/// The card popped up at `openingDeg` (core/popup's pose, panels in painter's order, as the PDF's
/// assembly page draws it), fitted into a `widthPx` × `heightPx` picture on white: 0xRRGGBB per
/// pixel, rows from the top. A 3D preview's thumbnail where no GL is at hand; empty if nothing to draw.
std::vector<std::uint32_t> renderPose(const SheetLayout& layout, const CardOutline& outline, double openingDeg,
                                      int widthPx, int heightPx);

/// One card of a contact sheet: its layout, its drawing and the lines written under its thumbnail.
struct ContactSheetCard {
    const SheetLayout* layout = nullptr;
    const CardOutline* outline = nullptr;
    std::vector<std::string> caption;
};

/// Thumbnails of `cards` in a grid of `columns`, each `thumbnailWidthPx` wide with its caption below, as PNG
/// (the suggestions' contact sheet). Throws std::runtime_error naming the file when it cannot be written.
void writeContactSheet(const std::vector<ContactSheetCard>& cards, const std::filesystem::path& path, int columns = 3,
                       int thumbnailWidthPx = 300);

/// Everything the JSON report (docs/report-format.md) carries beyond the layout itself.
struct ReportContext {
    std::string modelPath;
    Mat4 modelToCard;
    std::map<std::string, double> parameters;  ///< Name as on the command line → value.
    std::map<std::string, std::string> textParameters;
    StageTimes times;
    double silhouetteIoU = 0;  ///< Front view of the pop-up against the model's silhouette.
    /// The layers before the rigidity refinement merged any (after the user's edits); empty = not written.
    std::vector<Layer> initialLayers;
    double depthAgreement = 0;      ///< Spearman correlation of model depth and card distance (pipeline/Pipeline.h).
    std::vector<LayerHold> holds;   ///< What holds each layer; empty = not written.
    std::vector<std::string> refinementLog;  ///< The refinement's repairs, re-ranks and merges.
    const CardOutline* outline = nullptr;    ///< The drawing; when given, the report lists its cuts.
};

void writeReport(const SheetLayout& layout, const StabilityReport& stability, const ReportContext& context,
                 const std::filesystem::path& path);

} // namespace origamic
