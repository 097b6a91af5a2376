// ui/locale: how both programs read a language name, the ORIGAMIC_LANGUAGE and
// ORIGAMIC_TRANSLATION_FILE overrides, the printed card's English words, the bundled sample and the
// English plural forms of %n messages.
#include "locale/BundledSample.h"
#include "locale/Language.h"
#include "locale/Plurals.h"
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
    for (std::string PrintTexts::*text :
         {&PrintTexts::title, &PrintTexts::cut, &PrintTexts::mountain, &PrintTexts::valley, &PrintTexts::outline,
          &PrintTexts::scaleBar, &PrintTexts::instructions, &PrintTexts::assemblyTitle, &PrintTexts::openedCaption,
          &PrintTexts::halfOpenCaption, &PrintTexts::cardSize, &PrintTexts::paperAdvice})
        EXPECT_EQ(english.*text, core.*text);
    EXPECT_EQ(english.steps, core.steps);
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

TEST(Plurals, EnglishSaysOneLayerAndOneVertex)
{
    int argc = 1;
    char name[] = "test_language";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);  // EnglishPlurals installs itself as the application starts
    ASSERT_TRUE(applyLanguage(QString()));
    const auto tr = [](const char* context, const char* source, int n) {
        return QCoreApplication::translate(context, source, nullptr, n).toStdString();
    };
    EXPECT_EQ(tr("origamic::ui::MainWindow", "Rigid card: %n layer(s)", 1), "Rigid card: 1 layer");
    EXPECT_EQ(tr("origamic::ui::MainWindow", "Rigid card: %n layer(s)", 4), "Rigid card: 4 layers");
    EXPECT_EQ(tr("origamic::ui::MainWindow", "Rigid card: %n layer(s)", 0), "Rigid card: 0 layers");
    EXPECT_EQ(tr("SegmentCommand", "%n vert(ex|ices)", 1), "1 vertex");
    EXPECT_EQ(tr("SegmentCommand", "%n vert(ex|ices)", 3), "3 vertices");
    EXPECT_EQ(tr("origamic::ui::TeachingPanel", "The physical test agrees: patch(es) %1 can move.", 1),
              "The physical test agrees: patch %1 can move.");
    // Parentheses that are not an ending, and messages without a count, are left as they are.
    EXPECT_EQ(englishPluralForm(QStringLiteral("read %1: %2 (%4 degenerate skipped)"), 1).toStdString(),
              "read %1: %2 (%4 degenerate skipped)");
    EXPECT_EQ(QCoreApplication::translate("origamic::ui::MainWindow", "layer(s)").toStdString(), "layer(s)");
    // Still English where a language has no translation of the message yet.
    ASSERT_TRUE(applyLanguage(QStringLiteral("zh_CN")));
    EXPECT_EQ(tr("origamic::ui::MainWindow", "Rigid card: %n layer(s)", 1), "Rigid card: 1 layer");
    ASSERT_TRUE(applyLanguage(QString()));
}
