#pragma once
// The card opening and closing (GEOMETRY.md): the backdrop held, the ground turned about the
// central fold by the opening angle θ (0° closed flat, 90° the working pose, 180° flat open).
// Every layer stays parallel to the backdrop and every connection parallel to the ground, so
// with u_b = (0, 1, 0) up the backdrop and u_g = (0, cos θ, sin θ) out along the ground:
//
//   vertical patch at distance d:   (x, v) ↦ x·e_x + v·u_b + d·(u_b + u_g)
//   horizontal patch at height h:   (x, v) ↦ x·e_x − v·u_g + h·(u_b + u_g)
//
// At 90° these are GEOMETRY.md's v = y − d and v = h − z; at a fold v = h − d both sides give
// d·u_g + h·u_b, at every θ (the parallelogram linkage). Positions are derived from the folds;
// where folds disagree (a loop whose folds are not all at v = h − d) the hinge linkage is solved
// instead, and patches may tilt.
//
//   const CardPose pose = poseAt(layout, 45);
//   const Vec3 p = pose.pointOf(patchId, xMm, vMm);
//   if (auto hit = findCollision(layout)) report(hit->a, hit->b, hit->openingDeg);

#include "common/Geometry.h"
#include "layout/SheetLayout.h"

#include <array>
#include <optional>
#include <vector>

namespace origamic {

/// Where one patch is at one opening angle: a rigid transform of the sheet into the card.
struct PatchPose {
    /// Row-major; maps (x, v, 0) of the sheet to card (x, y, z). Columns: e_x, the direction of
    /// growing v, the printed side's normal, the image of the sheet origin.
    Mat4 sheetToCard;
    Vec3 map(double xMm, double vMm) const { return sheetToCard.transformPoint({xMm, vMm, 0}); }
    Vec3 normal() const { return sheetToCard.transformVector({0, 0, 1}); }
};

/// Distance d (vertical patches) or height h (horizontal ones) of every patch, from the folds.
struct FoldPlacement {
    std::vector<double> offsetMm; ///< By patch id: d or h.
    std::vector<bool> fromFolds;  ///< Reached from the backdrop or the ground through folds.
    double largestMismatchMm = 0; ///< Largest |v − (h − d)| over the folds; 0 when they all agree.
};

/// Propagates d = 0 (backdrop pieces) and h = 0 (ground pieces) through the folds (v = h − d);
/// patches no fold chain reaches keep their stored distanceMm / heightMm.
FoldPlacement placeFromFolds(const SheetLayout& layout);

struct CardPose {
    double openingDeg = 90;
    std::vector<PatchPose> patches; ///< By patch id.
    /// Largest distance between the two sides of a fold; ~0 unless the folds' loops cannot close.
    double foldGapMm = 0;
    bool solvedLinkage = false; ///< Folds disagreed: poses come from the solved hinge linkage.

    Vec3 pointOf(int patch, double xMm, double vMm) const;
    /// Ends of a fold, (x0, v) and (x1, v), placed with its vertical (0) or horizontal (1) patch.
    std::array<Vec3, 2> foldEnds(const Fold& fold, int side = 0) const;
};

/// Pose of every patch at `openingDeg` ∈ [0, 180]. Throws ParameterError outside that range.
CardPose poseAt(const SheetLayout& layout, double openingDeg);

/// Two patches passing through each other (their interiors cross along a line parallel to x).
struct Collision {
    int a = 0, b = 0;      ///< Patch ids, a < b.
    double openingDeg = 0; ///< First angle found (bisected between the samples).
    double xMm = 0;        ///< A column where they cross.
    double vA = 0, vB = 0; ///< Sheet v of the crossing line in a and in b.
    /// CardPose::foldGapMm there: above 0 the folds cannot all hold at this angle (the card jams),
    /// and the pose is the hinge linkage's least-squares compromise.
    double foldGapMm = 0;
};

struct CollisionParams {
    double stepDeg = 1; ///< Sampling step over (fromDeg, toDeg].
    double toDeg = 90;
    double fromDeg = 0;      ///< Also tested itself when above 0.
    double refineDeg = 0.01; ///< Bisection tolerance for the first crossing angle.
};

/// Samples the opening from fromDeg + stepDeg to toDeg (0° itself is the card pressed flat, where
/// the paper lies in layers by design) and tests every pair of patches not joined by a fold, with
/// their sheet pixels: a crossing needs both patches' material on both sides of the line where
/// their planes meet, at a common column. Resting edge on face or touching is not a crossing.
///
/// Why sampling is enough: when every fold lies at v = h − d the card point α·u_g + β·u_b
/// (+ x·e_x) can only come from sheet point (x, β − α), so no two patches meet at any θ in
/// (0°, 180°); crossings need disagreeing folds, and a crossing of two panels' interiors is an
/// open condition in θ, so it lasts an interval, which steps finer than it catch. The first hit
/// is bisected down to refineDeg. Throws ParameterError for bad parameters.
std::optional<Collision> findCollision(const SheetLayout& layout, const CollisionParams& params = {});

/// Whether patches a and b cross at this pose (same test as findCollision, one angle, one pair).
std::optional<Collision> crossingAt(const SheetLayout& layout, const CardPose& pose, int a, int b);

} // namespace origamic
