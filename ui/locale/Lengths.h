#pragma once
// The unit the studio shows lengths in: millimetres, or inches where the user's locale measures in
// imperial units; the setting settings::lengthUnit overrides the locale. The pipeline keeps mm.
// QtCore only.

#include <QLocale>
#include <QString>

namespace origamic::ui {

enum class LengthUnit { Millimetres, Inches };

/// Inches for an imperial locale (QLocale::measurementSystem(): US and UK), millimetres otherwise.
LengthUnit lengthUnitOf(const QLocale& locale);
/// The unit for a stored choice: "mm", "in", or anything else ("system") for the locale's.
LengthUnit lengthUnitFor(const QString& choice, const QLocale& locale = QLocale());
/// The studio's unit now: the setting, else the system locale's.
LengthUnit displayLengthUnit();

/// "mm" or "in"; the symbols are the same in every language we ship.
QString unitSymbol(LengthUnit unit);
/// Millimetres in `unit`, and back.
double fromMm(double mm, LengthUnit unit);
double toMm(double value, LengthUnit unit);

/// A length for the user: "36.0 mm" or "1.42 in" (a tenth of a millimetre, a hundredth of an inch).
QString lengthText(double mm, LengthUnit unit);
/// An area: "289 mm²" or "0.45 in²" (`mmDecimals` places in mm², two more in in²).
QString areaText(double mm2, LengthUnit unit, int mmDecimals = 0);

} // namespace origamic::ui
