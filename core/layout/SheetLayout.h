#pragma once
// The card as a sheet (thesis ch. 5, GEOMETRY.md): every sheet point belongs to one patch — the
// backdrop, the ground, a piece of a layer (vertical, at a distance d) or a connection
// (horizontal, at a height h) — or is cut away. Folds join one vertical and one horizontal patch
// on the straight line v = h − d; every other patch boundary is a cut.
//
// Sheet coordinates: x mm right of the centre line, v mm up the sheet from the central fold.
// The sheet raster has the front view's columns and H·pxPerMm rows; row 0 is the top edge
// (v = +H/2). Distances and heights are whole pixels, so every fold lies on a pixel-row boundary.

#include "common/Card.h"
#include "common/Raster.h"
#include "layers/Layers.h"

#include <string>
#include <vector>

namespace origamic {

/// The largest distance of the drawing's fitted cuts from the pixel contour (outlineOf's default).
inline constexpr double kCutFitToleranceMm = 0.25;

enum class PatchKind { Backdrop, Ground, Layer, Connection };
enum class FoldKind { Mountain, Valley };
enum class ConnectionKind { Horizontal, Vertical };  ///< By the slope of the contour it sits on (§5.1).

struct Patch {
    int id = 0;                 ///< Value in SheetLayout::sheet; 0 backdrop, 1 ground.
    PatchKind kind = PatchKind::Layer;
    int layer = 0;              ///< Layer id (PatchKind::Layer), else 0.
    int connection = -1;        ///< Index into SheetLayout::connections (PatchKind::Connection), else -1.
    double distanceMm = 0;      ///< Vertical patches: d (backdrop 0).
    double heightMm = 0;        ///< Horizontal patches: h (ground 0).
    int pixelCount = 0;
    bool vertical() const { return kind == PatchKind::Backdrop || kind == PatchKind::Layer; }
};

struct Fold {
    int verticalPatch = 0;
    int horizontalPatch = 0;
    double vMm = 0;             ///< = h − d, exactly.
    double x0Mm = 0, x1Mm = 0;  ///< Extent along the fold, x0 < x1.
    FoldKind kind = FoldKind::Valley;  ///< Valley when the vertical patch lies above the fold on the sheet.
};

struct Connection {
    int source = 0;             ///< The front layer (larger distance) whose top it leaves.
    int target = 0;             ///< The back layer it reaches, 0 = the backdrop.
    ConnectionKind kind = ConnectionKind::Horizontal;
    double heightMm = 0;        ///< h of the horizontal patch.
    double x0Mm = 0, x1Mm = 0;  ///< Extent across the card.
    double widthMm = 0;         ///< Narrowest width from bottom to top ("good connection" rule 1, §5.4).
    double score = 0;           ///< Eq. 5.7.
    double erosion = 0;         ///< Δ of eq. 5.5 (horizontal connections).
    bool reinforcement = false; ///< Added by the rigidity refinement, not by §5.2/§5.3.
};

/// Why the layout refused a candidate connection (§5.2–5.4), with the numbers its reason names: what
/// a learner is shown, in the user's language (the report keeps `text`, in English).
struct Refusal {
    enum class Reason {
        None,
        NotStraightened,        ///< Its top cannot be straightened at any height of B (§5.2).
        ErosionEverywhere,      ///< Δ > ε at every height of B (eq. 5.5): a = the last Δ, b = ε.
        EmptySegment,           ///< A vertical candidate with no border rows.
        TooShort,               ///< §5.3: the border is a mm high, the ensuring, connecting and eroding parts need b mm.
        NoRoomAtEdge,           ///< A vertical strip would leave the card.
        SourceTooNarrow,        ///< The source is not W_C = a mm wide under a vertical strip.
        TargetTooLow,           ///< The target does not reach above a vertical strip.
        TooNarrow,              ///< §5.4 rule 1: a mm wide, narrower than --min-connection = b mm.
        SheetTaken,             ///< Rule 1 (§5.2): its sheet area is another layer's or connection's.
        BreaksLayer,            ///< Rule 2 (§5.2): it would break `layer` into pieces.
        ErosionAfterNarrowing,  ///< Narrowed for rules 1 and 2, its Δ = a exceeds ε = b (eq. 5.5).
    };
    Reason reason = Reason::None;
    double a = 0, b = 0;
    int layer = 0;
    std::string text;
    bool empty() const { return reason == Reason::None; }
    void clear() { *this = {}; }
};

/// A candidate connection of §5.2–5.4 that the layout did not place.
struct RefusedConnection {
    ConnectionKind kind = ConnectionKind::Horizontal;
    int source = 0, target = 0;  ///< Layer ids; target 0 = the backdrop.
    double xMm = 0;              ///< Card x of its left end.
    bool generated = false;      ///< False: refused before it was made (a vertical border too short); true: abandoned when placed.
    Refusal why;
};

/// Per contour point scores of eqs. 5.1 and 5.2, for the layout view and teaching.
struct ContourPoint {
    int layer = 0, neighbour = 0;  ///< Layer whose contour it is, and the layer (0 = backdrop) across it.
    int x = 0, y = 0;              ///< Front-view pixel.
    double sH = 0, sV = 0;
};

struct SheetLayout {
    CardSpec card;
    LayerSet layers;                 ///< The layers laid out (after any merges of the refinement).
    LabelMap front;                  ///< Front view after connections eroded/extended layers: layer id per pixel.
    LabelMap sheet;                  ///< Patch id per sheet pixel; −1 = cut away.
    std::vector<Patch> patches;      ///< patches[i].id == i; [0] backdrop, [1] ground.
    std::vector<Fold> folds;         ///< The central fold first.
    std::vector<Connection> connections;
    std::vector<ContourPoint> contour;
    std::vector<std::string> notes;  ///< Connections abandoned and why, for the report.
    std::vector<RefusedConnection> refused;  ///< The candidates of layoutCard not placed, with their reasons.

    int sheetRows() const { return static_cast<int>(std::lround(card.heightMm * card.pxPerMm)); }
    /// v (mm) of the top boundary of sheet row r.
    double vOfRowTop(int r) const { return card.heightMm / 2 - r / card.pxPerMm; }
    /// x (mm) of the left boundary of column c.
    double xOfColumnLeft(int c) const { return c / card.pxPerMm - card.widthMm / 2; }
};

} // namespace origamic
