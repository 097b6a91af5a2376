#include "document/StudioDocument.h"

#include "common/Error.h"
#include "mesh/Clustering.h"

#include <QUndoStack>

#include <filesystem>

namespace origamic::ui {

ModelEntry loadModelFile(const QString& path, const LoadProgress& progress)
{
    ModelEntry entry;
    entry.path = path;
    const std::filesystem::path file(path.toStdString());
    entry.file = readMeshFile(file);
    if (progress && !progress(0)) throw LoadCancelled();
    if (!progress) {
        entry.mesh = std::make_shared<const Mesh>(loadMesh(file));
        entry.preview = previewOf(*entry.mesh);
        entry.dragged = draggedOf(*entry.mesh, entry.preview);
        return entry;
    }
    // The drawn copy of a huge mesh takes about a second (six million triangles): the bar's last part,
    // and Cancel still answers until it is made.
    const LoadProgress reading = [&progress](double done) { return progress(kReadShareOfLoad * done); };
    entry.mesh = std::make_shared<const Mesh>(loadMesh(file, reading));
    if (!progress(kReadShareOfLoad)) throw LoadCancelled();
    entry.preview = previewOf(*entry.mesh);
    entry.dragged = draggedOf(*entry.mesh, entry.preview);
    if (!progress(1)) throw LoadCancelled();
    return entry;
}

std::shared_ptr<const Mesh> previewOf(const Mesh& mesh)
{
    if (mesh.triangles.size() <= kPreviewTriangles) return nullptr;
    return std::make_shared<const Mesh>(clusterVertices(mesh, kPreviewTriangles));
}

std::shared_ptr<const Mesh> draggedOf(const Mesh& mesh, const std::shared_ptr<const Mesh>& preview)
{
    const Mesh& still = preview ? *preview : mesh;  // clustered from the lighter copy: a few ms, not a second
    if (still.triangles.size() <= kDragTriangles) return nullptr;
    return std::make_shared<const Mesh>(clusterVertices(still, kDragTriangles));
}

StudioDocument::StudioDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this))
{
    connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

StudioDocument::~StudioDocument() = default;

PipelineInput StudioDocument::input() const
{
    if (sceneBuiltAt_ != revisions_.scene || !scene_) {
        auto scene = std::make_shared<Scene>();
        for (const ModelEntry& m : models_) scene->models.push_back({m.mesh, m.placement});
        scene_ = std::move(scene);
        sceneBuiltAt_ = revisions_.scene;
    }
    return {scene_, params_, revisions_};
}

void StudioDocument::reset(std::vector<ModelEntry> models, const PipelineParams& params, const QString& filePath)
{
    models_ = std::move(models);
    params_ = params;
    uiState_.clear();
    undo_->clear();
    setFilePath(filePath);
    bump(PipelineStage::Projection);
    emit modelsChanged();
    emit changed(PipelineStage::Projection);
    emit modifiedChanged(false);
}

void StudioDocument::setFilePath(const QString& path)
{
    if (path == filePath_) return;
    filePath_ = path;
    emit filePathChanged(path);
}

bool StudioDocument::isModified() const { return !undo_->isClean(); }

void StudioDocument::markSaved() { undo_->setClean(); }

void StudioDocument::bump(PipelineStage stage)
{
    switch (stage) {
    case PipelineStage::Projection: ++revisions_.scene; [[fallthrough]];
    case PipelineStage::Shape: ++revisions_.shape; [[fallthrough]];
    case PipelineStage::Layout: ++revisions_.layout;
    }
}

void StudioDocument::addModel(ModelEntry model)
{
    models_.push_back(std::move(model));
    bump(PipelineStage::Projection);
    emit modelsChanged();
    emit changed(PipelineStage::Projection);
}

ModelEntry StudioDocument::takeLastModel()
{
    if (models_.empty()) return {};
    ModelEntry last = std::move(models_.back());
    models_.pop_back();
    bump(PipelineStage::Projection);
    emit modelsChanged();
    emit changed(PipelineStage::Projection);
    return last;
}

void StudioDocument::setPlacement(int model, const Placement& placement)
{
    if (model < 0 || model >= static_cast<int>(models_.size())) return;
    models_[static_cast<std::size_t>(model)].placement = placement;
    bump(PipelineStage::Projection);
    emit changed(PipelineStage::Projection);
}

void StudioDocument::setParameter(const ParameterInfo& info, double value)
{
    info.set(params_, value);
    bump(info.stage);
    emit changed(info.stage);
}

void StudioDocument::setLight(Vec3 light)
{
    params_.shape.light = light;
    bump(PipelineStage::Shape);
    emit changed(PipelineStage::Shape);
}

void StudioDocument::setMerges(std::vector<MergeGroup> merges)
{
    params_.merges = std::move(merges);
    editsChanged(PipelineStage::Shape);
}

void StudioDocument::setEdits(std::vector<GraphEdit> edits)
{
    params_.edits = std::move(edits);
    editsChanged(PipelineStage::Layout);
}

void StudioDocument::editsChanged(PipelineStage stage)
{
    bump(stage);
    emit changed(stage);
}

} // namespace origamic::ui
