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

ProjectContents readProject(const QString& path)
{
    const std::string file = path.toStdString();
    Project project = loadProject(std::filesystem::path(file));
    Scene scene = sceneOf(project, file);  // parses every embedded copy before anything changes
    ProjectContents contents;
    for (std::size_t i = 0; i < project.models.size(); ++i) {
        ProjectModel& pm = project.models[i];
        std::shared_ptr<const Mesh> preview = previewOf(*scene.models[i].mesh);
        std::shared_ptr<const Mesh> dragged = draggedOf(*scene.models[i].mesh, preview);
        contents.models.push_back({QString::fromStdString(pm.path.string()), std::move(pm.file),
                                   std::move(scene.models[i].mesh), pm.placement, std::move(preview), std::move(dragged)});
    }
    contents.params = std::move(project.params);
    contents.uiState = std::move(project.uiState);
    return contents;
}

void applyProject(StudioDocument& doc, ProjectContents contents, const QString& path)
{
    doc.reset(std::move(contents.models), contents.params, path);
    doc.uiState() = std::move(contents.uiState);
}

void loadDocument(StudioDocument& doc, const QString& path) { applyProject(doc, readProject(path), path); }

} // namespace origamic::ui
