#include "locale/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace origamic::ui {

namespace {
QTranslator* ownTranslator = nullptr;
QTranslator* qtTranslator = nullptr;
QString applied;

struct Language {
    Q_DECLARE_TR_FUNCTIONS(Language)
};
} // namespace

std::optional<QString> languageOf(QString requested)
{
    requested = requested.trimmed().replace(QLatin1Char('-'), QLatin1Char('_'));
    if (requested.compare(QLatin1String("en"), Qt::CaseInsensitive) == 0) return QString();
    for (const QString& code : availableLanguages())
        if (!code.isEmpty() && requested.compare(code, Qt::CaseInsensitive) == 0) return code;
    return std::nullopt;
}

QString systemLanguage()
{
    if (const std::optional<QString> forced = languageOf(qEnvironmentVariable("ORIGAMIC_LANGUAGE"))) return *forced;
    const QLocale locale = QLocale::system();
    if (locale.language() != QLocale::Chinese) return {};
    const auto t = locale.territory();
    const bool traditional = locale.script() == QLocale::TraditionalChineseScript || t == QLocale::Taiwan
        || t == QLocale::HongKong || t == QLocale::Macao;
    return traditional ? QStringLiteral("zh_TW") : QStringLiteral("zh_CN");
}

QStringList availableLanguages() { return {QString(), QStringLiteral("zh_CN"), QStringLiteral("zh_TW")}; }

QString languageName(const QString& code)
{
    if (code == QLatin1String("zh_CN")) return QStringLiteral("简体中文");
    if (code == QLatin1String("zh_TW")) return QStringLiteral("繁體中文");
    return QStringLiteral("English");
}

bool applyLanguage(const QString& code, QString* problem)
{
    if (!availableLanguages().contains(code)) return false;
    for (QTranslator** t : {&ownTranslator, &qtTranslator}) {
        if (*t) {
            QCoreApplication::removeTranslator(*t);
            delete *t;
            *t = nullptr;
        }
    }
    applied = code;
    ownTranslator = new QTranslator;
    bool loaded = false;
    if (const QString file = qEnvironmentVariable("ORIGAMIC_TRANSLATION_FILE"); !file.isEmpty()) {
        loaded = ownTranslator->load(file);
        if (!loaded && problem) *problem = Language::tr("ORIGAMIC_TRANSLATION_FILE: cannot load \"%1\"").arg(file);
    }
    if (!loaded && !code.isEmpty()) loaded = ownTranslator->load(QStringLiteral(":/i18n/origamic_%1.qm").arg(code));
    if (loaded) QCoreApplication::installTranslator(ownTranslator);
    if (code.isEmpty()) return true;
    qtTranslator = new QTranslator;
    if (qtTranslator->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qtTranslator);
    return true;
}

QString currentLanguage() { return applied; }

} // namespace origamic::ui
