#pragma once
// Where the tests find the bundled sample and the unpacked libcgal-demo meshes.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace origamic::test {

inline std::filesystem::path sampleModel() { return ORIGAMIC_SAMPLE_MODEL; }

/// A libcgal-demo mesh by file name ("cow.off"); the set-up script unpacks them at configure time.
inline std::filesystem::path cgalMesh(const std::string& name)
{
    const char* env = std::getenv("ORIGAMIC_TEST_MESH_DIR");
    return std::filesystem::path(env ? env : ORIGAMIC_TEST_MESH_DIR) / name;
}

/// The small broken meshes kept under tests/core/mesh/broken, each once a crash of a reader.
inline std::filesystem::path brokenMeshDir() { return ORIGAMIC_BROKEN_MESH_DIR; }

inline std::filesystem::path cliProgram() { return ORIGAMIC_CLI; }

} // namespace origamic::test
