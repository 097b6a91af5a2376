// The command-line tool as a user meets it: exit codes, messages, the files it writes.
#include "RunProcess.h"
#include "TestPaths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

std::string cli() { return quoted(cliProgram().string()); }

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
