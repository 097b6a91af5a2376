#include "commands/GraphEditCommand.h"

#include <QCoreApplication>

#include <algorithm>
#include <utility>

namespace origamic::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("GraphEditCommand", text); }

QString at(const Vec2& p) { return tr("(%1, %2) mm").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1); }

} // namespace

GraphEditCommand::GraphEditCommand(std::vector<GraphEdit>& edits, const GraphEdit& edit, std::function<void()> rerun,
                                   QUndoCommand* parent)
    : QUndoCommand(describe(edit), parent), edits_(edits), edit_(edit), rerun_(std::move(rerun))
{
}

QString GraphEditCommand::describe(const GraphEdit& edit)
{
    switch (edit.kind) {
    case GraphEdit::Kind::MoveToRank: return tr("Move layer at %1 to rank %2").arg(at(edit.anchorMm)).arg(edit.rank);
    case GraphEdit::Kind::Delete:
        return edit.removeFromCard ? tr("Remove layer at %1 from the card").arg(at(edit.anchorMm))
                                   : tr("Delete layer at %1 into its neighbour").arg(at(edit.anchorMm));
    case GraphEdit::Kind::Merge:
        return tr("Merge layer at %1 into layer at %2").arg(at(edit.anchorMm), at(edit.otherMm));
    case GraphEdit::Kind::HoldShelf:
        return tr("Stand layer at %1 on the shelf of layer at %2").arg(at(edit.anchorMm), at(edit.otherMm));
    case GraphEdit::Kind::HoldStrip: return tr("Add a support strip to layer at %1").arg(at(edit.anchorMm));
    case GraphEdit::Kind::HoldAuto: return tr("Leave holding layer at %1 to the program").arg(at(edit.anchorMm));
    }
    return tr("Edit the layer graph");
}

bool GraphEditCommand::sameEdit(const GraphEdit& a, const GraphEdit& b)
{
    return a.kind == b.kind && a.anchorMm.x == b.anchorMm.x && a.anchorMm.y == b.anchorMm.y &&
           a.otherMm.x == b.otherMm.x && a.otherMm.y == b.otherMm.y && a.rank == b.rank &&
           a.removeFromCard == b.removeFromCard;
}

void GraphEditCommand::redo()
{
    index_ = edits_.size();
    edits_.push_back(edit_);
    if (rerun_) rerun_();
}

void GraphEditCommand::undo()
{
    // Later commands are undone first, so the edit is where redo put it; search backwards if the
    // list was changed behind the stack's back.
    if (index_ < edits_.size() && sameEdit(edits_[index_], edit_)) {
        edits_.erase(edits_.begin() + static_cast<std::ptrdiff_t>(index_));
    } else {
        const auto it =
            std::find_if(edits_.rbegin(), edits_.rend(), [&](const GraphEdit& e) { return sameEdit(e, edit_); });
        if (it == edits_.rend()) return;
        edits_.erase(std::next(it).base());
    }
    if (rerun_) rerun_();
}

} // namespace origamic::ui
