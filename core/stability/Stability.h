#pragma once
// Stability two ways: the thesis' three rules (§3.2 / paper §3.2), shown to learners rule by rule,
// and the physical test of GEOMETRY.md — first-order rigidity of the side-view hinge linkage with
// the ground and the backdrop held — which decides.

#include "layout/SheetLayout.h"

#include <array>
#include <string>
#include <vector>

namespace origamic {

/// A fold seen from the side: patches `a` and `b` pinned at (z = d of the vertical one, y = h of the horizontal one).
struct Hinge {
    int a = 0, b = 0;
    double z = 0, y = 0;
};

struct LinkageResult {
    int freePatches = 0;           ///< Columns / 3.
    int constraintRows = 0;        ///< Two per distinct hinge point.
    int rank = 0;
    int degreesOfFreedom = 0;      ///< 3·free − rank.
    std::vector<int> moving;       ///< Patches with non-zero motion in some mode, ascending.
    /// Basis of the motions: for each mode, (dz, dy, dθ) per patch id (fixed patches all zero).
    std::vector<std::vector<std::array<double, 3>>> modes;
    /// mm the side-view points were divided by; each mode has unit norm in (dz, dy, dθ·lengthScaleMm).
    double lengthScaleMm = 1;
    bool rigid() const { return degreesOfFreedom == 0; }
};

/// Hinges with the same unordered patch pair and the same side-view point (within 1e-9 mm) kept
/// once, in first-seen order: several folds of one pair at one point pin the same bars once.
std::vector<Hinge> distinctHinges(const std::vector<Hinge>& hinges);

/// Builds the constraint matrix (2 rows per distinct hinge point, 3 columns per free patch) and
/// finds its rank and null space (SVD, relative tolerance). `fixed` patches do not move; hinges
/// between two fixed patches add no rows. Bars proven rigid together (two pins, triangles) are
/// merged before the SVD, which changes neither the rank nor the span of the modes, only the cost.
LinkageResult analyseLinkage(int patchCount, const std::vector<int>& fixed, const std::vector<Hinge>& hinges);

enum class PaperRule {
    None = 0,
    GroundAndBackdrop = 1,          ///< Rule 1: connected with both ground and backdrop.
    GroundOrBackdropAndStable = 2,  ///< Rule 2: with ground or backdrop, and with a stable layer.
    TwoStableLayers = 3,            ///< Rule 3: with at least two different stable layers.
};

struct LayerStability {
    int layer = 0;
    PaperRule paperRule = PaperRule::None;  ///< The rule that made it stable (first to apply), or None.
    bool paperStable = false;
    bool rigid = false;                     ///< By the linkage: none of its patches moves.
    std::vector<int> movingPatches;         ///< Its patches (and connections holding it) that move.
    std::string reason;                     ///< One sentence: why rigid or why not; notes a disagreement.
    bool disagrees() const { return paperStable != rigid; }
};

struct StabilityReport {
    std::vector<LayerStability> layers;  ///< One per layer id, ascending.
    LinkageResult linkage;
    bool paperStable = false;            ///< All layers stable by the rules.
    bool rigid = false;                  ///< The whole card is rigid: this decides.
};

/// Hinges of a layout: one per fold, deduplicated per patch pair and side-view point.
std::vector<Hinge> hingesOf(const SheetLayout& layout);

StabilityReport assessStability(const SheetLayout& layout);

} // namespace origamic
