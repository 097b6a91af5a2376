#pragma once
// The studio's language: English (the source), Simplified or Traditional Chinese. Switching at run
// time replaces the installed translators; widgets then rebuild their texts.

#include <QString>
#include <QStringList>

namespace origamic::ui {

/// "zh_CN", "zh_TW" or "" (English) for the system locale; ORIGAMIC_LANGUAGE overrides it.
QString systemLanguage();
/// The codes the studio offers, "" first (English).
QStringList availableLanguages();
/// The name of a language in that language ("English", "简体中文", "繁體中文").
QString languageName(const QString& code);
/// Replaces the origamic and qtbase translators; "" means English. False when the code is unknown.
bool applyLanguage(const QString& code);
/// The language applied last ("" for English).
QString currentLanguage();

} // namespace origamic::ui
