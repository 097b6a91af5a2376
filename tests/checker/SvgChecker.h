// Independent physical checker for exported pop-up card layouts (SVG).
// It reads only the drawing and re-derives faces, positions and rigidity from it, so it shares no
// code with core/ and can catch mistakes the exporter's own model would hide.
#pragma once

#include <string>
#include <vector>

namespace origamic::checker {

enum class FoldKind { Mountain, Valley };
enum class Orientation { Unknown, Vertical, Horizontal };

struct CheckOptions {
  double pixelsPerMm = 8.0;       // raster resolution used to rebuild the faces
  double curveStepMm = 0.1;       // chord length when flattening Bézier curves
  double toleranceMm = 0.05;      // allowed disagreement between derived positions
  double minFaceAreaMm2 = 0.05;   // smaller regions are slivers between nearly touching lines
  int minPieceSamples = 6;        // shorter fold pieces (under 0.75 mm at 8 px/mm) are raster noise where a cut meets a fold at a shallow angle
  double maxPixels = 6.0e7;       // resolution is lowered for huge sheets to bound memory
};

struct FaceInfo {
  int id = -1;
  Orientation orientation = Orientation::Unknown;
  double value = 0.0;             // d for a vertical face, h for a horizontal one (mm)
  long pixelArea = 0;
  double areaMm2 = 0.0;
  // Extent of the face's pixels in card coordinates (x_card = svgX - W/2, v = H/2 - svgY), mm.
  double xMin = 0.0, xMax = 0.0, vMin = 0.0, vMax = 0.0;
  bool isGround = false;
  bool isBackdrop = false;
  bool reached = false;           // connected to ground/backdrop through folds
  bool moving = false;            // non-zero in the linkage's null space
};

// One piece of a fold line: the part of a drawn fold that separates one pair of faces.
struct FoldInfo {
  int id = -1;                    // piece index in CheckResult::folds
  int line = -1;                  // 1-based index of the drawn fold segment, in document order
  std::string elementId;          // the SVG id attribute, if any
  FoldKind kind = FoldKind::Valley;
  double v = 0.0;                 // mean sheet height of the drawn segment (mm)
  double svgY = 0.0;
  double xMin = 0.0, xMax = 0.0;  // card x range of this piece (mm)
  bool horizontal = true;
  int faceAbove = -1;             // face on the larger-v side
  int faceBelow = -1;
};

struct CheckResult {
  bool readable = false;          // false: the file could not be parsed as a card SVG at all
  bool valid = false;             // no physical error found
  bool rigid = false;             // the side-view linkage has no motion (dof == 0)
  double sheetWidth = 0.0, sheetHeight = 0.0;
  int cutLines = 0;               // drawn polylines after flattening
  int foldLines = 0;              // drawn fold segments
  std::vector<FaceInfo> faces;
  std::vector<FoldInfo> folds;
  int groundFace = -1;
  int backdropFace = -1;
  int cutOutPieces = 0;           // groups of faces not attached by folds: they fall out
  int dof = 0;
  std::vector<int> movingFaces;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};

CheckResult checkCardSvg(const std::string& svgText, const CheckOptions& options = {});
CheckResult checkCardSvgFile(const std::string& path, const CheckOptions& options = {});

// Human-readable multi-line report of a result.
std::string formatReport(const CheckResult& result);

const char* toString(Orientation orientation);
const char* toString(FoldKind kind);

}  // namespace origamic::checker
