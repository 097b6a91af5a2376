#include "locale/Lengths.h"

#include "window/SettingsKeys.h"

#include <QSettings>

namespace origamic::ui {

namespace {
constexpr double kMmPerInch = 25.4;
} // namespace

LengthUnit lengthUnitOf(const QLocale& locale)
{
    return locale.measurementSystem() == QLocale::MetricSystem ? LengthUnit::Millimetres : LengthUnit::Inches;
}

LengthUnit lengthUnitFor(const QString& choice, const QLocale& locale)
{
    if (choice == QLatin1String("mm")) return LengthUnit::Millimetres;
    if (choice == QLatin1String("in")) return LengthUnit::Inches;
    return lengthUnitOf(locale);
}

LengthUnit displayLengthUnit() { return lengthUnitFor(QSettings().value(settings::lengthUnit).toString()); }

QString unitSymbol(LengthUnit unit) { return unit == LengthUnit::Inches ? QStringLiteral("in") : QStringLiteral("mm"); }

double fromMm(double mm, LengthUnit unit) { return unit == LengthUnit::Inches ? mm / kMmPerInch : mm; }

double toMm(double value, LengthUnit unit) { return unit == LengthUnit::Inches ? value * kMmPerInch : value; }

QString lengthText(double mm, LengthUnit unit)
{
    return QString::number(fromMm(mm, unit), 'f', unit == LengthUnit::Inches ? 2 : 1) + QLatin1Char(' ') + unitSymbol(unit);
}

QString areaText(double mm2, LengthUnit unit, int mmDecimals)
{
    const double perMm = fromMm(1, unit);
    return QString::number(mm2 * perMm * perMm, 'f', unit == LengthUnit::Inches ? mmDecimals + 2 : mmDecimals) + QLatin1Char(' ')
        + unitSymbol(unit) + QChar(0x00B2);
}

} // namespace origamic::ui
