#pragma once
// Layout generation (thesis ch. 5): layers onto the sheet, contours scored (eqs. 5.1, 5.2),
// connecting segments grown (5.3, 5.4), horizontal (§5.2) and vertical (§5.3) connections,
// placed best first (§5.4, eq. 5.7).

#include "layout/SheetLayout.h"

#include <array>
#include <functional>

namespace origamic {

struct LayoutParams {
    double delta11 = 0.05, delta12 = 1.0;  ///< Eq. 5.1: S_H = (1/|slope| + δ11)·δ12.
    double delta21 = 0.05, delta22 = 1.0;  ///< Eq. 5.2: S_V = (|slope| + δ21)·δ22.
    double epsilon = 0.6;        ///< Eq. 5.5: largest erosion Δ (pixels of source eaten per base pixel).
    double minConnectionMm = 3;  ///< "Good connection" rule 1 (§5.4): narrowest width, mm.
    double verticalWidthMm = 4;  ///< W_C of §5.3 / eq. 5.6, mm.
    double nu = 1.0;             ///< ν of eq. 5.7, weighs horizontal against vertical scores.
    void validate() const;       ///< Throws ParameterError naming the option.
    bool operator==(const LayoutParams&) const = default;
};

/// Puts `layers` on the sheet (front layers claim first), generates and places connections,
/// and derives patches and folds. The result obeys GEOMETRY.md; its rigidity is checked apart.
SheetLayout layoutCard(const LayerSet& layers, const LayoutParams& params);

/// Tries to make layer `layer` rigid by adding or widening connections (e.g. a horizontal strip
/// from a rigid front layer that also reaches the backdrop); true when it changed the layout.
bool reinforceLayer(SheetLayout& layout, int layer, const LayoutParams& params);

/// Each layer's box in the front view (x0, y0, x1, y1 by layer id; [0] unused): a caller trying
/// several strips on one front view finds it once and passes it to each (`boxes` below).
using LayerBoxes = std::vector<std::array<int, 4>>;
LayerBoxes frontBoxes(const SheetLayout& layout);

/// The front-view pixels a strip is about to paint: in each column x of [x0, x1), its bottom need[x] rows.
struct StripArea {
    int x0 = 0, x1 = 0;
    const std::vector<int>* need = nullptr;
};
/// Called just before a strip paints the front view, for a caller's undo (only those pixels change).
using BeforeStrip = std::function<void(const StripArea&)>;

/// Stands floating layer `layer` on the ground: a strip of the layer (at its own distance), at
/// least --min-connection wide, from its bottom straight down to the ground through empty front
/// view, where the strip is shortest. A layer on the ground with a connection back to the backdrop
/// is rigid (GEOMETRY.md). True when it changed the layout (rigidity is checked apart); connection
/// widths are not updated (updateConnectionWidths).
bool addGroundStrip(SheetLayout& layout, int layer, const LayoutParams& params,
                    const BeforeStrip& beforeChange = {}, const LayerBoxes* boxes = nullptr);
/// True when addGroundStrip would find room for the strip (it changes nothing).
bool groundStripFits(const SheetLayout& layout, int layer, const LayoutParams& params);

/// A support strip (GEOMETRY.md): like addGroundStrip, but the strip may pass in front of deeper
/// layers, hiding a column of them; it takes the column that hides least and leaves every layer it
/// crosses in one piece. With `splitIndex` ≥ 0 it takes instead the splitIndex-th least hiding
/// column that does split a layer (the linkage must then find every piece held). Returns the
/// front-view pixels hidden (0: through empty view), or −1 with `why` when no column qualifies
/// (nothing changed).
/// `beforeChange`, when given, is called just before the layout changes (for a caller's undo).
int addSupportStrip(SheetLayout& layout, int layer, const LayoutParams& params, std::string& why, int splitIndex = -1,
                    const BeforeStrip& beforeChange = {}, const LayerBoxes* boxes = nullptr);

/// A strip the user chose (GEOMETRY.md's support strip): the column nearest card x `xMm` that can
/// run from `layer` down to the ground, in front of deeper layers or through empty view; it may
/// split a layer (the linkage judges). Returns the pixels hidden, or −1 with `why` (nothing changed).
int addStripAt(SheetLayout& layout, int layer, const LayoutParams& params, double xMm, std::string& why,
               const BeforeStrip& beforeChange = {});

/// Sets each connection's widthMm to its narrowest run of columns on the sheet (§5.4 rule 1); the
/// strips above leave that to their caller, which may try several before it keeps one.
void updateConnectionWidths(SheetLayout& layout);

/// Rebuilds sheet, patches and folds from layout.front and layout.connections.
void rebuildSheet(SheetLayout& layout);

/// A vertical face too thin to draw between two folds: in some sheet column a run of one vertical
/// patch with a fold above and a fold below, shorter than kCutFitToleranceMm (a cut fitted beside it
/// may stray across its whole height, and no hand creases two folds that close).
struct ThinFace {
    int patch = 0;                 ///< The vertical patch.
    int above = 0, below = 0;      ///< The horizontal patches folded to it above and below on the sheet.
    double heightMm = 0;
    double xMm = 0;                ///< The left edge of its first such column.
};
/// One per pair of such folds, in the folds' order.
std::vector<ThinFace> thinFaces(const SheetLayout& layout);
/// "layer 5's face between connections 2 and 0 is 0.1 mm tall: too thin to fold".
std::string describeThinFace(const SheetLayout& layout, const ThinFace& face);

} // namespace origamic
