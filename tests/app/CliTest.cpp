// The command-line tool as a user meets it: exit codes, messages, the files it writes.
#include "RunProcess.h"
#include "TestPaths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <tuple>
#include <vector>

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

struct UsageCase {
    std::string args, expected;
};

/// `command` followed by each case's arguments exits 2 with a message containing `expected`.
void expectUsageErrors(const std::string& command, const std::vector<UsageCase>& cases)
{
    for (const UsageCase& c : cases) {
        auto r = runCommand(command + " " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.output;
        EXPECT_TRUE(contains(r.output, c.expected)) << c.args << "\n" << r.output;
    }
}

/// `origamic generate` on the bunny at a coarse raster (quick) with extra arguments; its JSON report.
struct Generated {
    ProcessResult run;
    nlohmann::json report;
};

Generated generateBunny(const std::string& name, const std::string& extra)
{
    const fs::path dir = freshDir("edit-" + name);
    const fs::path report = dir / "card.json";
    Generated g;
    g.run = runCommand(cli() + " generate --px-per-mm 2 -o " + quoted((dir / "card.svg").string()) + " --report "
                       + quoted(report.string()) + " " + extra);
    std::ifstream in(report);
    if (in) g.report = nlohmann::json::parse(in);
    return g;
}

std::string point(const nlohmann::json& layer)
{
    return std::to_string(layer.at("anchor").at("x").get<double>()) + ","
        + std::to_string(layer.at("anchor").at("y").get<double>());
}

/// The initial layer whose anchor lies within 0.5 mm of `anchor`, or null.
const nlohmann::json* layerNear(const nlohmann::json& report, const nlohmann::json& anchor)
{
    for (const auto& l : report.at("initial_layers"))
        if (std::hypot(l.at("anchor").at("x").get<double>() - anchor.at("x").get<double>(),
                       l.at("anchor").at("y").get<double>() - anchor.at("y").get<double>())
            < 0.5)
            return &l;
    return nullptr;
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
    expectUsageErrors(cli() + " segment " + model + " -o /tmp/never-written.png", {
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
    });
}

TEST(Cli, OutputsThatCannotBeWrittenAreRefusedBeforeTheRun)
{
    // Each would have failed only after the seconds of the card's search, or destroyed a file.
    const fs::path dir = freshDir("outputs");
    const fs::path model = dir / "bunny.obj";
    fs::copy_file(sampleModel(), model);
    const std::string card = quoted((dir / "card.svg").string());
    expectUsageErrors(cli() + " generate " + quoted(model.string()), {
        {"-o /nonexistent/folder/card.svg", "-o: the folder /nonexistent/folder does not exist"},
        {"-o " + quoted(dir.string()), "-o: " + dir.string() + " is a folder, not a file"},
        {"-o " + card + " --pdf /nonexistent/card.pdf", "--pdf: the folder /nonexistent does not exist"},
        {"-o " + card + " --report " + quoted((dir / "." / "card.svg").string()), "-o and --report both name"},
        {"-o " + quoted(model.string()), "is the model itself"},
    });
    expectUsageErrors(cli() + " segment " + quoted(model.string()), {
        {"-o /nonexistent/segments.png", "-o: the folder /nonexistent does not exist"},
        {"-o " + quoted(model.string()), "is the model itself"},
        {"-o " + quoted((dir / "segments.png").string()) + " --debug-dir " + quoted(model.string()),
         "--debug-dir: " + model.string() + " is a file, not a folder"},
    });
    // suggest writes a folder of cards after minutes of search: a file in the way is refused at once.
    std::ofstream(dir / "notes.txt") << "mine";
    expectUsageErrors(cli() + " suggest " + quoted(model.string()), {
        {"-o " + quoted((dir / "notes.txt").string()), "-o: " + (dir / "notes.txt").string() + " is a file, not a folder"},
        {"-o " + quoted((dir / "notes.txt" / "cards").string()), "is a file, not a folder"},
    });
    EXPECT_EQ(readFile(model), readFile(sampleModel()));
    EXPECT_FALSE(fs::exists(dir / "card.svg"));
    EXPECT_EQ(readFile(dir / "notes.txt"), "mine");
}

TEST(Cli, MissingModelFileIsNamed)
{
    auto r = runCommand(cli() + " segment /nonexistent/cat.obj -o /tmp/x.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/cat.obj"), std::string::npos) << r.output;
}

TEST(Cli, ACardTheMachineCannotHoldIsRefusedBeforeTheModelIsRead)
{
    // 2 m x 2 m at 20 px/mm is 40000 x 20000 front-view pixels: far beyond any machine this runs on. The
    // model does not exist, so the memory error (exit 2) proves the check comes before reading it.
    const fs::path dir = freshDir("too-big");
    for (const char* command : {" generate", " segment"}) {
        auto r = runCommand(cli() + command + " /nonexistent/cat.obj --card 2000x2000 --px-per-mm 20 -o "
                            + quoted((dir / "out").string()));
        EXPECT_EQ(r.exitCode, 2) << command << r.output;
        EXPECT_TRUE(contains(r.output, "--px-per-mm: a 2000 x 2000 mm card at 20 px/mm (40000 x 20000 pixels) needs about"))
            << r.output;
        EXPECT_TRUE(contains(r.output, "GiB of memory; this machine has")) << r.output;
        EXPECT_FALSE(contains(r.output, "cat.obj")) << r.output;
        EXPECT_FALSE(fs::exists(dir / "out"));
    }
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

TEST(CliSizes, PostcardOnA5)
{
    // A postcard-sized sheet (100 x 148 mm) printed 1:1 on A5 (148 x 210 mm, 419.528 x 595.276 pt).
    const fs::path dir = freshDir("postcard");
    const Generated g = generateBunny("postcard", "--card postcard --paper a5 --pdf " + quoted((dir / "card.pdf").string()));
    ASSERT_EQ(g.run.exitCode, 0) << g.run.output;
    EXPECT_EQ(g.report.at("sheet").at("width"), 100.0);
    EXPECT_EQ(g.report.at("sheet").at("height"), 148.0);
    EXPECT_EQ(g.report.at("parameters").at("card-width"), 100.0);
    const ProcessResult info = runCommand("pdfinfo " + quoted((dir / "card.pdf").string()));
    EXPECT_NE(info.output.find("419.528 x 595.276"), std::string::npos) << info.output;
}

TEST(CliSizes, CardPresetsAndSizesByNumber)
{
    const std::vector<std::tuple<std::string, double, double>> sizes{{"a6", 105, 148}, {"A5", 148, 210}, {"120x160", 120, 160}};
    for (const auto& [card, width, height] : sizes) {
        const Generated g = generateBunny("card-" + card, "--card " + card);
        ASSERT_EQ(g.run.exitCode, 0) << card << "\n" << g.run.output;
        EXPECT_EQ(g.report.at("sheet").at("width"), width) << card;
        EXPECT_EQ(g.report.at("sheet").at("height"), height) << card;
    }
}

TEST(CliSizes, UnknownSizesNameTheChoices)
{
    expectUsageErrors(cli() + " generate -o " + quoted((freshDir("sizes-bad") / "card.svg").string()), {
        {"--paper a3", "--paper: expected a4, letter, a5, got \"a3\""},
        {"--card poster", "--card: expected WIDTHxHEIGHT"},
    });
    // A postcard's PDF on A5 fits; the default 150 x 200 mm sheet does not, and the error says so.
    const fs::path dir = freshDir("a5-too-small");
    const ProcessResult r = runCommand(cli() + " generate --px-per-mm 2 -o " + quoted((dir / "card.svg").string())
                                       + " --paper a5 --pdf " + quoted((dir / "card.pdf").string()));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "does not fit on A5 (148 x 210 mm)")) << r.output;
}

TEST(CliLayerEdits, HelpListsThem)
{
    auto h = runCommand(cli() + " generate --help");
    EXPECT_EQ(h.exitCode, 0);
    for (const char* option : {"--move-layer X,Y:RANK", "--delete-layer X,Y", "--remove-layer X,Y", "--merge-layers X1,Y1:X2,Y2",
                               "--hold-layer X,Y:KIND[:ARG]"})
        EXPECT_TRUE(contains(h.output, option)) << option << "\n" << h.output;
}

TEST(CliLayerEdits, BadValuesNameTheOption)
{
    expectUsageErrors(cli() + " generate -o " + quoted((freshDir("edit-bad") / "card.svg").string()), {
        {"--move-layer 1,2", "--move-layer: expected X,Y:RANK"},
        {"--move-layer 1,2:x", "--move-layer: \"x\" is not a whole number"},
        {"--move-layer 1,2:-1", "--move-layer: -1 is outside"},
        {"--move-layer 1:3", "--move-layer: a point is X,Y"},
        {"--delete-layer abc", "--delete-layer: a point is X,Y"},
        {"--remove-layer 1,y", "--remove-layer: \"y\" is not a number"},
        {"--merge-layers 1,2", "--merge-layers: expected X1,Y1:X2,Y2"},
        {"--merge-layers 1,2:3", "--merge-layers: a point is X,Y"},
        {"--delete-layer", "--delete-layer needs a value"},
        {"--hold-layer 1,2", "--hold-layer: expected X,Y:shelf:X2,Y2"},
        {"--hold-layer 1,2:float", "--hold-layer: \"float\" is not a way to hold a layer"},
        {"--hold-layer 1,2:shelf", "--hold-layer: expected X,Y:shelf:X2,Y2"},
        {"--hold-layer 1,2:auto:3", "--hold-layer: expected"},
        {"--hold-layer 1,2:rank:x", "--hold-layer: \"x\" is not a whole number"},
        {"--hold-layer 1,2:strip:left", "--hold-layer: \"left\" is not a number"},
    });
}

TEST(CliLayerEdits, HoldLayerBuildsAChosenStripOrSaysWhyNot)
{
    // At the default raster: a layer the program stands on a strip gets the strip the user asks
    // for, 10 mm to the side; the report marks it chosen. The thesis' segments alone: the strip
    // layer is the one of that card.
    const fs::path dir = freshDir("hold");
    const auto generate = [&](const std::string& name, const std::string& extra) {
        Generated g;
        g.run = runCommand(cli() + " generate --depth-band 0 -o " + quoted((dir / (name + ".svg")).string()) + " --report "
                           + quoted((dir / (name + ".json")).string()) + " " + extra);
        std::ifstream in(dir / (name + ".json"));
        if (in) g.report = nlohmann::json::parse(in);
        return g;
    };
    const Generated plain = generate("plain", "");
    ASSERT_EQ(plain.run.exitCode, 0) << plain.run.output;
    const nlohmann::json* strip = nullptr;
    for (const auto& l : plain.report.at("layers")) {
        const std::string kind = l.at("held_by").at("kind");
        if (kind == "support strip" || kind == "ground strip") strip = &l;
        EXPECT_FALSE(l.at("held_by").at("chosen").get<bool>()) << "nothing was chosen";
    }
    ASSERT_NE(strip, nullptr) << "the bunny has no layer on a strip:\n" << plain.run.output;
    const double x = strip->at("anchor").at("x").get<double>() + 10;
    const Generated chosen = generate("chosen", "--hold-layer " + point(*strip) + ":strip:" + std::to_string(x));
    ASSERT_EQ(chosen.run.exitCode, 0) << chosen.run.output;
    EXPECT_TRUE(contains(chosen.run.output, "a strip you chose")) << chosen.run.output;
    int chosenLayers = 0;
    for (const auto& l : chosen.report.at("layers"))
        if (l.at("held_by").at("chosen").get<bool>()) {
            ++chosenLayers;
            EXPECT_TRUE(contains(l.at("held_by").at("kind").get<std::string>(), "strip")) << l.dump();
            EXPECT_TRUE(contains(l.at("held_by").at("description").get<std::string>(), "as you chose")) << l.dump();
        }
    EXPECT_EQ(chosenLayers, 1) << chosen.run.output;
    EXPECT_NE(readFile(dir / "chosen.svg"), readFile(dir / "plain.svg")) << "the choice changed the card";

    // A strip that would pass behind a layer in front cannot be built: the output says so, and
    // the card is the program's own. The bunny's ears stand behind its head on the head's shelf,
    // with the head below them; a shelf layer with a column below it gets the strip instead.
    const Generated coarse = generateBunny("hold-plain", "");
    ASSERT_EQ(coarse.run.exitCode, 0) << coarse.run.output;
    bool refusedOne = false;
    int shelves = 0;
    for (const auto& l : coarse.report.at("layers")) {
        if (l.at("held_by").at("kind") != "shelf") continue;
        ++shelves;
        const Generated r = generateBunny("hold-refused", "--hold-layer " + point(l) + ":strip");
        ASSERT_EQ(r.run.exitCode, 0) << r.run.output;
        if (contains(r.run.output, "could not be built")) {
            refusedOne = true;
            EXPECT_EQ(r.report.at("layers").size(), coarse.report.at("layers").size()) << r.run.output;
        } else {
            EXPECT_TRUE(contains(r.run.output, "a strip you chose")) << r.run.output;
        }
    }
    ASSERT_GT(shelves, 0) << coarse.run.output;
    EXPECT_TRUE(refusedOne) << "every shelf layer of the bunny had a column for a strip:\n" << coarse.run.output;
}

TEST(CliLayerEdits, DeleteAndRemoveLeaveOneLayerFewer)
{
    const Generated plain = generateBunny("plain", "");
    ASSERT_EQ(plain.run.exitCode, 0) << plain.run.output;
    const auto& initial = plain.report.at("initial_layers");
    ASSERT_GE(initial.size(), 2u) << plain.run.output;
    // The smallest layer: deleting it is the edit a user makes to drop a fragment.
    const nlohmann::json* smallest = &initial[0];
    for (const auto& l : initial)
        if (l.at("area_mm2").get<double>() < smallest->at("area_mm2").get<double>()) smallest = &l;

    const Generated deleted = generateBunny("delete", "--delete-layer " + point(*smallest));
    ASSERT_FALSE(deleted.report.is_null()) << deleted.run.output;
    EXPECT_FALSE(contains(deleted.run.output, "refused")) << deleted.run.output;
    EXPECT_EQ(deleted.report.at("initial_layers").size(), initial.size() - 1) << deleted.run.output;
    EXPECT_EQ(layerNear(deleted.report, smallest->at("anchor")), nullptr) << "its pixels joined a neighbour";

    const Generated removed = generateBunny("remove", "--remove-layer " + point(*smallest));
    ASSERT_FALSE(removed.report.is_null()) << removed.run.output;
    EXPECT_EQ(removed.report.at("initial_layers").size(), initial.size() - 1) << removed.run.output;
    auto area = [](const nlohmann::json& layers) {
        double a = 0;
        for (const auto& l : layers) a += l.at("area_mm2").get<double>();
        return a;
    };
    // Deleting keeps the silhouette's area; removing cuts the layer's area off the card.
    EXPECT_NEAR(area(deleted.report.at("initial_layers")), area(initial), 1e-6);
    EXPECT_NEAR(area(removed.report.at("initial_layers")), area(initial) - smallest->at("area_mm2").get<double>(), 1e-6);
}

TEST(CliLayerEdits, MergeJoinsTwoNeighbours)
{
    const Generated plain = generateBunny("merge-plain", "");
    ASSERT_EQ(plain.run.exitCode, 0) << plain.run.output;
    const auto& initial = plain.report.at("initial_layers");
    ASSERT_GE(initial.size(), 2u) << plain.run.output;
    // Layer 1 and the first other layer it borders (a merge of non-neighbours is refused with a note).
    bool merged = false;
    for (std::size_t j = 1; j < initial.size() && !merged; ++j) {
        const Generated g = generateBunny("merge-" + std::to_string(j),
                                          "--merge-layers " + point(initial[0]) + ":" + point(initial[j]));
        ASSERT_FALSE(g.report.is_null()) << g.run.output;
        if (contains(g.run.output, "refused: the layers at")) {
            EXPECT_EQ(g.report.at("initial_layers").size(), initial.size()) << "a refused merge changes nothing";
            continue;
        }
        merged = true;
        EXPECT_EQ(g.report.at("initial_layers").size(), initial.size() - 1) << g.run.output;
    }
    EXPECT_TRUE(merged) << "layer 1 borders no other layer";
}

TEST(CliLayerEdits, MoveChangesTheRank)
{
    const Generated plain = generateBunny("move-plain", "");
    ASSERT_EQ(plain.run.exitCode, 0) << plain.run.output;
    const auto& initial = plain.report.at("initial_layers");
    ASSERT_GE(initial.size(), 2u) << plain.run.output;
    bool moved = false;
    // Ranks a neighbour already holds are refused with a note and change nothing; the small
    // layers (the last ids here) border few others, so one of their moves must take.
    for (std::size_t i = initial.size(); i-- > 0 && !moved;) {
        const nlohmann::json& layer = initial[i];
        const int rank = layer.at("depth_rank").get<int>();
        for (int to = 0; to < static_cast<int>(initial.size()) && !moved; ++to) {
            if (to == rank) continue;
            const Generated g = generateBunny("move-" + std::to_string(i) + "-" + std::to_string(to),
                                              "--move-layer " + point(layer) + ":" + std::to_string(to));
            ASSERT_FALSE(g.report.is_null()) << g.run.output;
            const nlohmann::json* after = layerNear(g.report, layer.at("anchor"));
            ASSERT_NE(after, nullptr) << g.run.output;
            if (contains(g.run.output, "refused")) {
                EXPECT_EQ(after->at("depth_rank").get<int>(), rank) << g.run.output;
                continue;
            }
            moved = true;
            EXPECT_EQ(after->at("depth_rank").get<int>(), to) << g.run.output;
        }
    }
    EXPECT_TRUE(moved) << "every move was refused";
}

TEST(Cli, BrokenMeshesFailWithTheirErrorNotACrash)
{
    // Each file under tests/core/mesh/broken once crashed `origamic segment` (an abort or a segfault).
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(brokenMeshDir())) {
        const fs::path model = entry.path();
        SCOPED_TRACE(model.filename().string());
        ++files;
        auto r = runCommand(cli() + " segment " + quoted(model.string()) + " -o /tmp/never-written.png");
        EXPECT_EQ(r.exitCode, 1) << r.output;  // -1 when a signal ended it
        EXPECT_TRUE(contains(r.output, "error: " + model.string() + ": ")) << r.output;
    }
    EXPECT_GE(files, 23u);
}

TEST(CliDepthModes, AutoIsTheDefaultAndTheReportSaysWhichModeWasKept)
{
    const Generated searched = generateBunny("modes-auto", "--depth-band 0");
    ASSERT_EQ(searched.run.exitCode, 0) << searched.run.output;
    const auto& parameters = searched.report.at("parameters");
    EXPECT_EQ(parameters.at("depth-mode-search"), "auto");
    const std::string kept = parameters.at("depth-mode").get<std::string>();
    EXPECT_TRUE(kept == "rank" || kept == "longest-path") << kept;
    const auto& log = searched.report.at("refinement");
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.front().get<std::string>(), "layers quantized 2 ways, the best card kept (" + kept + "):");
    // The kept mode, given by hand, makes the same card.
    const Generated fixed = generateBunny("modes-fixed", "--depth-band 0 --depth-mode " + kept);
    ASSERT_EQ(fixed.run.exitCode, 0) << fixed.run.output;
    EXPECT_EQ(fixed.report.at("parameters").at("depth-mode-search"), "off");
    EXPECT_EQ(fixed.report.at("parameters").at("depth-mode"), kept);
    EXPECT_EQ(fixed.report.at("layers").size(), searched.report.at("layers").size());
    EXPECT_EQ(fixed.report.at("silhouette_iou"), searched.report.at("silhouette_iou"));
    expectUsageErrors(cli() + " generate -o " + quoted((freshDir("modes-bad") / "card.svg").string()), {
        {"--depth-mode often", "--depth-mode: expected auto, rank, longest-path or measured, got \"often\""},
    });
}

TEST(CliDepthBands, AutoIsTheDefaultAndTheReportSaysWhichCutWasKept)
{
    const Generated searched = generateBunny("bands-auto", "");
    ASSERT_EQ(searched.run.exitCode, 0) << searched.run.output;
    EXPECT_EQ(searched.report.at("parameters").at("depth-band-search"), "auto");
    const double kept = searched.report.at("parameters").at("depth-band").get<double>();
    const auto& log = searched.report.at("refinement");
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.front().get<std::string>().rfind("segments cut ", 0), 0u) << log.front();
    EXPECT_TRUE(contains(searched.run.output, "refinement: segments cut ")) << searched.run.output;
    // The kept band, given by hand, makes the same card.
    const Generated fixed = generateBunny("bands-fixed", "--depth-band " + std::to_string(kept));
    ASSERT_EQ(fixed.run.exitCode, 0) << fixed.run.output;
    EXPECT_EQ(fixed.report.at("parameters").at("depth-band-search"), "off");
    EXPECT_EQ(fixed.report.at("layers").size(), searched.report.at("layers").size());
    EXPECT_EQ(fixed.report.at("silhouette_iou"), searched.report.at("silhouette_iou"));
    expectUsageErrors(cli() + " generate -o " + quoted((freshDir("bands-bad") / "card.svg").string()), {
        {"--depth-band often", "--depth-band: \"often\" is neither auto nor a depth in mm"},
        {"--depth-band -2", "--depth-band: -2 is outside [0, 1000]"},
    });
}
