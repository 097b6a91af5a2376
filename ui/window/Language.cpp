#include "window/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace origamic::ui {

namespace {
QTranslator* ownTranslator = nullptr;
QTranslator* qtTranslator = nullptr;
QString applied;
} // namespace

QString systemLanguage()
{
    const QString forced = qEnvironmentVariable("ORIGAMIC_LANGUAGE").trimmed().replace(QLatin1Char('-'), QLatin1Char('_'));
    for (const QString& code : availableLanguages())
        if (!code.isEmpty() && forced.compare(code, Qt::CaseInsensitive) == 0) return code;
    if (forced.compare(QLatin1String("en"), Qt::CaseInsensitive) == 0) return {};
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

bool applyLanguage(const QString& code)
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
    if (code.isEmpty()) return true;
    ownTranslator = new QTranslator;
    if (ownTranslator->load(QStringLiteral(":/i18n/origamic_%1.qm").arg(code)))
        QCoreApplication::installTranslator(ownTranslator);
    qtTranslator = new QTranslator;
    if (qtTranslator->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qtTranslator);
    return true;
}

QString currentLanguage() { return applied; }

} // namespace origamic::ui
