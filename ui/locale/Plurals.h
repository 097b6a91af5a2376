#pragma once
// English plural forms for Qt's %n messages. English is the source language, so a message such as
// tr("%n layer(s)", nullptr, n) has no English translation to pick "1 layer" or "2 layers" from:
// EnglishPlurals is that translation, made from the source text. A suffix in parentheses right after a
// word is the plural ending ("layer(s)", "box(es)"); "(singular|plural)" names both endings
// ("vert(ex|ices)"). Other translators are asked first, so a Chinese message wins where there is one.
// QtCore only.

#include <QCoreApplication>
#include <QTranslator>

namespace origamic::ui {

/// The English form of `source` for count `n`: "%n layer(s)" → "%n layer" for 1, "%n layers" otherwise
/// (English says "0 layers"). %n itself is left for Qt to replace.
QString englishPluralForm(const QString& source, int n);

class EnglishPlurals : public QTranslator {
public:
    using QTranslator::QTranslator;
    QString translate(const char* context, const char* sourceText, const char* disambiguation = nullptr,
                      int n = -1) const override;
    bool isEmpty() const override { return false; }
};

/// Installs EnglishPlurals on the running application, once. Runs by itself as each QCoreApplication
/// starts in any program that includes this header, before any language is applied (so it is asked last).
void installEnglishPlurals();

namespace detail {
inline const bool englishPluralsAtStart = (qAddPreRoutine(installEnglishPlurals), true);
} // namespace detail

} // namespace origamic::ui
