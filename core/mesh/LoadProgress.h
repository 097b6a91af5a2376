#pragma once
// Loading a mesh with progress and a way to stop it, for a program that reads big models on a worker
// thread and offers Cancel (the studio). Without a callback it is loadMesh(path) of mesh/Mesh.h.
//
//     std::atomic<bool> stop{false};
//     const Mesh mesh = loadMesh("big.ply", [&](double done) { bar = done; return !stop; });

#include "mesh/Mesh.h"

#include <filesystem>
#include <functional>
#include <stdexcept>

namespace origamic {

/// Told how far a load has come, from 0 to 1 and never back; returns false to stop the load.
/// Called on the loading thread every few thousand elements, so it must be cheap.
using LoadProgress = std::function<bool(double done)>;

/// Thrown by a load whose LoadProgress returned false; nothing the load made is kept.
class LoadCancelled : public std::runtime_error {
public:
    LoadCancelled() : std::runtime_error("the load was cancelled") {}
};

/// loadMesh(path) telling `progress` as it reads the file, parses it and builds the mesh. The OFF reader
/// and the mesh builder report as they go; VTK's readers (OBJ, PLY, STL, glTF) pass on what VTK reports,
/// which may be their start and end only, and a stop takes effect when the reader looks or after it.
/// Throws LoadCancelled once `progress` returned false, else as loadMesh(path).
Mesh loadMesh(const std::filesystem::path& path, const LoadProgress& progress);

} // namespace origamic
