#include "FuzzBodies.h"

#include "common/Error.h"
#include "mesh/Placement.h"
#include "pipeline/Stages.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace origamic::fuzz {

namespace {

const std::filesystem::path& privateFolder()
{
    static const std::filesystem::path folder = [] {
        std::string pattern = (std::filesystem::temp_directory_path() / "origamic-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a folder for the fuzz input");
        // Removed at exit so replays under CTest leave nothing behind.
        static const std::filesystem::path made = pattern;
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(made, ec);
        });
        return made;
    }();
    return folder;
}

} // namespace

std::filesystem::path writeInput(std::string_view bytes, const std::string& extension)
{
    const std::filesystem::path path = privateFolder() / ("input" + extension);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the fuzz input " + path.string());
    return path;
}

void exerciseScene(const Scene& scene, PipelineParams params)
{
    std::size_t triangles = 0;
    for (const SceneModel& m : scene.models) {
        const Mat4 toCard = modelToCard(*m.mesh, m.placement, params.card);
        (void)toCard;
        triangles += m.mesh->triangles.size();
    }
    if (scene.models.empty() || triangles > pipelineTriangleLimit) return;
    // A coarse raster (at most about 75 x 50 pixels for the default card) and a few refinement rounds:
    // every stage runs, and an input takes milliseconds, not the seconds a real card may take.
    params.card.pxPerMm = std::clamp(75 / params.card.widthMm, 0.5, 1.0);
    params.maxRefinements = std::min(params.maxRefinements, 10);
    // One cut in one quantization, not the default searches' ten cards (a sanitized input would take
    // seconds): which cut and mode follows the input's size, so the inputs between them reach every
    // one; the searches' own loops are the normal suite's (DepthBandSearch, DepthModeSearch).
    if (params.shape.searchDepthBands) {
        params.shape.searchDepthBands = false;
        params.shape.depthBandMm = autoDepthBandsMm()[triangles % autoDepthBandsMm().size()];
    }
    if (params.layers.searchDepthModes) {
        params.layers.searchDepthModes = false;
        params.layers.mode = autoDepthModes()[(triangles / autoDepthBandsMm().size()) % autoDepthModes().size()];
    }
    const CardResult card = generateCard(scene, params);
    // A card either is rigid or says why not (Pipeline.h); both are fine, silence about it is not.
    if (!card.stability.rigid && card.failure.empty())
        throw std::logic_error("the pipeline made a card that moves and gave no reason");
}

void exerciseMeshFile(std::string_view bytes, const std::string& extension)
{
    const std::filesystem::path path = writeInput(bytes, extension);
    Scene scene;
    try {
        scene.models.push_back({loadMesh(path), Placement{}});
    } catch (const InputError&) {
        return;  // the answer to a bad file
    }
    exerciseScene(scene, PipelineParams{});
}

} // namespace origamic::fuzz
