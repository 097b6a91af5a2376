// The command-line tool's languages: under the pseudo locale every line it prints went through tr(), the
// --language option picks the translation, and the PDF's legend and instructions come out in the chosen
// language (read back with pdftotext, compared with the .ts files' own translations), on both pages.
#include "PseudoLocale.h"
#include "RunProcess.h"
#include "TestPaths.h"

#include <QFile>
#include <QRegularExpression>
#include <QString>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <vector>
#include <unistd.h>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

std::string cli() { return quoted(cliProgram().string()); }
std::string underPseudoLocale()
{
    return "ORIGAMIC_LANGUAGE=en ORIGAMIC_TRANSLATION_FILE=" + quoted(pseudoTranslationFile().toStdString()) + " " +
           cli();
}

QString q(const std::string& s) { return QString::fromStdString(s); }

/// The lines of `output` that escaped translation, one per line, for the failure message.
std::string listUnmarked(const std::string& output)
{
    std::string list;
    for (const QString& line : unmarkedLines(q(output))) list += "  " + line.toStdString() + "\n";
    return list;
}

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("origamic-i18n-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// source → translation of one context of a .ts file (ORIGAMIC_TEST_TS_DIR may point at another folder).
std::map<QString, QString> translationsOf(const std::string& tsName, const QString& context)
{
    const QString dirOverride = qEnvironmentVariable("ORIGAMIC_TEST_TS_DIR");
    QFile file((dirOverride.isEmpty() ? QStringLiteral(ORIGAMIC_TRANSLATIONS_DIR) : dirOverride) + QLatin1Char('/') +
               q(tsName));
    std::map<QString, QString> found;
    if (!file.open(QIODevice::ReadOnly)) return found;
    QXmlStreamReader xml(&file);
    QString currentContext, source;
    while (!xml.atEnd()) {
        if (!xml.readNextStartElement()) continue;
        if (xml.name() == QLatin1String("name")) currentContext = xml.readElementText();
        else if (xml.name() == QLatin1String("source")) source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation") && currentContext == context)
            found[source] = xml.readElementText();
    }
    return found;
}

QString withoutSpace(QString s) { return s.remove(QRegularExpression(QStringLiteral("\\s"))); }

/// What pdftotext reads from `pdf`, or empty when it fails.
QString pdfText(const fs::path& pdf)
{
    const ProcessResult r = runCommand(std::string(ORIGAMIC_PDFTOTEXT) + " " + quoted(pdf.string()) + " -");
    return r.exitCode == 0 ? q(r.output) : QString();
}

// The PDF's texts, in the English source of ui::printTexts().
const char* const kPrintSources[] = {"Origamic architecture card",
                                     "Cut",
                                     "Mountain fold",
                                     "Valley fold",
                                     "Sheet border",
                                     "Cut the solid lines, score and fold the dashed lines, open to 90°."};

// The assembly page's fixed texts, in the English source of ui::printTexts().
const char* const kAssemblySources[] = {
    "How to make the card", "Open at 90°", "Half open (45°)",
    "Cut the solid black lines with a craft knife on a cutting mat; do not cut the dashed lines.",
    "Score every dashed line along a ruler with a blunt point (an empty ballpoint pen).",
    "Fold the valley folds (blue, dashed) towards you.", "Fold the mountain folds (red, dash-dot) away from you.",
    "Open the card to 90° and press each layer into place; close it flat to keep it.",
    "Paper: card stock of 160–220 g/m² (about 60–80 lb cover). Thinner paper sags, thicker paper cracks along the "
    "folds."};

/// The PDF (pdftotext's `raw` text) has two pages, and the second is the assembly page in `language`:
/// each text as the .ts translates it, or its English source until it is translated, as Qt falls back.
void expectAssemblyPage(const QString& raw, const std::string& language)
{
    ASSERT_EQ(raw.count(QLatin1Char('\f')), 2) << "not two pages (pdftotext ends each with a form feed)";
    const QString first = withoutSpace(raw.section(QLatin1Char('\f'), 0, 0));
    const QString second = withoutSpace(raw.section(QLatin1Char('\f'), 1, 1));
    EXPECT_TRUE(second.contains(QStringLiteral("mm×"))) << "no card size on page 2: " << second.toStdString();
    std::map<QString, QString> translations;
    if (language != "en") translations = translationsOf("origamic_" + language + ".ts", QStringLiteral("PrintedCard"));
    for (const char* source : kAssemblySources) {
        const auto it = translations.find(QString::fromUtf8(source));
        const QString expected = withoutSpace(
            it != translations.end() && !it->second.isEmpty() ? it->second : QString::fromUtf8(source));
        EXPECT_TRUE(second.contains(expected)) << "page 2 lacks \"" << expected.toStdString() << "\"\nin: "
                                               << second.toStdString();
        EXPECT_FALSE(first.contains(expected)) << "\"" << expected.toStdString() << "\" belongs on page 2";
    }
}

} // namespace

TEST(CliPseudoLocale, EveryHelpLineIsTranslated)
{
    ASSERT_TRUE(fs::exists(pseudoTranslationFile().toStdString())) << pseudoTranslationFile().toStdString();
    for (const std::string args : {" --help", " segment --help", " generate --help"}) {
        const ProcessResult r = runCommand(underPseudoLocale() + args);
        EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("\u27e6"), std::string::npos) << "the pseudo translation was not loaded:\n" << r.output;
        EXPECT_EQ(listUnmarked(r.output), "")
            << "origamic" << args << ": these lines escaped translation (not in tr() or not in the .ts yet)";
    }
}

TEST(CliPseudoLocale, ErrorsAreTranslated)
{
    const std::string model = quoted(sampleModel().string());
    for (const std::string& args : std::vector<std::string>{" fold", " segment " + model + " -o /tmp/never.png --k 2",
                                   " generate " + model + " -o /tmp/never.svg --paper a3",
                                   " generate /nonexistent/model.obj -o /tmp/never.svg", " --language xx --help"}) {
        const ProcessResult r = runCommand(underPseudoLocale() + args);
        EXPECT_NE(r.exitCode, 0) << args << "\n" << r.output;
        EXPECT_EQ(listUnmarked(r.output), "") << "origamic" << args << ": these lines escaped translation";
    }
}

TEST(CliLanguageOption, PicksTheTranslationAndRejectsOthers)
{
    // The option wins over ORIGAMIC_LANGUAGE.
    const ProcessResult tw = runCommand("ORIGAMIC_LANGUAGE=en " + cli() + " --language zh_TW segment --help");
    EXPECT_EQ(tw.exitCode, 0) << tw.output;
    EXPECT_NE(tw.output.find("雙階著色門檻值"), std::string::npos) << tw.output;
    const ProcessResult cn = runCommand("ORIGAMIC_LANGUAGE=zh_TW " + cli() + " --language=zh_CN segment --help");
    EXPECT_EQ(cn.exitCode, 0) << cn.output;
    EXPECT_NE(cn.output.find("双阶着色阈值"), std::string::npos) << cn.output;
    const ProcessResult en = runCommand("ORIGAMIC_LANGUAGE=zh_CN " + cli() + " --language en segment --help");
    EXPECT_EQ(en.exitCode, 0) << en.output;
    EXPECT_NE(en.output.find("bi-level shading threshold"), std::string::npos) << en.output;

    const ProcessResult bad = runCommand("ORIGAMIC_LANGUAGE=en " + cli() + " --language fr segment --help");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("--language: expected en, zh_CN or zh_TW, got \"fr\""), std::string::npos) << bad.output;
    const ProcessResult missing = runCommand("ORIGAMIC_LANGUAGE=en " + cli() + " --language");
    EXPECT_EQ(missing.exitCode, 2) << missing.output;
    EXPECT_NE(missing.output.find("--language: expected"), std::string::npos) << missing.output;
}

class PdfLegend : public ::testing::TestWithParam<const char*> {};

TEST_P(PdfLegend, IsInTheChosenLanguage)
{
    if (std::string(ORIGAMIC_PDFTOTEXT).empty()) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
    const std::string language = GetParam();
    const fs::path dir = freshDir("pdf-" + language);
    const ProcessResult r = runCommand(cli() + " --language " + language + " generate " + quoted(sampleModel().string())
                                       + " -o " + quoted((dir / "card.svg").string()) + " --pdf "
                                       + quoted((dir / "card.pdf").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const QString raw = pdfText(dir / "card.pdf");
    const QString text = withoutSpace(raw.section(QLatin1Char('\f'), 0, 0));  // the legend's page
    ASSERT_FALSE(text.isEmpty()) << "pdftotext read nothing from " << (dir / "card.pdf");
    expectAssemblyPage(raw, language);

    if (language == "en") {
        for (const char* source : kPrintSources)
            EXPECT_TRUE(text.contains(withoutSpace(QString::fromUtf8(source))))
                << source << "\nin: " << text.toStdString();
        fs::remove_all(dir);
        return;
    }
    const auto translations = translationsOf("origamic_" + language + ".ts", QStringLiteral("PrintedCard"));
    ASSERT_FALSE(translations.empty()) << "no PrintedCard messages in origamic_" << language << ".ts";
    for (const char* source : kPrintSources) {
        const auto it = translations.find(QString::fromUtf8(source));
        if (it == translations.end() || it->second.isEmpty()) {
            ADD_FAILURE() << "\"" << source << "\" is not translated in origamic_" << language << ".ts yet";
            continue;
        }
        EXPECT_TRUE(text.contains(withoutSpace(it->second)))
            << "the PDF lacks \"" << it->second.toStdString() << "\" (" << source << ")\nin: " << text.toStdString();
        // The English words must be gone (unless the translation keeps them).
        if (!it->second.contains(QString::fromUtf8(source))) {
            EXPECT_FALSE(text.contains(withoutSpace(QString::fromUtf8(source)))) << source;
        }
    }
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Languages, PdfLegend, ::testing::Values("en", "zh_CN", "zh_TW"));

