#pragma once
// What every fuzz target does with an input once it is read: the stages after the one fuzzed, so a
// file that loads cannot crash a later stage. Shared by the libFuzzer executables and the plain
// replay programs the normal test suite runs (README.md beside this file).

#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace origamic::fuzz {

/// Meshes up to this many triangles also go through the whole pipeline (at 0.5 to 1 px/mm).
inline constexpr std::size_t pipelineTriangleLimit = 5000;

/// Writes `bytes` to "input<extension>" in a folder private to this process (made once, reused)
/// and returns its path: the readers, VTK's included, want a path.
std::filesystem::path writeInput(std::string_view bytes, const std::string& extension);

/// Reads `bytes` as a model file with `extension` (".obj", ...), then places the mesh and, when it is
/// small, runs the pipeline. An InputError is the expected answer to a bad file; anything else escapes.
void exerciseMeshFile(std::string_view bytes, const std::string& extension);

/// Places every model of `scene` and, when the scene is small, runs the pipeline with `params` at a coarse
/// resolution (at most 1 px/mm, about 75 pixels across) and at most 10 refinement rounds.
void exerciseScene(const Scene& scene, PipelineParams params);

} // namespace origamic::fuzz
