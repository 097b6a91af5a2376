#pragma once
// Every parameter of both papers that the parameters panel shows: key, label, unit, range, tooltip,
// the pipeline stage it affects and how it is read from and written to PipelineParams. Labels and
// tooltips are marked for translation here and translated when shown (context "Parameters").

#include "pipeline/Stages.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace origamic::ui {

struct ParameterInfo {
    const char* key;      ///< Stable name, used in projects' UI state and tests ("k", "kappa", ...).
    const char* group;    ///< Panel section (untranslated source text).
    const char* label;    ///< Source text, translated in context "Parameters".
    const char* unit;     ///< Suffix shown after the value, "" for none (untranslated: mm, px/mm).
    const char* tooltip;  ///< What it does, source text.
    double minimum, maximum, step;
    int decimals;         ///< 0 for integers.
    PipelineStage stage;  ///< The first stage a change reruns.
    double (*get)(const PipelineParams&);
    void (*set)(PipelineParams&, double);
    const char* const* choices = nullptr;  ///< Null-terminated source texts: a combo box whose index is the value.
    const char* special = nullptr;  ///< Source text the spin box shows at the minimum instead of a number.
};

/// The table, in panel order.
const std::vector<ParameterInfo>& parameterTable();
/// nullptr when no parameter has this key.
const ParameterInfo* findParameter(const QString& key);

QString translatedLabel(const ParameterInfo& info);
QString translatedTooltip(const ParameterInfo& info);
QString translatedGroup(const ParameterInfo& info);
QStringList translatedChoices(const ParameterInfo& info);
QString translatedSpecial(const ParameterInfo& info);  ///< Empty when the parameter has no special value.

} // namespace origamic::ui
