#include "locale/Plurals.h"

#include <QPointer>
#include <QRegularExpression>

namespace origamic::ui {

QString englishPluralForm(const QString& source, int n)
{
    // Only an ending glued to a Latin letter: "(%4 degenerate skipped)" or "(rank 3)" are not endings.
    static const QRegularExpression ending(QStringLiteral("(?<=[A-Za-z])\\(([a-z]*)(?:\\|([a-z]*))?\\)"));
    QString out;
    qsizetype from = 0;
    for (auto it = ending.globalMatch(source); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        out += source.mid(from, m.capturedStart() - from);
        const bool both = m.captured(0).contains(QLatin1Char('|'));  // "(ex|ices)", not "(s)"
        out += n == 1 ? (both ? m.captured(1) : QString()) : (both ? m.captured(2) : m.captured(1));
        from = m.capturedEnd();
    }
    return out + source.mid(from);
}

QString EnglishPlurals::translate(const char*, const char* sourceText, const char*, int n) const
{
    // Only numerus messages carry n ≥ 0; English has no other translation to give.
    if (n < 0 || !sourceText) return {};
    return englishPluralForm(QString::fromUtf8(sourceText), n);
}

void installEnglishPlurals()
{
    static QPointer<EnglishPlurals> installed;  // dies with the application that owns it
    if (installed || !QCoreApplication::instance()) return;
    installed = new EnglishPlurals(QCoreApplication::instance());
    QCoreApplication::installTranslator(installed);
}

} // namespace origamic::ui
