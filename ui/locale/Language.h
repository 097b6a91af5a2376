#pragma once
// The language of both programs: English (the source), Simplified or Traditional Chinese. Choosing one
// replaces the installed translators; widgets then rebuild their texts. QtCore only, so the command
// line links it too.

#include <QString>
#include <QStringList>

#include <optional>

namespace origamic::ui {

/// The code a user's `requested` names: "zh_CN", "zh_TW", or "" for English ("en"); case and '-' or
/// '_' do not matter. Nullopt when it names none of them.
std::optional<QString> languageOf(QString requested);
/// The code for this session when the user chose none: ORIGAMIC_LANGUAGE when it names a language,
/// else the system locale's Chinese script, else "" (English).
QString systemLanguage();
/// The codes offered, "" first (English).
QStringList availableLanguages();
/// The name of a language in that language ("English", "简体中文", "繁體中文").
QString languageName(const QString& code);
/// Replaces the origamic and qtbase translators; "" means English. ORIGAMIC_TRANSLATION_FILE names a
/// .qm to use instead of the embedded one, so a translator (or the pseudo-locale test) can try a
/// translation without rebuilding; when it cannot be loaded, `problem` says so. False when the code
/// is unknown.
bool applyLanguage(const QString& code, QString* problem = nullptr);
/// The language applied last ("" for English).
QString currentLanguage();

} // namespace origamic::ui
