#pragma once
// The shape stage (thesis §4.1, paper §4): bi-level shading, remapped depth, Canny edges, pieces,
// erosion of insignificant pieces, growth into segments, user merges, per-segment depth.

#include "common/Card.h"
#include "common/Raster.h"
#include "common/Stopwatch.h"
#include "projection/Projection.h"

#include <filesystem>
#include <string>
#include <vector>

namespace origamic {

struct ShapeParams {
    Vec3 light{-0.45, 0.75, 0.5};  ///< Direction towards the light, card space; normalised before use.
    double k = 0.5;                ///< Shading threshold of eq. 4.1, in [0, 1].
    double alpha = 1.0;            ///< Depth remap offset of eq. 4.2.
    double beta = 1.0;             ///< Depth remap gain of eq. 4.2.
    double cannyHigh = 0.25;       ///< Canny high threshold (Table 4.1), share of a full-range step, [0, 1].
    double cannyLow = 0.1;         ///< Canny low threshold (Table 4.1), [0, cannyHigh].
    int erodePx = 3;               ///< Pieces that vanish under an erosion of this radius are dropped.
    /// Segments whose depths span more than this (mm) are cut along iso-depth lines this far apart,
    /// so a smooth body that no edge closes still becomes layers; 0 keeps the thesis' segments.
    double depthBandMm = 0.0;
    /// The pipeline cuts the segments at each band of autoDepthBandsMm() instead, makes each one's
    /// card and keeps the best (pipeline/Stages.h); runShapeStage itself uses depthBandMm.
    bool searchDepthBands = true;

    /// Throws ParameterError naming the first parameter outside its range.
    void validate() const;
};

/// A set of card points (x, y mm) whose segments the user merged into one. Points, not label
/// numbers, so a merge survives reruns with changed upstream parameters.
using MergeGroup = std::vector<Vec2>;

struct Segment {
    int label = 0;             ///< Value in ShapeResult::segments.
    int pixelCount = 0;
    double meanDepth = 0;      ///< Eq. 4.3: mean remapped depth C'_d over the segment.
    Vec2 anchorMm;             ///< The segment's most interior point, in card mm (for merges and labels).
    int bboxX0 = 0, bboxY0 = 0, bboxX1 = 0, bboxY1 = 0;  ///< Inclusive pixel bounds.
};

struct MergeNote {
    int group = 0;             ///< Index into the merge groups given.
    std::string message;       ///< Why (part of) the group was not applied.
};

struct ShapeResult {
    Mask shading;              ///< C_s, eq. 4.1 (1 lit, 0 dark) inside the silhouette.
    FloatMap depth;            ///< C_d: 1 at the nearest visible point, 0 at the farthest.
    float nearestMm = 0;       ///< Distance in front of the backdrop where C_d = 1 (ProjectionMaps::nearestMm).
    float farthestMm = 0;      ///< Where C_d = 0.
    FloatMap remappedDepth;    ///< C'_d, eq. 4.2.
    Mask shadingEdges;         ///< Canny on C_s.
    Mask depthEdges;           ///< Canny on C'_d.
    LabelMap pieces;           ///< Silhouette cut by both edge maps.
    int pieceCount = 0;
    int survivingPieceCount = 0;  ///< Pieces left after erosion.
    LabelMap grownSegments;    ///< Survivors grown to fill the silhouette, before depth bands.
    double depthBandMm = 0;    ///< The depth band the segments were cut with (0: the thesis' segments).
    LabelMap unmergedSegments; ///< After the depth bands (eroded and grown again), before merges.
    LabelMap segments;         ///< After the user's merges, labels 1..N.
    std::vector<Segment> segmentInfo;  ///< segmentInfo[i].label == i + 1.
    std::vector<MergeNote> mergeNotes;
    StageTimes times;
};

Mask bilevelShading(const ProjectionMaps& maps, const Vec3& light, double k);   // eq. 4.1
FloatMap depthMap(const ProjectionMaps& maps);                                   // C_d
FloatMap remapDepth(const FloatMap& depth, const Mask& coverage, double alpha, double beta);  // eq. 4.2
/// Canny on a [0, 1] image; thresholds are shares of a full 0-to-1 step. Edges only inside `coverage`.
Mask detectEdges(const FloatMap& image, const Mask& coverage, double high, double low);
Mask detectEdges(const Mask& binary, const Mask& coverage, double high, double low);
/// Connected parts of the silhouette once edge pixels are removed; returns the piece count.
int splitPieces(const Mask& coverage, const Mask& edgesA, const Mask& edgesB, LabelMap& pieces);
/// Drops pieces that vanish under an erosion of `radiusPx`, then grows the survivors until every
/// silhouette pixel belongs to exactly one segment. Returns the segment count.
int erodeAndGrow(const LabelMap& pieces, const Mask& coverage, int radiusPx, LabelMap& segments,
                 int* survivors = nullptr);
/// Cuts each segment whose depths (5th to 95th percentile) span more than `bandMm` into its
/// connected parts within bands of `bandMm`, counted from the farthest point. A piece under 1 % of
/// the silhouette, thinner than half a band, or a ring (more than 45 % of its outline on one
/// neighbouring band) rejoins that neighbour; a cap (in front of every band around it) of at least
/// 5 % of the silhouette is no ring. Returns the piece count.
int splitByDepthBands(const LabelMap& segments, const FloatMap& distanceMm, float farthestMm, double bandMm,
                      double pxPerMm, LabelMap& pieces);
/// Merges the segments under each group's points; relabels 1..N. Notes say what could not be done.
int applyMerges(const LabelMap& segments, const std::vector<MergeGroup>& groups, const CardSpec& card,
                LabelMap& merged, std::vector<MergeNote>& notes);
std::vector<Segment> describeSegments(const LabelMap& segments, const FloatMap& remappedDepth,
                                      const CardSpec& card);

/// The whole stage, with each step timed.
ShapeResult runShapeStage(const ProjectionMaps& maps, const ShapeParams& params,
                          const std::vector<MergeGroup>& merges = {});

/// Writes every intermediate (shading, depth, remapped depth, both edge maps, pieces, segments) as PNG.
void writeStageImages(const ShapeResult& result, const std::filesystem::path& dir);
/// A distinct, stable colour for a label (0 is black).
std::array<std::uint8_t, 3> labelColour(int label);

} // namespace origamic
