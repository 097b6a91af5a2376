#pragma once
// A lighter copy of a mesh for drawing it: vertex clustering on a uniform grid (Rossignac and Borrel,
// 1993). A view a few hundred pixels high shows millions of triangles no better than a few hundred
// thousand, while building its GPU arrays grows with every triangle; the pipeline keeps the full mesh.

#include "mesh/Mesh.h"

#include <cstddef>

namespace origamic {

/// A copy of `mesh` when it has at most `maxTriangles`; otherwise its vertices merged per cell of the
/// coarsest cubic grid found that keeps at most `maxTriangles`, each at the mean of its vertices, with
/// the mean of their normals. A triangle whose corners fall in fewer than three cells is dropped, and
/// so is a repeat of one already kept (the same corners in the same turn).
Mesh clusterVertices(const Mesh& mesh, std::size_t maxTriangles);

} // namespace origamic
