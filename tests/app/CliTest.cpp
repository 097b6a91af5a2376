// The command-line tool as a user meets it: exit codes, messages, the files it writes.
#include "RunProcess.h"
#include "TestPaths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

// English (the source language) unless a test asks otherwise, whatever the machine's locale.
std::string cli() { return "ORIGAMIC_LANGUAGE=en " + quoted(cliProgram().string()); }
std::string cliIn(const std::string& language)
{
    return "ORIGAMIC_LANGUAGE=" + language + " " + quoted(cliProgram().string());
}
std::string cliWithSystemLocale(const std::string& locale)
{
    return "env -u ORIGAMIC_LANGUAGE LC_ALL=" + locale + " LANG=" + locale + " " + quoted(cliProgram().string());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string readFile(const fs::path& p)
{
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::size_t countOf(const std::string& text, const std::string& part)
{
    std::size_t n = 0;
    for (auto pos = text.find(part); pos != std::string::npos; pos = text.find(part, pos + part.size())) ++n;
    return n;
}

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("origamic-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

bool isPng(const fs::path& p)
{
    std::ifstream f(p, std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    return f.gcount() == 8 && std::string(sig + 1, 3) == "PNG";
}

} // namespace

TEST(Cli, VersionAndHelpExitZero)
{
    auto v = runCommand(cli() + " --version");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.output.find("origamic " ORIGAMIC_VERSION), std::string::npos) << v.output;

    auto h = runCommand(cli() + " segment --help");
    EXPECT_EQ(h.exitCode, 0);
    EXPECT_NE(h.output.find("--canny-high"), std::string::npos) << h.output;
    EXPECT_NE(h.output.find("--merge"), std::string::npos) << h.output;
}

TEST(Cli, NoCommandOrUnknownCommandIsUsageError)
{
    EXPECT_EQ(runCommand(cli()).exitCode, 2);
    auto r = runCommand(cli() + " fold");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.output.find("unknown command \"fold\""), std::string::npos) << r.output;
}

TEST(Cli, BadArgumentsNameTheOption)
{
    const std::string model = quoted(sampleModel().string());
    struct Case {
        std::string args, expected;
    } cases[] = {
        {"--k 1.5", "--k: 1.5 is outside [0, 1]"},
        {"--k banana", "--k: \"banana\" is not a number"},
        {"--orient +y,+y", "must be perpendicular"},
        {"--orient up,+z", "axes are +x"},
        {"--light 0,0,0", "must not be zero"},
        {"--rotate 1,2", "expected three numbers"},
        {"--card 150", "WIDTHxHEIGHT"},
        {"--merge 1,2", "at least two points"},
        {"--canny-high 0.1 --canny-low 0.2", "must not exceed"},
        {"--erode -1", "--erode: -1 is outside"},
        {"--frobnicate 3", "unknown option --frobnicate"},
        {"--k", "--k needs a value"},
    };
    for (const auto& c : cases) {
        auto r = runCommand(cli() + " segment " + model + " -o /tmp/never-written.png " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    }
}

TEST(Cli, MissingModelFileIsNamed)
{
    auto r = runCommand(cli() + " segment /nonexistent/cat.obj -o /tmp/x.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/cat.obj"), std::string::npos) << r.output;
}

TEST(Cli, SegmentsTheBunnyWithDefaults)
{
    const fs::path dir = freshDir("segment");
    auto r = runCommand(cli() + " segment " + quoted(sampleModel().string()) + " -o " + quoted((dir / "s.png").string())
                        + " --debug-dir " + quoted((dir / "stages").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("3674 triangles"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" segments"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("stage edges:"), std::string::npos) << r.output;
    EXPECT_TRUE(isPng(dir / "s.png"));
    EXPECT_TRUE(isPng(dir / "stages" / "segments.png"));
    EXPECT_TRUE(isPng(dir / "stages" / "shading.png"));
}

TEST(CliTranslations, SegmentHelpInSimplifiedChinese)
{
    auto h = runCommand(cliIn("zh_CN") + " segment --help");
    EXPECT_EQ(h.exitCode, 0) << h.output;
    EXPECT_TRUE(contains(h.output, "用法：origamic segment [MODEL] [选项]")) << h.output;
    EXPECT_TRUE(contains(h.output, "双阶着色阈值，n.l >= k 视为受光")) << h.output;
    EXPECT_TRUE(contains(h.output, "  --canny-high H        Canny 高阈值，0..1（默认 0.25）")) << h.output;
    EXPECT_TRUE(contains(h.output, "--merge")) << h.output;
    EXPECT_FALSE(contains(h.output, "bi-level shading")) << h.output;
}

TEST(CliTranslations, SegmentHelpInTraditionalChinese)
{
    auto h = runCommand(cliIn("zh_TW") + " segment --help");
    EXPECT_EQ(h.exitCode, 0) << h.output;
    EXPECT_TRUE(contains(h.output, "用法：origamic segment [MODEL] [選項]")) << h.output;
    EXPECT_TRUE(contains(h.output, "雙階著色門檻值，n.l >= k 視為受光")) << h.output;
    EXPECT_TRUE(contains(h.output, "  --canny-high H        Canny 高門檻值，0..1（預設 0.25）")) << h.output;
    EXPECT_FALSE(contains(h.output, "bi-level shading")) << h.output;
}

TEST(CliTranslations, GenerateHelpUsesThePaperTerms)
{
    auto cn = runCommand(cliIn("zh_CN") + " generate --help");
    EXPECT_EQ(cn.exitCode, 0) << cn.output;
    EXPECT_TRUE(contains(cn.output, "切割线、山折线、谷折线与轮廓线图层")) << cn.output;
    EXPECT_TRUE(contains(cn.output, "水平连接的最大侵蚀分数，式 5.5")) << cn.output;
    auto tw = runCommand(cliIn("zh_TW") + " generate --help");
    EXPECT_EQ(tw.exitCode, 0) << tw.output;
    EXPECT_TRUE(contains(tw.output, "切割線、山摺線、谷摺線與輪廓線圖層")) << tw.output;
    EXPECT_TRUE(contains(tw.output, "水平連接的最大侵蝕分數，式 5.5")) << tw.output;
}

TEST(CliTranslations, ErrorsAreTranslatedButKeepTheOptionName)
{
    const std::string args = " segment " + quoted(sampleModel().string()) + " -o /tmp/never-written.png --k 2";
    auto cn = runCommand(cliIn("zh_CN") + args);
    EXPECT_EQ(cn.exitCode, 2) << cn.output;
    EXPECT_TRUE(contains(cn.output, "origamic segment：--k：2 超出范围 [0, 1]")) << cn.output;
    EXPECT_TRUE(contains(cn.output, "请运行“origamic segment --help”查看帮助。")) << cn.output;
    EXPECT_FALSE(contains(cn.output, "is outside")) << cn.output;

    auto tw = runCommand(cliIn("zh_TW") + args);
    EXPECT_EQ(tw.exitCode, 2) << tw.output;
    EXPECT_TRUE(contains(tw.output, "origamic segment：--k：2 超出範圍 [0, 1]")) << tw.output;
    EXPECT_TRUE(contains(tw.output, "請執行「origamic segment --help」查看說明。")) << tw.output;

    auto en = runCommand(cliIn("en") + args);
    EXPECT_EQ(en.exitCode, 2) << en.output;
    EXPECT_TRUE(contains(en.output, "--k: 2 is outside [0, 1]")) << en.output;
}

TEST(CliTranslations, SystemLocalePicksTheScript)
{
    // zh_TW and zh_HK read Traditional Chinese, other Chinese locales Simplified, anything else English.
    struct Case {
        std::string locale, expected;
    } cases[] = {
        {"zh_TW.UTF-8", "雙階著色門檻值"},
        {"zh_HK.UTF-8", "雙階著色門檻值"},
        {"zh_CN.UTF-8", "双阶着色阈值"},
        {"zh_SG.UTF-8", "双阶着色阈值"},
        {"de_DE.UTF-8", "bi-level shading threshold"},
    };
    for (const auto& c : cases) {
        auto h = runCommand(cliWithSystemLocale(c.locale) + " segment --help");
        EXPECT_EQ(h.exitCode, 0) << c.locale << "\n" << h.output;
        EXPECT_TRUE(contains(h.output, c.expected)) << c.locale << "\n" << h.output;
    }
}

TEST(CliTranslations, EveryMessageIsTranslated)
{
    for (const char* name : {"origamic_zh_CN.ts", "origamic_zh_TW.ts"}) {
        const fs::path ts = fs::path(ORIGAMIC_TRANSLATIONS_DIR) / name;
        const std::string text = readFile(ts);
        ASSERT_FALSE(text.empty()) << ts;
        const std::size_t messages = countOf(text, "<message");
        EXPECT_GT(messages, 50u) << ts;
        EXPECT_EQ(countOf(text, "unfinished"), 0u) << ts << " has untranslated messages";
        EXPECT_EQ(countOf(text, "type=\"vanished\""), 0u) << ts;
        EXPECT_EQ(countOf(text, "type=\"obsolete\""), 0u) << ts;
        EXPECT_EQ(countOf(text, "<translation></translation>"), 0u) << ts << " has empty translations";
        EXPECT_EQ(countOf(text, "<translation>"), messages) << ts;
    }
}
