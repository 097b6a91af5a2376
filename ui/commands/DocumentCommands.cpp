#include "commands/DocumentCommands.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>

namespace origamic::ui {

SetParameterCommand::SetParameterCommand(StudioDocument* doc, const ParameterInfo& info, double before, double after,
                                         quint64 gesture)
    : doc_(doc), info_(info), before_(before), after_(after), gesture_(gesture)
{
    setText(QCoreApplication::translate("DocumentCommands", "Set %1 to %2").arg(translatedLabel(info), QString::number(after, 'g', 6)));
}

namespace {

const ParameterInfo& cannyLow()
{
    static const ParameterInfo& info = *findParameter(QStringLiteral("canny-low"));
    return info;
}

const ParameterInfo& cannyHigh()
{
    static const ParameterInfo& info = *findParameter(QStringLiteral("canny-high"));
    return info;
}

} // namespace

// The pipeline and the project format both refuse canny-low above canny-high (ShapeParams::validate):
// such a document could be neither made into a card nor saved nor autosaved, so each threshold stops at
// the other. Only this parameter changes, so a merged slider drag and its undo stay one plain step.
void SetParameterCommand::redo()
{
    double value = after_;
    if (&info_ == &cannyLow()) value = std::min(value, doc_->params().shape.cannyHigh);
    if (&info_ == &cannyHigh()) value = std::max(value, doc_->params().shape.cannyLow);
    doc_->setParameter(info_, value);
}

void SetParameterCommand::undo() { doc_->setParameter(info_, before_); }

bool SetParameterCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetParameterCommand*>(other);
    if (gesture_ == 0 || o->gesture_ != gesture_ || &o->info_ != &info_) return false;
    after_ = o->after_;
    setText(o->text());
    return true;
}

SetLightCommand::SetLightCommand(StudioDocument* doc, Vec3 before, Vec3 after, quint64 gesture)
    : doc_(doc), before_(before), after_(after), gesture_(gesture)
{
    setText(QCoreApplication::translate("DocumentCommands", "Move the light to (%1, %2, %3)")
                .arg(after.x, 0, 'f', 2)
                .arg(after.y, 0, 'f', 2)
                .arg(after.z, 0, 'f', 2));
}

void SetLightCommand::redo() { doc_->setLight(after_); }
void SetLightCommand::undo() { doc_->setLight(before_); }

bool SetLightCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetLightCommand*>(other);
    if (gesture_ == 0 || o->gesture_ != gesture_) return false;
    after_ = o->after_;
    setText(o->text());
    return true;
}

SetPlacementCommand::SetPlacementCommand(StudioDocument* doc, int model, const Placement& before,
                                         const Placement& after, quint64 gesture)
    : doc_(doc), model_(model), before_(before), after_(after), gesture_(gesture)
{
    const bool moved = !(after.offsetMm == before.offsetMm);
    setText(moved ? QCoreApplication::translate("DocumentCommands", "Move model %1 to (%2, %3, %4) mm")
                        .arg(model + 1)
                        .arg(after.offsetMm.x, 0, 'f', 1)
                        .arg(after.offsetMm.y, 0, 'f', 1)
                        .arg(after.offsetMm.z, 0, 'f', 1)
                  : QCoreApplication::translate("DocumentCommands", "Turn model %1 to (%2°, %3°, %4°)")
                        .arg(model + 1)
                        .arg(after.rotationDeg.x, 0, 'f', 1)
                        .arg(after.rotationDeg.y, 0, 'f', 1)
                        .arg(after.rotationDeg.z, 0, 'f', 1));
}

void SetPlacementCommand::redo() { doc_->setPlacement(model_, after_); }
void SetPlacementCommand::undo() { doc_->setPlacement(model_, before_); }

bool SetPlacementCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetPlacementCommand*>(other);
    if (gesture_ == 0 || o->gesture_ != gesture_ || o->model_ != model_) return false;
    after_ = o->after_;
    setText(o->text());
    return true;
}

MergeSegmentsCommand::MergeSegmentsCommand(StudioDocument* doc, MergeGroup group) : doc_(doc), group_(std::move(group))
{
    // lupdate (Qt 6.4) missed this message while its count was a static_cast<> wrapped onto the next line.
    const int count = static_cast<int>(group_.size());
    setText(QCoreApplication::translate("DocumentCommands", "Merge %n segments", nullptr, count));
}

void MergeSegmentsCommand::redo()
{
    doc_->merges().push_back(group_);
    doc_->editsChanged(PipelineStage::Shape);
}

void MergeSegmentsCommand::undo()
{
    if (!doc_->merges().empty()) doc_->merges().pop_back();
    doc_->editsChanged(PipelineStage::Shape);
}

ImportModelCommand::ImportModelCommand(StudioDocument* doc, ModelEntry model) : doc_(doc), model_(std::move(model))
{
    setText(QCoreApplication::translate("DocumentCommands", "Import %1").arg(QFileInfo(model_.path).fileName()));
}

// The model moves between the command and the document rather than being copied: it may be millions of triangles.
void ImportModelCommand::redo() { doc_->addModel(std::move(model_)); }
void ImportModelCommand::undo() { model_ = doc_->takeLastModel(); }

} // namespace origamic::ui
