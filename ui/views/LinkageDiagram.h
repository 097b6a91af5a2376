#pragma once
// The side view (z, y) of one card layer's linkage (GEOMETRY.md, "Stability is rigidity"): the
// fixed ground and backdrop, the layer's vertical bars at their distance, the connections hinged
// to them as horizontal bars at their height, what it stands on, the hinges at the folds' (d, h),
// and the two-bar chain that holds it highlighted. It can play the layer's first-order motion
// before its repair and after it. Built once per selection (SideView); a paint only draws it.

#include "locale/Lengths.h"
#include "pipeline/Pipeline.h"

#include <QTimer>
#include <QWidget>

#include <array>
#include <vector>

namespace origamic::ui {

/// How far a patch reaches in the side view: a vertical patch's y, a horizontal patch's z (mm).
struct PatchSpan {
    double lo = 0, hi = 0;
    bool onSheet = false;
};

/// Side-view spans of every patch of `layout`, from its sheet pixels (v = y − d, v = h − z); one pass.
std::vector<PatchSpan> patchSpans(const SheetLayout& layout);

/// One card layer's linkage in the side view, in mm.
struct SideView {
    enum class Role {
        Layer,      ///< A vertical patch of the layer.
        Connection, ///< A horizontal patch hinged to it: its own connection, or the shelf it stands on.
        Support,    ///< A vertical patch of another layer at the far end of one of those connections.
    };
    struct Bar {
        int patch = 0;
        Role role = Role::Layer;
        bool vertical = true;
        double z0 = 0, y0 = 0, z1 = 0, y1 = 0; ///< Ends: z0 == z1 for a vertical bar, y0 == y1 for a horizontal one.
        bool chain = false;                    ///< Part of the two-bar chain that holds the layer.
    };
    struct Pin {
        int a = 0, b = 0; ///< The fold's vertical and horizontal patch.
        double z = 0, y = 0;
    };
    /// A motion of the drawn patches: (dz, dy, dθ) per patch id (first-order, unit size).
    using Motion = std::vector<std::array<double, 3>>;

    int layer = 0; ///< Card layer.
    std::vector<Bar> bars;
    std::vector<Pin> pins; ///< Hinges among the drawn patches and the fixed ground and backdrop.
    /// The chain: the layer's bar, the bar it stands on (ground = patch 1, or a shelf) and the
    /// connection whose far end is pinned to something rigid and vertical (0 = the backdrop).
    bool chainFound = false;
    int chainBar = -1, chainConnection = -1, standsOn = -1, reaches = -1; ///< Patch ids.
    int reachesLayer = 0; ///< The layer `reaches` belongs to, 0 = the backdrop.
    double distanceMm = 0, footMm = 0, topMm = 0; ///< The layer's d, the chain's foot and top hinge heights.
    double reachesDistanceMm = 0;
    /// Shelf: the height of the shelf and the distance of the shoulder's other vertical (−1 = none).
    double shelfHeightMm = 0, shelfDistanceMm = 0, shoulderDistanceMm = -1;
    int shoulderLayer = 0; ///< The layer the shoulder folds into, 0 = the backdrop.
    /// Motions: without the repair's hinges (before) and in the final card (after); empty when nothing moves.
    Motion before, after;
    std::vector<int> repairPatches;  ///< The patches whose hinges make the repair (strip, shelf, reinforcement).
    std::vector<int> removedPatches; ///< Connections the repair added: not there before it (drawn dashed then).
};

/// Builds the side view of `cardLayer` from the final layout (patches, folds, connections), its
/// patches' spans, its hold and the final linkage; analyses the linkage without the repair once.
SideView sideViewOf(const SheetLayout& layout, const std::vector<PatchSpan>& spans, const LayerHold& hold,
                    const StabilityReport& stability);

class LinkageDiagram : public QWidget {
    Q_OBJECT

public:
    enum class Playing { None, Before, After };

    explicit LinkageDiagram(QWidget* parent = nullptr);

    void setView(SideView view);
    void clear();
    const SideView& view() const { return view_; }
    void setLengthUnit(LengthUnit unit);

    /// Plays a motion (None stops). A motion that is empty plays as a still picture.
    void play(Playing what);
    Playing playing() const { return playing_; }
    /// Patches that move in the motion playing now (empty when still).
    std::vector<int> movingPatches() const;
    /// The largest displacement drawn now, in mm (0 when still or at the motion's rest phase).
    double displacementMm() const;

    static QColor chainColour();

    QSize sizeHint() const override { return {420, 260}; }
    QSize minimumSizeHint() const override { return {300, 200}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    const SideView::Motion* motion() const;
    QPointF moved(int patch, double z, double y) const; ///< (z, y) displaced by the motion now, in mm.
    bool removed(int patch) const;                       ///< Not part of the linkage playing now.

    SideView view_;
    LengthUnit unit_ = LengthUnit::Millimetres;
    Playing playing_ = Playing::None;
    double phase_ = 0;
    double amplitudeMm_ = 0; ///< Scale of the motion drawn: the layer's largest point moves this far.
    double zMax_ = 1, yMax_ = 1;
    QTimer timer_;
};

} // namespace origamic::ui
