// End to end: `origamic suggest` writes its cards, each accepted by the independent checker, and
// `origamic generate --from-suggestion` (or the printed options) remakes one byte for byte.
#include "RunProcess.h"
#include "SvgChecker.h"
#include "TestPaths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p)
{
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string cli() { return "ORIGAMIC_LANGUAGE=en " + quoted(cliProgram().string()); }

/// One suggest run on the bunny at a low resolution, shared by the tests below.
const fs::path& suggestedDir()
{
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("origamic-suggest-" + std::to_string(::getpid()));
        fs::remove_all(d);
        const auto r = runCommand(cli() + " suggest " + quoted(sampleModel().string())
                                  + " --orient +y,+z --px-per-mm 2 --candidates 8 --full 3 -n 2 -o " + quoted(d.string()));
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find("score = L + 0.5*D"), std::string::npos) << r.output;  // the formula is printed
        EXPECT_NE(r.output.find("rank  score  layers"), std::string::npos) << r.output;
        // Whether the search gained 2 layers over the bunny's own parameters, or why it did not.
        EXPECT_NE(r.output.find(" than your parameters ("), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("] 11/11"), std::string::npos) << "no progress bar when stdout is not a terminal";
        return d;
    }();
    return dir;
}

} // namespace

TEST(Suggest, WritesEachCardAndTheCheckerAcceptsIt)
{
    const fs::path& dir = suggestedDir();
    EXPECT_TRUE(fs::exists(dir / "contact-sheet.png"));
    EXPECT_GT(fs::file_size(dir / "contact-sheet.png"), 1000u);
    for (const char* n : {"1", "2"}) {
        for (const char* f : {"card.svg", "card.png", "report.json", "suggestion.json"})
            EXPECT_TRUE(fs::exists(dir / n / f)) << n << "/" << f;
        const auto check = origamic::checker::checkCardSvgFile((dir / n / "card.svg").string());
        EXPECT_TRUE(check.readable && check.valid && check.rigid) << n << ": " << origamic::checker::formatReport(check);
        const auto s = nlohmann::json::parse(readFile(dir / n / "suggestion.json"));
        EXPECT_EQ(s.at("rank"), std::stoi(n));
        EXPECT_GT(s.at("light").at(2).get<double>(), 0);
        EXPECT_TRUE(s.at("score").at("total").is_number());
    }
    EXPECT_FALSE(fs::exists(dir / "3"));
    const auto first = nlohmann::json::parse(readFile(dir / "1" / "suggestion.json"));
    const auto second = nlohmann::json::parse(readFile(dir / "2" / "suggestion.json"));
    EXPECT_GE(first.at("score").at("total").get<double>(), second.at("score").at("total").get<double>());
}

TEST(Suggest, FromSuggestionRemakesTheSameSvg)
{
    const fs::path& dir = suggestedDir();
    const fs::path out = dir / "remade.svg";
    for (const char* n : {"1", "2"}) {
        fs::remove(out);
        const auto r = runCommand(cli() + " generate --from-suggestion " + quoted((dir / n).string()) + " -o " + quoted(out.string()));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(readFile(out), readFile(dir / n / "card.svg")) << n;
    }
    // The printed parameters, as plain generate options, make the same card too.
    const auto s = nlohmann::json::parse(readFile(dir / "2" / "suggestion.json"));
    std::string options;
    for (const auto& a : s.at("arguments")) options.append(" ").append(quoted(a.get<std::string>()));
    fs::remove(out);
    const auto r = runCommand(cli() + " generate " + quoted(sampleModel().string()) + options + " -o " + quoted(out.string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(readFile(out), readFile(dir / "2" / "card.svg"));
}

TEST(Suggest, BadArgumentsNameTheOption)
{
    const std::string o = quoted((fs::temp_directory_path() / "origamic-suggest-bad").string());
    for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
             {"-n 0 -o", "-n"},
             {"-n 8 --full 6 -o", "-n (8) must not exceed --full (6)"},
             {"--max-turn 40 -o", "--max-turn"},
             {"--merge 1,1+2,2 -o", "--merge"},
             {"--threads 0 -o", "--threads"},
             {"", "no output directory"}}) {
        std::string command = cli();
        command.append(" suggest ").append(args);
        if (!args.empty()) command.append(" ").append(o);
        const auto r = runCommand(command);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    }
    const auto r = runCommand(cli() + " generate --from-suggestion /nonexistent -o /tmp/x.svg");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("--from-suggestion"), std::string::npos) << r.output;
}
