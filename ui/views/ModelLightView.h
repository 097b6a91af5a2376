#pragma once
// The model & light view: the placed model seen from the card's front (orthographic, looking along
// -z at the backdrop), the bi-level shading n.l >= k previewed live, a draggable light handle, and
// numeric fields for the model rotation, the light direction and k.

#include "common/Card.h"
#include "common/Geometry.h"
#include "mesh/Mesh.h"
#include "mesh/Placement.h"

#include <QColor>
#include <QWidget>

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace origamic::ui {

class VtkOpenGLWidget;

/// What the view shows: a mesh in model units and where it sits on the card.
struct ModelLightScene {
    /// Positions, triangles and per-vertex normals (computed on a copy when missing). Shared, not
    /// copied: a scene set again with the same mesh keeps the picture's triangles.
    std::shared_ptr<const Mesh> mesh;
    /// Drawn instead of `mesh` when set (a lighter copy of it); the placement is still computed from `mesh`.
    std::shared_ptr<const Mesh> drawn;
    /// Drawn instead while a mouse drag moves the light or the model, when set (a coarser copy still):
    /// the finer picture comes back when the button is released.
    std::shared_ptr<const Mesh> dragged;
    CardSpec card;
    /// Used when modelToCard is empty: the view re-places the model with core's modelToCard on every
    /// rotation, exactly as the pipeline does. Its rotationDeg is the view's starting rotation.
    Placement placement;
    /// A fixed row-major model-to-card matrix instead of `placement`; the view's rotation then turns
    /// the model about its own centre on top of it.
    std::optional<Mat4> modelToCard;
    /// One of the scene's other models, already placed, shaded by the same light and k.
    struct Other {
        std::shared_ptr<const Mesh> mesh;  ///< the model or its lighter copy
        Mat4 toCard;
        std::shared_ptr<const Mesh> dragged = nullptr;  ///< drawn during a drag, when set
        bool operator==(const Other&) const = default;
    };
    std::vector<Other> context;

    bool operator==(const ModelLightScene&) const = default;
};

class ModelLightView : public QWidget {
    Q_OBJECT

public:
    explicit ModelLightView(QWidget* parent = nullptr);
    ~ModelLightView() override;

    void setScene(const ModelLightScene& scene);

    Vec3 rotation() const;     ///< Degrees about card x, then y, then z.
    Vec3 light() const;        ///< Unit direction towards the light, card space.
    double threshold() const;  ///< k of n.l >= k.
    Mat4 currentModelToCard() const;
    /// Triangles drawn now, the other models' included: fewer while a drag draws the coarser copies.
    std::size_t drawnTriangles() const;

    VtkOpenGLWidget* vtkWidget() const;

    /// The two shading colours, so screenshots can be checked.
    static QColor litColor();
    static QColor darkColor();

public slots:
    void setRotation(double xDeg, double yDeg, double zDeg);
    /// Any non-zero vector; it is normalised. A zero vector is ignored.
    void setLight(double x, double y, double z);
    void setThreshold(double k);
    /// When on, a plain left drag moves the light instead of rotating the model.
    void setLightDragMode(bool on);

signals:
    void rotationChanged(double xDeg, double yDeg, double zDeg);
    void lightChanged(double x, double y, double z);
    void thresholdChanged(double k);
    /// A right-button drag asks to move the model by (dx, dy) card mm since the last report.
    void moveDragged(double dxMm, double dyMm);
    /// The wheel asks to move the model along z (towards the viewer when positive) by dz card mm.
    void depthMoved(double dzMm);

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace origamic::ui
