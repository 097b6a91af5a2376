// Fuzz target for the .oaproj loader: loadProject, then the embedded models through sceneOf (every
// mesh reader), placement and, for small scenes, the pipeline with the project's own parameters.

#include "FuzzBodies.h"

#include "common/Error.h"
#include "project/Project.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace origamic;
    const auto path = fuzz::writeInput(std::string_view(reinterpret_cast<const char*>(data), size), ".oaproj");
    Project project;
    Scene scene;
    try {
        project = loadProject(path);
        scene = sceneOf(project, path.string());
    } catch (const InputError&) {
        return 0;  // the answer to a bad project
    }
    fuzz::exerciseScene(scene, project.params);
    return 0;
}
