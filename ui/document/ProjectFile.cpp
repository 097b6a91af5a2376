#include "document/ProjectFile.h"

#include "project/Project.h"

namespace origamic::ui {

void saveDocument(StudioDocument& doc, const QString& path)
{
    Project project;
    for (const ModelEntry& m : doc.models())
        project.models.push_back({std::filesystem::path(m.path.toStdString()), m.file, m.placement});
    project.params = doc.params();
    project.uiState = doc.uiState();
    saveProject(project, std::filesystem::path(path.toStdString()));
}

void loadDocument(StudioDocument& doc, const QString& path)
{
    const std::string file = path.toStdString();
    const Project project = loadProject(std::filesystem::path(file));
    const Scene scene = sceneOf(project, file);  // parses every embedded copy before anything changes
    std::vector<ModelEntry> models;
    for (std::size_t i = 0; i < project.models.size(); ++i) {
        const ProjectModel& pm = project.models[i];
        models.push_back({QString::fromStdString(pm.path.string()), pm.file, scene.models[i].mesh, pm.placement});
    }
    doc.reset(std::move(models), project.params, path);
    doc.uiState() = project.uiState;
}

} // namespace origamic::ui
