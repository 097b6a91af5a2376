#pragma once
// Undo commands for every document edit. A command made during one mouse gesture (a slider drag,
// a light drag, a rotation drag) carries that gesture's id and merges with the previous command of
// the same gesture, so the whole drag is one undo step.

#include "document/StudioDocument.h"

#include <QUndoCommand>

namespace origamic::ui {

class SetParameterCommand : public QUndoCommand {
public:
    SetParameterCommand(StudioDocument* doc, const ParameterInfo& info, double before, double after, quint64 gesture);
    void redo() override;
    void undo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    StudioDocument* doc_;
    const ParameterInfo& info_;
    double before_, after_;
    quint64 gesture_;
};

class SetLightCommand : public QUndoCommand {
public:
    SetLightCommand(StudioDocument* doc, Vec3 before, Vec3 after, quint64 gesture);
    void redo() override;
    void undo() override;
    int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    StudioDocument* doc_;
    Vec3 before_, after_;
    quint64 gesture_;
};

class SetPlacementCommand : public QUndoCommand {
public:
    SetPlacementCommand(StudioDocument* doc, int model, const Placement& before, const Placement& after,
                        quint64 gesture);
    void redo() override;
    void undo() override;
    int id() const override { return 3; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    StudioDocument* doc_;
    int model_;
    Placement before_, after_;
    quint64 gesture_;
};

/// Appends one segment merge (card points, so it survives upstream reruns).
class MergeSegmentsCommand : public QUndoCommand {
public:
    MergeSegmentsCommand(StudioDocument* doc, MergeGroup group);
    void redo() override;
    void undo() override;

private:
    StudioDocument* doc_;
    MergeGroup group_;
};

class ImportModelCommand : public QUndoCommand {
public:
    ImportModelCommand(StudioDocument* doc, ModelEntry model);
    void redo() override;
    void undo() override;

private:
    StudioDocument* doc_;
    ModelEntry model_;
};

} // namespace origamic::ui
