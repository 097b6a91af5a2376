#pragma once
// Orthographic front view of a scene (thesis §4.1): for every pixel the visible surface's distance
// in front of the backdrop, its normal and which model it belongs to. A deterministic CPU
// rasterizer, so the pipeline runs headless (CLI, CI) with no OpenGL.

#include "common/Card.h"
#include "common/Raster.h"
#include "mesh/Placement.h"

#include <array>
#include <cstdint>

namespace origamic {

struct ProjectionMaps {
    CardSpec card;
    Mask coverage;                           ///< 1 where a model is visible (the silhouette).
    FloatMap distanceMm;                     ///< z of the visible surface (mm in front of the backdrop); 0 outside.
    Raster<std::array<float, 3>> normals;    ///< Unit card-space normal turned towards the viewer; 0 outside.
    Raster<std::int16_t> modelIndex;         ///< Index into Scene::models; -1 outside.
    float nearestMm = 0;                     ///< Largest z over the silhouette.
    float farthestMm = 0;                    ///< Smallest z over the silhouette.
    std::vector<Mat4> modelToCard;           ///< The transform used for each model.
};

/// Rasterizes every model of `scene` with its placement into the card's front view.
ProjectionMaps project(const Scene& scene, const CardSpec& card);

} // namespace origamic
