// ui/locale: how both programs read a language name, the ORIGAMIC_LANGUAGE and
// ORIGAMIC_TRANSLATION_FILE overrides, the printed card's English words and the bundled sample.
#include "locale/BundledSample.h"
#include "locale/Language.h"
#include "locale/PrintTexts.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <gtest/gtest.h>

#include <cstdlib>

using namespace origamic;
using namespace origamic::ui;

TEST(Language, NamesAreReadAsUsersWriteThem)
{
    EXPECT_EQ(languageOf(QStringLiteral("zh-cn")), QStringLiteral("zh_CN"));
    EXPECT_EQ(languageOf(QStringLiteral("ZH_tw")), QStringLiteral("zh_TW"));
    EXPECT_EQ(languageOf(QStringLiteral(" en ")), QString());
    EXPECT_EQ(languageOf(QStringLiteral("fr")), std::nullopt);
    EXPECT_EQ(languageOf(QString()), std::nullopt);
}

TEST(Language, OrigamicLanguageWinsOverTheSystemWhenItNamesALanguage)
{
    setenv("ORIGAMIC_LANGUAGE", "zh-TW", 1);
    EXPECT_EQ(systemLanguage(), QStringLiteral("zh_TW"));
    setenv("ORIGAMIC_LANGUAGE", "fr", 1);  // ignored: the system locale decides
    EXPECT_TRUE(availableLanguages().contains(systemLanguage())) << systemLanguage().toStdString();
    unsetenv("ORIGAMIC_LANGUAGE");
}

TEST(Language, UnknownCodeIsRefusedAndKeepsTheCurrentLanguage)
{
    ASSERT_TRUE(applyLanguage(QString()));
    EXPECT_FALSE(applyLanguage(QStringLiteral("fr")));
    EXPECT_EQ(currentLanguage(), QString());
}

TEST(Language, TranslationFileThatCannotBeLoadedIsNamed)
{
    setenv("ORIGAMIC_TRANSLATION_FILE", "/nonexistent/origamic_test.qm", 1);
    QString problem;
    EXPECT_TRUE(applyLanguage(QString(), &problem));
    unsetenv("ORIGAMIC_TRANSLATION_FILE");
    EXPECT_TRUE(problem.contains(QStringLiteral("/nonexistent/origamic_test.qm"))) << problem.toStdString();
    EXPECT_TRUE(problem.contains(QStringLiteral("ORIGAMIC_TRANSLATION_FILE"))) << problem.toStdString();
}

TEST(PrintTexts, EnglishWordsAreCoresDefaults)
{
    ASSERT_TRUE(applyLanguage(QString()));
    const PrintTexts english = printTexts(), core;
    EXPECT_EQ(english.title, core.title);
    EXPECT_EQ(english.cut, core.cut);
    EXPECT_EQ(english.mountain, core.mountain);
    EXPECT_EQ(english.valley, core.valley);
    EXPECT_EQ(english.outline, core.outline);
    EXPECT_EQ(english.scaleBar, core.scaleBar);
    EXPECT_EQ(english.instructions, core.instructions);
}

TEST(BundledSample, IsFoundFromABuildTree)
{
    int argc = 1;
    char name[] = "test_language";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    const QString path = bundledSamplePath();
    EXPECT_TRUE(QFileInfo(path).isFile()) << path.toStdString();
    EXPECT_TRUE(path.endsWith(QStringLiteral("bunny.obj"))) << path.toStdString();
}
