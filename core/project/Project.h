#pragma once
// The studio's project file (.oaproj, docs/project-format.md): the models, each with an embedded
// copy of its file and its placement, every pipeline parameter with the user's merges and graph
// edits, and free-form UI state. Enough to restore a session when the model files have moved.
//
//     Project p;
//     p.models.push_back(projectModelFromFile("bunny.obj"));
//     p.params.layers.kappaMm = 8;
//     saveProject(p, "bunny.oaproj");
//     const Project q = loadProject("bunny.oaproj");
//     CardResult card = generateCard(sceneOf(q, "bunny.oaproj"), q.params);

#include "mesh/Mesh.h"
#include "mesh/Placement.h"
#include "pipeline/Pipeline.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace origamic {

/// The newest project format this build reads and the one it writes.
inline constexpr int projectFormatVersion = 1;

struct ProjectModel {
    std::filesystem::path path;  ///< Where the model was opened from; the embedded copy wins (sceneOf).
    MeshFile file;               ///< The embedded copy: file name (its extension picks the reader), bytes, companions.
    Placement placement;
};

struct Project {
    std::vector<ProjectModel> models;  ///< In Scene order.
    PipelineParams params;             ///< Card, stage parameters, merges and graph edits (card-space points).
    /// The studio's own keys (camera, open tabs...), stored verbatim so the window can add state
    /// without a format change. Values are plain strings; JSON text is fine.
    std::map<std::string, std::string> uiState;
};

/// Reads a model file (and a glTF's companions) for embedding; `path` is stored absolute. Throws InputError.
ProjectModel projectModelFromFile(const std::filesystem::path& path, const Placement& placement = {});

/// Writes `project` to `path` atomically: a temporary file in the same folder, flushed to disk,
/// then renamed over the target. On any failure the old file is untouched and the temporary removed.
/// Throws ParameterError for a parameter or placement that loadProject would refuse (nothing is
/// written), std::runtime_error naming the file when the folder cannot be written.
void saveProject(const Project& project, const std::filesystem::path& path);

/// Reads and checks a project. Throws InputError(path, JSON pointer or "line L, column C", message)
/// for: invalid JSON, another format, a newer version, a missing or mistyped field, an out-of-range
/// parameter, corrupt base64 or an embedded copy whose size or checksum does not match.
/// Never writes to the file. The models are not parsed as meshes here: sceneOf does that.
Project loadProject(const std::filesystem::path& path);

/// The models as a Scene, each read from its embedded copy (never from `path`), so a project
/// opens the same whether the model file moved, changed or vanished. Throws InputError naming
/// `projectFile` (for messages only) and the model ("/models/1/file") when a copy does not load.
Scene sceneOf(const Project& project, const std::string& projectFile = "");

/// How the model file on disk compares with the embedded copy, so the studio can offer a reload.
enum class ModelFileState { Unchanged, Changed, Missing };
ModelFileState modelFileState(const ProjectModel& model);

/// Where autosaves of `projectOrEmpty` go: $XDG_STATE_HOME/origamic/recovery (else
/// ~/.local/state/origamic/recovery), one file per project path, "untitled.oaproj" for none.
/// The folder is not created here.
std::filesystem::path recoveryPathFor(const std::filesystem::path& projectOrEmpty);

} // namespace origamic
