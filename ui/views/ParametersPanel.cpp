#include "views/ParametersPanel.h"

#include "views/VerticalScrollArea.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace origamic::ui {

namespace {
constexpr int sliderSteps = 1000;

/// 1 for a length in mm, 2 for an area in mm², 0 for anything else.
int lengthPower(const ParameterInfo& info)
{
    const QString unit = QString::fromUtf8(info.unit);
    return unit == QLatin1String("mm") ? 1 : unit == QStringLiteral("mm²") ? 2 : 0;
}
} // namespace

quint64 nextGestureId()
{
    static quint64 last = 0;
    return ++last;
}

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new VerticalScrollArea(this);
    auto* inner = new QWidget(scroll);
    auto* column = new QVBoxLayout(inner);
    scroll->setWidget(inner);
    outer->addWidget(scroll);

    const PipelineParams defaults;
    QGroupBox* box = nullptr;
    QGridLayout* grid = nullptr;
    const char* group = nullptr;
    int line = 0;
    for (const ParameterInfo& info : parameterTable()) {
        if (!group || QLatin1String(group) != QLatin1String(info.group)) {
            group = info.group;
            box = new QGroupBox(translatedGroup(info), inner);
            grid = new QGridLayout(box);
            grid->setColumnStretch(1, 1);
            column->addWidget(box);
            line = 0;
        }
        Row row;
        row.info = &info;
        const QString tip = translatedTooltip(info);
        auto* label = new QLabel(translatedLabel(info), box);
        label->setToolTip(tip);
        grid->addWidget(label, line, 0);
        QWidget* editor = nullptr;
        if (info.choices) {
            row.combo = new QComboBox(box);
            row.combo->addItems(translatedChoices(info));
            connect(row.combo, &QComboBox::activated, this, [this, key = QString::fromLatin1(info.key)](int index) {
                edited(rows_.at(key), index);
            });
            editor = row.combo;
        } else {
            row.spin = new QDoubleSpinBox(box);
            row.spin->setRange(info.minimum, info.maximum);
            row.spin->setSingleStep(info.step);
            row.spin->setDecimals(info.decimals);
            row.spin->setKeyboardTracking(false);  // typing "12" is one edit, not "1" then "12"
            row.spin->setAccelerated(true);
            if (*info.unit) row.spin->setSuffix(QStringLiteral(" ") + QString::fromUtf8(info.unit));
            if (info.special) row.spin->setSpecialValueText(translatedSpecial(info));
            connect(row.spin, &QDoubleSpinBox::valueChanged, this, [this, key = QString::fromLatin1(info.key)](double v) {
                const Row& r = rows_.at(key);
                edited(r, v / r.toShown);
            });
            editor = row.spin;
        }
        editor->setToolTip(tip);
        editor->setObjectName(QStringLiteral("param-") + QLatin1String(info.key));
        grid->addWidget(editor, line, 1);
        row.reset = new QToolButton(box);
        row.reset->setText(QStringLiteral("↺"));
        row.reset->setToolTip(resetTip(row));
        connect(row.reset, &QToolButton::clicked, this, [this, key = QString::fromLatin1(info.key)] {
            const Row& r = rows_.at(key);
            edited(r, r.info->get(PipelineParams{}));
        });
        grid->addWidget(row.reset, line, 2);
        ++line;
        // Bounded fractional parameters get a slider too: dragging shows the effect as the pipeline reruns.
        if (!info.choices && info.decimals > 0 && info.maximum - info.minimum <= 20) {
            row.slider = new QSlider(Qt::Horizontal, box);
            row.slider->setRange(0, sliderSteps);
            row.slider->setToolTip(tip);
            connect(row.slider, &QSlider::sliderPressed, this, [this] {
                gesture_ = nextGestureId();
                emit sliderDragging(true);
            });
            connect(row.slider, &QSlider::sliderReleased, this, [this] {
                gesture_ = 0;
                emit sliderDragging(false);
            });
            connect(row.slider, &QSlider::valueChanged, this, [this, key = QString::fromLatin1(info.key)](int pos) {
                const Row& r = rows_.at(key);
                const double t = static_cast<double>(pos) / sliderSteps;
                const double scale = std::pow(10.0, r.info->decimals);
                const double v = std::round((r.info->minimum + t * (r.info->maximum - r.info->minimum)) * scale) / scale;
                edited(r, v);
            });
            grid->addWidget(row.slider, line, 0, 1, 3);
            ++line;
        }
        rows_[QString::fromLatin1(info.key)] = row;
    }
    auto* resetAllButton = new QPushButton(tr("Reset all to defaults"), inner);
    resetAllButton->setToolTip(tr("Set every parameter above back to its default value (one undo step each)."));
    connect(resetAllButton, &QPushButton::clicked, this, &ParametersPanel::resetAll);
    column->addWidget(resetAllButton);
    column->addStretch(1);
    setParams(defaults);
}

QString ParametersPanel::resetTip(const Row& row) const
{
    const ParameterInfo& info = *row.info;
    const double value = info.get(PipelineParams{});
    return tr("Reset to the default, %1")
        .arg(info.choices                                  ? translatedChoices(info).value(static_cast<int>(value))
             : info.special && value <= info.minimum ? translatedSpecial(info)
                                                     : QString::number(value * row.toShown, 'g', 6));
}

void ParametersPanel::setLengthUnit(LengthUnit unit)
{
    lengthUnit_ = unit;
    for (auto& [key, row] : rows_) {
        const int power = lengthPower(*row.info);
        if (!row.spin || power == 0) continue;
        const ParameterInfo& info = *row.info;
        row.toShown = std::pow(fromMm(1, unit), power);
        const QSignalBlocker block(row.spin);
        if (unit == LengthUnit::Inches) {
            // Tenths or hundredths of an inch, not 5 mm shown as 0.19685 in.
            row.spin->setDecimals(info.decimals + (power == 1 ? 2 : 3));
            row.spin->setSingleStep(std::pow(10.0, std::round(std::log10(info.step * row.toShown))));
            row.spin->setSuffix(power == 1 ? QStringLiteral(" in") : QStringLiteral(" in²"));
        } else {
            row.spin->setDecimals(info.decimals);
            row.spin->setSingleStep(info.step);
            row.spin->setSuffix(QStringLiteral(" ") + QString::fromUtf8(info.unit));
        }
        row.spin->setRange(info.minimum * row.toShown, info.maximum * row.toShown);
        row.reset->setToolTip(resetTip(row));
    }
    setParams(shown_);
}

int ParametersPanel::sliderPosition(const ParameterInfo& info, double value)
{
    const double t = (value - info.minimum) / (info.maximum - info.minimum);
    return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * sliderSteps));
}

void ParametersPanel::show(Row& row, double value)
{
    if (row.spin) {
        const QSignalBlocker b(row.spin);
        row.spin->setValue(value * row.toShown);
    }
    if (row.combo) {
        const QSignalBlocker b(row.combo);
        row.combo->setCurrentIndex(static_cast<int>(value));
    }
    if (row.slider && !row.slider->isSliderDown()) {
        const QSignalBlocker b(row.slider);
        row.slider->setValue(sliderPosition(*row.info, value));
    }
    const bool isDefault = value == row.info->get(PipelineParams{});
    row.reset->setEnabled(!isDefault);
}

void ParametersPanel::setParams(const PipelineParams& params)
{
    shown_ = params;
    for (auto& [key, row] : rows_) show(row, row.info->get(params));
}

QWidget* ParametersPanel::editorOf(const QString& key) const
{
    auto it = rows_.find(key);
    if (it == rows_.end()) return nullptr;
    return it->second.spin ? static_cast<QWidget*>(it->second.spin) : static_cast<QWidget*>(it->second.combo);
}

void ParametersPanel::edited(const Row& row, double value)
{
    if (value == row.info->get(shown_)) return;
    emit parameterEdited(row.info, value, gesture_);
}

void ParametersPanel::resetAll()
{
    const PipelineParams defaults;
    for (const auto& [key, row] : rows_) edited(row, row.info->get(defaults));
}

} // namespace origamic::ui
