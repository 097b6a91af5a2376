#pragma once
// A triangle mesh as read from a file: positions, triangles, per-vertex normals, and what the
// reader had to repair. Model units are whatever the file uses; Placement scales them to the card.

#include "common/Geometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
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

/// A model file held in memory, e.g. the copy a project file embeds.
struct MeshFile {
    std::string name;   ///< File name with extension ("bunny.obj"): the extension picks the reader; named in errors.
    std::string bytes;  ///< The whole file.
    /// Files a glTF names by relative uri (external buffers and images), keyed by that uri, so the
    /// copy stands alone. Empty for every other format.
    std::map<std::string, std::string> companions;
};

/// Reads `path` and, for glTF/GLB, the external files it names by relative uri. Throws InputError
/// naming the file (missing, unreadable, a companion that cannot be read or escapes the folder).
MeshFile readMeshFile(const std::filesystem::path& path);

/// loadMesh for a file held in memory: writes it and its companions to a private temporary folder,
/// reads it there and removes the folder. Errors name `file.name`, not the temporary path;
/// the mesh's name is the stem of `file.name`.
Mesh loadMeshFromBytes(const MeshFile& file);

/// The extensions loadMesh understands, lower case with the dot (".obj", ...).
const std::vector<std::string>& supportedMeshExtensions();

} // namespace origamic
