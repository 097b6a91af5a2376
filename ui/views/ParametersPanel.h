#pragma once
// The parameters panel: every parameter of both papers with its unit, range, a tooltip that says
// what it does, and reset-to-default; bounded fractional ones also get a slider. Edits are reported,
// not applied: the window turns them into undo commands. A slider drag reports one gesture id.

#include "document/Parameters.h"
#include "locale/Lengths.h"

#include <QWidget>

#include <map>

class QDoubleSpinBox;
class QComboBox;
class QSlider;
class QToolButton;

namespace origamic::ui {

class ParametersPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParametersPanel(QWidget* parent = nullptr);

    /// Shows these values without reporting edits.
    void setParams(const PipelineParams& params);
    /// The editor of a parameter, for tests and for focus (nullptr for an unknown key).
    QWidget* editorOf(const QString& key) const;
    /// Shows lengths (mm) and areas (mm²) in `unit`; edits are still reported in mm.
    void setLengthUnit(LengthUnit unit);
    LengthUnit lengthUnit() const { return lengthUnit_; }

signals:
    /// The user changed a parameter. `gesture` is non-zero while a slider is being dragged.
    void parameterEdited(const origamic::ui::ParameterInfo* info, double value, quint64 gesture);
    /// A slider's drag began (true) or ended (false).
    void sliderDragging(bool dragging);

public slots:
    void resetAll();

private:
    struct Row {
        const ParameterInfo* info = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QComboBox* combo = nullptr;
        QSlider* slider = nullptr;
        QToolButton* reset = nullptr;
        double toShown = 1;  ///< Shown value per stored one (mm → in, mm² → in²).
    };
    QString resetTip(const Row& row) const;
    void show(Row& row, double value);
    void edited(const Row& row, double value);
    static int sliderPosition(const ParameterInfo& info, double value);

    std::map<QString, Row> rows_;
    PipelineParams shown_;
    quint64 gesture_ = 0;
    LengthUnit lengthUnit_ = LengthUnit::Millimetres;
};

/// A new id for one mouse gesture (never 0).
quint64 nextGestureId();

} // namespace origamic::ui
