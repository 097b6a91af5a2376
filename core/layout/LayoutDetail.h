#pragma once
// Internals of layout generation (thesis ch. 5) shared by Contours.cpp, Connections.cpp and
// Layout.cpp, and exposed so tests can check each step against hand counts.

#include "layout/Layout.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace origamic::layout_detail {

/// Where the neighbouring label lies, seen from the contour pixel (bit set).
enum Side : std::uint8_t { Up = 1, Down = 2, Left = 4, Right = 8 };

/// One contour point (a layer pixel and one distinct 4-neighbour label) with its scores.
struct ContourSample {
    ContourPoint point;
    std::uint8_t sides = 0;  ///< Sides on which `point.neighbour` touches the pixel.
    double slope = 0;        ///< |slope| of the contour fitted through the ±3 px window.
};

/// Contour points of every layer, in pixel order, scored by eqs. 5.1 and 5.2.
std::vector<ContourSample> scoreContours(const LabelMap& front, const LayoutParams& params);

/// A connecting segment grown from a seed (eqs. 5.3, 5.4).
struct ContourSegment {
    int layer = 0, neighbour = 0;
    ConnectionKind kind = ConnectionKind::Horizontal;  ///< By the higher summed score.
    std::vector<int> points;  ///< Indices into the samples.
    double sumH = 0, sumV = 0;
};

/// Seed-and-grow over 8-connected contour points of one layer with one neighbour (eqs. 5.3, 5.4).
std::vector<ContourSegment> growSegments(const std::vector<ContourSample>& samples, int width, int height);

/// One front-view pixel change a connection needs.
struct PixelEdit {
    int x = 0, y = 0, label = 0, previous = 0;
};

/// Pixel geometry of a connection as rebuildSheet reads it.
struct ConnectionPx {
    int source = 0, hPx = 0, c0 = 0, c1 = 0;
};

/// A connection ready to be put on the layout: its record, its columns and its front edits.
struct Candidate {
    Connection con;
    int c0 = 0, c1 = 0, hPx = 0;
    int extendIndex = -1;  ///< ≥ 0: widens layout.connections[extendIndex] instead of adding one.
    std::vector<PixelEdit> edits;
};

/// Working state of one layout: distances in pixels, the claim order, thresholds.
struct Context {
    SheetLayout* layout = nullptr;
    const LayoutParams* params = nullptr;
    int width = 0, frontRows = 0, sheetRows = 0;
    double pxPerMm = 1;
    std::vector<int> dpx;    ///< Distance in pixels by layer id; [0] = backdrop = 0.
    std::vector<int> order;  ///< Claim order by layer id (front first, then id), as rebuildSheet.
    int bandPx = 1;          ///< 2κ/3 in pixels (§5.2 sub-segment height).
    int minPx = 1;           ///< minConnectionMm in pixels.
    /// Per layer id, a box (x0, y0, x1, y1 inclusive) holding all its front pixels, filled on first
    /// use and grown by commit(): a superset, so flood fills need not scan the whole front view.
    mutable std::vector<std::array<int, 4>> boxes;
    /// Per layer id, its pieces by countPieces (−1: not counted yet), kept until commit() changes
    /// one of its pixels: most candidates are tried and refused against the same front view.
    mutable std::vector<int> pieces;
    int distance(int id) const { return id <= 0 ? 0 : dpx[static_cast<std::size_t>(id)]; }
    int toPx(double mm) const;
    double toMm(int px) const { return px / pxPerMm; }
};

Context makeContext(SheetLayout& layout, const LayoutParams& params);

/// Per label 1..labels of `f`, the box (x0, y0, x1, y1 inclusive) of its pixels, {width, height, −1, −1}
/// where it has none; [0] unused. One pass by runs of one label (a run's ends are all a box needs).
std::vector<std::array<int, 4>> labelBoxes(const LabelMap& f, std::size_t labels);

/// Straightens the source/far-end boundary of column `c` at height hPx (§5.2): finds the source's
/// top within ±band rows of h, appends the edits, returns false when the column cannot be made.
/// `eaten` grows by the source pixels removed; `farEnd` gets the label just above h afterwards.
bool straightenColumn(const Context& ctx, int c, int source, int hPx, int band, bool backdropOnly,
                      std::vector<PixelEdit>& edits, int& eaten, int& farEnd);

/// Δ of eq. 5.5 for a straightened strip: source pixels eaten per base column, or −1 if some
/// column in [c0, c1) cannot be straightened at hPx.
double erosionScore(const Context& ctx, int source, int hPx, int c0, int c1);

/// Columns of `cand` whose sheet cells are free and leave every placed connection its cells
/// (rule 1 of §5.2, simulated per column exactly as rebuildSheet claims).
std::vector<bool> freeColumns(const Context& ctx, const Candidate& cand);

/// True when applying `edits` splits a layer (4-connected) into more pieces (rule 2, §5.4).
bool breaksALayer(const Context& ctx, const std::vector<PixelEdit>& edits, int* broken = nullptr);

/// Puts a candidate on the layout: front edits, then the connection added or widened.
void commit(Context& ctx, const Candidate& cand);

/// Horizontal candidate over columns [c0, c1) of `source` with the source's top within rows
/// [minRow, maxRow] (§5.2): chooses h from the bottom of B upwards until Δ ≤ ε, extends the base.
/// Empty `why` on success; otherwise the reason it was abandoned.
Candidate horizontalCandidate(const Context& ctx, int source, int target, int c0, int c1, int minRow, int maxRow,
                              Refusal& why);

/// Vertical candidate (§5.3, eq. 5.6) from a segment whose neighbour `target` lies on `side`.
Candidate verticalCandidate(const Context& ctx, int source, int target, std::uint8_t side,
                            const std::vector<std::pair<int, int>>& borderRows, Refusal& why);

/// Tries rules 1 and 2 and the width rule on `cand`, narrowing it when allowed; commits it and
/// returns true, or fills `why`.
bool place(Context& ctx, Candidate cand, bool mayNarrow, Refusal& why);

/// Widens connection `index` outward (dir −1 left, +1 right) along its source's top at the same
/// h; with `toBackdrop` only over columns whose far end is its target or the backdrop, and only
/// when at least minConnection of backdrop is reached. True when it changed the layout.
bool extendConnection(Context& ctx, int index, int dir, bool toBackdrop, std::string& why);

/// rebuildSheet without repeating its "had no room" notes from earlier rebuilds.
void rebuild(SheetLayout& layout);

/// Narrowest width (mm) of each connection on the sheet: its narrowest run of columns (§5.4 rule 1).
std::vector<double> sheetWidthsMm(const SheetLayout& layout);

std::string layerName(int id);

} // namespace origamic::layout_detail
