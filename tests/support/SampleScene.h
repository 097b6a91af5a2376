#pragma once
// The bundled Stanford bunny as the views' tests show it: one model, seen from its side.

#include "mesh/Mesh.h"
#include "mesh/Placement.h"

#include <utility>

namespace origamic::test {

/// The bundled bunny (ORIGAMIC_SAMPLE_MODEL), +z towards the viewer: the bunny's side view.
inline Scene bunnySideScene()
{
    Scene scene;
    SceneModel model{loadMesh(ORIGAMIC_SAMPLE_MODEL), {}};
    model.placement.orientation.front = Axis::PosZ;
    scene.models.push_back(std::move(model));
    return scene;
}

} // namespace origamic::test
