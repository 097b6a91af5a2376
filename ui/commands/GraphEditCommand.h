#pragma once
// One edit of the layer graph as an undo step: redo appends it to the document's edit list and
// reruns the pipeline from the layers, undo takes it out again and reruns. The list is the
// document's (PipelineParams::edits), so the command holds a reference, never a copy.

#include "layers/Layers.h"

#include <QString>
#include <QUndoCommand>

#include <cstddef>
#include <functional>
#include <vector>

namespace origamic::ui {

class GraphEditCommand : public QUndoCommand {
public:
    GraphEditCommand(std::vector<GraphEdit>& edits, const GraphEdit& edit, std::function<void()> rerun,
                     QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

    const GraphEdit& edit() const { return edit_; }
    /// What the edit does, for the undo history ("Move layer at (12.0, 30.5) mm to rank 2").
    static QString describe(const GraphEdit& edit);
    static bool sameEdit(const GraphEdit& a, const GraphEdit& b);

private:
    std::vector<GraphEdit>& edits_;
    GraphEdit edit_;
    std::function<void()> rerun_;
    std::size_t index_ = 0; ///< Where redo put it.
};

} // namespace origamic::ui
