#pragma once
// The bundled Stanford bunny as the views' tests show it: one model, seen from its side.

#include "mesh/Mesh.h"
#include "mesh/Placement.h"
#include "pipeline/Pipeline.h"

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

/// Default parameters with the thesis' segments alone in the thesis' ranks (no search): the views'
/// fixtures name layers of that card, and the search is tested on its own (DepthBandSearch).
inline PipelineParams oneCutParams()
{
    PipelineParams params;
    params.shape.searchDepthBands = false;
    params.layers.searchDepthModes = false;
    return params;
}

} // namespace origamic::test
