#pragma once
// Where a model sits on the card: which model axis is up, which faces the viewer, extra rotations,
// a scale, an offset. Several models make a Scene, each with its own Placement.

#include "common/Card.h"
#include "common/Geometry.h"
#include "mesh/Mesh.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace origamic {

enum class Axis { PosX, NegX, PosY, NegY, PosZ, NegZ };

/// Parses "+y", "-z", "x" (= "+x"); nullopt for anything else.
std::optional<Axis> parseAxis(const std::string& text);
std::string axisName(Axis axis);
Vec3 axisVector(Axis axis);

struct Orientation {
    Axis up = Axis::PosY;     ///< This model axis becomes card +y (up).
    Axis front = Axis::PosZ;  ///< This model axis becomes card +z (towards the viewer).
    bool valid() const;       ///< up and front are perpendicular.
    bool operator==(const Orientation&) const = default;
};

struct Placement {
    Orientation orientation;
    Vec3 rotationDeg;          ///< Extra rotations about card x, then y, then z, after orientation.
    double scale = 0;          ///< Millimetres per model unit; 0 = fit to the card (see fitFraction).
    double fitFraction = 0.8;  ///< With scale 0: the model's height or width fills this share of the backdrop.
    Vec3 offsetMm;             ///< Added after the model is centred in x, stood on the ground and put against the backdrop.
    bool operator==(const Placement&) const = default;
};

/// The mesh is shared and read-only: a studio hands the same millions of triangles to its views and to
/// every pipeline run, and a copy of them costs more than a run.
struct SceneModel {
    SceneModel() = default;
    SceneModel(Mesh m, Placement p) : mesh(std::make_shared<const Mesh>(std::move(m))), placement(p) {}
    SceneModel(std::shared_ptr<const Mesh> m, Placement p) : mesh(std::move(m)), placement(p) {}

    std::shared_ptr<const Mesh> mesh;  ///< Never null in a scene given to the pipeline.
    Placement placement;
};

struct Scene {
    std::vector<SceneModel> models;
};

/// The matrix taking model coordinates to card coordinates (x right, y up from the ground,
/// z in front of the backdrop, millimetres). Throws ParameterError for an invalid orientation.
Mat4 modelToCard(const Mesh& mesh, const Placement& placement, const CardSpec& card);

} // namespace origamic
