// Fuzz target for one mesh format (ORIGAMIC_FUZZ_EXTENSION, set per target by CMakeLists.txt): our
// pre-validation and the reader behind it, then placement and, for small meshes, the whole pipeline.

#include "FuzzBodies.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::string extension = ORIGAMIC_FUZZ_EXTENSION;
    // One target for both glTF forms: the GLB container is told by its magic, as users name files.
    if (extension == ".gltf" && bytes.substr(0, 4) == "glTF") extension = ".glb";
    origamic::fuzz::exerciseMeshFile(bytes, extension);
    return 0;
}
