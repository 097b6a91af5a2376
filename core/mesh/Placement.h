#pragma once
// Where a model sits on the card: which model axis is up, which faces the viewer, extra rotations,
// a scale, an offset. Several models make a Scene, each with its own Placement.

#include "common/Card.h"
#include "common/Geometry.h"
#include "mesh/Mesh.h"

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
};

struct Placement {
    Orientation orientation;
    Vec3 rotationDeg;          ///< Extra rotations about card x, then y, then z, after orientation.
    double scale = 0;          ///< Millimetres per model unit; 0 = fit to the card (see fitFraction).
    double fitFraction = 0.8;  ///< With scale 0: the model's height or width fills this share of the backdrop.
    Vec3 offsetMm;             ///< Added after the model is centred in x, stood on the ground and put against the backdrop.
};

struct SceneModel {
    Mesh mesh;
    Placement placement;
};

struct Scene {
    std::vector<SceneModel> models;
};

/// The matrix taking model coordinates to card coordinates (x right, y up from the ground,
/// z in front of the backdrop, millimetres). Throws ParameterError for an invalid orientation.
Mat4 modelToCard(const Mesh& mesh, const Placement& placement, const CardSpec& card);

} // namespace origamic
