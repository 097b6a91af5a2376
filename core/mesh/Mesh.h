#pragma once
// A triangle mesh as read from a file: positions, triangles, per-vertex normals, and what the
// reader had to repair. Model units are whatever the file uses; Placement scales them to the card.

#include "common/Geometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace origamic {

struct MeshLoadReport {
    std::string format;                 ///< "obj", "ply", "stl", "off", "gltf".
    std::size_t polygonsRead = 0;       ///< Faces as declared in the file (any vertex count).
    std::size_t polygonsTriangulated = 0;  ///< Faces with more than three corners, fanned into triangles.
    std::size_t degenerateSkipped = 0;  ///< Triangles with repeated corners or zero area, dropped.
    std::size_t linesOrPointsSkipped = 0;  ///< Line and point cells, which have no area.
};

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< Counter-clockwise seen from outside.
    std::vector<Vec3> normals;                            ///< One per position, unit length.
    std::string name;                                     ///< File stem, for messages.
    MeshLoadReport report;
    /// Watertight and oriented outwards (every directed edge once, positive volume): back faces
    /// can never be seen, so the projection skips them. Set by loadMesh or updateClosed().
    bool closedOutward = false;

    /// Recomputes closedOutward from the triangles.
    void updateClosed();
    /// Axis-aligned bounds of the positions; {min, max}.
    std::array<Vec3, 2> bounds() const;
    /// Recomputes area-weighted vertex normals from the triangles.
    void computeNormals();
};

/// Reads OBJ, PLY (ascii/binary), STL (ascii/binary), OFF (incl. COFF/NOFF) and glTF/GLB.
/// Polygons are triangulated, degenerate triangles skipped and counted, normals computed.
/// Throws InputError naming the file, the line or element, and the fault: missing or empty file,
/// unknown format, truncated or garbage data, out-of-range indices, NaN/Inf coordinates, absurd
/// declared counts, no triangles left.
Mesh loadMesh(const std::filesystem::path& path);

/// The extensions loadMesh understands, lower case with the dot (".obj", ...).
const std::vector<std::string>& supportedMeshExtensions();

} // namespace origamic
