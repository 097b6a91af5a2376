#pragma once
// What the studio edits: the scene's models and placements, every pipeline parameter, the user's
// segment merges and graph edits. Each change says which pipeline stage it affects first, so the
// runner reruns only from there; the undo stack holds one command per user edit.

#include "document/Parameters.h"
#include "mesh/LoadProgress.h"

#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QUndoStack;

namespace origamic::ui {

struct ModelEntry {
    QString path;   ///< Where it was loaded from (may no longer exist for a project's model).
    MeshFile file;  ///< The original file (and a glTF's companions), embedded in projects.
    std::shared_ptr<const Mesh> mesh;  ///< Shared with the views and the pipeline's runs, never copied.
    Placement placement;
    /// What the model view draws instead of `mesh` when set: a clustered copy of a mesh too big to draw
    /// at the speed of a drag (previewOf), made where the file is read.
    std::shared_ptr<const Mesh> preview;
    /// What it draws while a drag moves the light or the model, when set: a coarser copy (draggedOf).
    std::shared_ptr<const Mesh> dragged;
};

/// Triangles the model view draws at most; a bigger mesh is drawn from a clustered copy.
inline constexpr std::size_t kPreviewTriangles = 100000;

/// The clustered copy of a mesh over kPreviewTriangles, or null when the mesh itself is light enough.
std::shared_ptr<const Mesh> previewOf(const Mesh& mesh);

/// Triangles the model view draws at most while a drag moves the light or the model: software GL
/// draws about 30 frames a second at 44,000 (docs/performance.md), and the still frame is the finer one.
inline constexpr std::size_t kDragTriangles = 20000;

/// The copy drawn during a drag: what is drawn still (`preview`, else `mesh`) clustered to
/// kDragTriangles, or null when that is light enough.
std::shared_ptr<const Mesh> draggedOf(const Mesh& mesh, const std::shared_ptr<const Mesh>& preview);

/// Reads and parses a model file. Throws InputError naming the file and what is wrong; with a
/// `progress`, throws LoadCancelled once it returned false (see mesh/LoadProgress.h). Touches no document,
/// so it may run on a worker thread.
ModelEntry loadModelFile(const QString& path, const LoadProgress& progress = {});
/// The share of loadModelFile's progress that reading the file takes; the drawn copy is the rest.
inline constexpr double kReadShareOfLoad = 0.8;

/// Which inputs of each stage changed: a stage's result can be kept while its revision is equal.
struct Revisions {
    quint64 scene = 0;   ///< Models, placements, card size and resolution.
    quint64 shape = 0;   ///< Shape parameters, light, merges.
    quint64 layout = 0;  ///< Layer, layout and refinement parameters, graph edits.
};

/// An immutable copy of the inputs, handed to the worker thread.
struct PipelineInput {
    std::shared_ptr<const Scene> scene;
    PipelineParams params;
    Revisions revisions;
};

class StudioDocument : public QObject {
    Q_OBJECT
public:
    explicit StudioDocument(QObject* parent = nullptr);
    ~StudioDocument() override;

    QUndoStack* undoStack() const { return undo_; }

    const std::vector<ModelEntry>& models() const { return models_; }
    const PipelineParams& params() const { return params_; }
    PipelineInput input() const;

    /// Replaces everything (a new or opened project); clears the undo history.
    void reset(std::vector<ModelEntry> models, const PipelineParams& params, const QString& filePath);

    QString filePath() const { return filePath_; }
    void setFilePath(const QString& path);
    bool isModified() const;
    /// The undo stack's clean state moves here (after a save).
    void markSaved();

    /// Window state kept in projects (camera, selection...), free-form text by key.
    std::map<std::string, std::string>& uiState() { return uiState_; }

    // The edits undo commands make. Each emits changed() with the first stage it affects.
    void addModel(ModelEntry model);
    /// Removes the last model and hands it back (an empty entry when there is none).
    ModelEntry takeLastModel();
    void setPlacement(int model, const Placement& placement);
    void setParameter(const ParameterInfo& info, double value);
    void setLight(Vec3 light);
    void setMerges(std::vector<MergeGroup> merges);
    void setEdits(std::vector<GraphEdit> edits);
    std::vector<MergeGroup>& merges() { return params_.merges; }
    std::vector<GraphEdit>& edits() { return params_.edits; }
    /// After a command changed merges() or edits() in place.
    void editsChanged(PipelineStage stage);

signals:
    void changed(origamic::PipelineStage firstAffected);
    /// A model was added or removed, or the whole document replaced.
    void modelsChanged();
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    void bump(PipelineStage stage);

    std::vector<ModelEntry> models_;
    PipelineParams params_;
    Revisions revisions_;
    mutable std::shared_ptr<const Scene> scene_;  ///< Rebuilt when revisions_.scene moves.
    mutable quint64 sceneBuiltAt_ = ~quint64{0};
    QString filePath_;
    std::map<std::string, std::string> uiState_;
    QUndoStack* undo_;
};

} // namespace origamic::ui
