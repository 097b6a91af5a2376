// End to end: `origamic generate` on real meshes, its SVG judged only by the independent checker.
#include "RunProcess.h"
#include "SvgChecker.h"
#include "TestPaths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

struct Model {
    std::string name;
    fs::path path;
    std::string orient;  ///< UP,FRONT so the front view is the animal's side (shared/DATA.md).
    /// Layers the refinement keeps rigid at least: layers it stands on the ground with strips of
    /// their own instead of merging them away (docs/results.md).
    std::size_t minLayers = 1;
};

std::vector<Model> models()
{
    return {{"bunny", sampleModel(), "+y,+z", 1},
            {"cow", cgalMesh("cow.off"), "+y,+z", 2},
            {"elephant", cgalMesh("elephant.off"), "+y,+z", 3},
            {"dino", cgalMesh("dino.off"), "+y,+x", 1},
            {"pig", cgalMesh("pig.off"), "+y,+z", 3}};
}

/// Names the model in test output instead of dumping its bytes.
void PrintTo(const Model& m, std::ostream* os) { *os << m.name; }

class Generate : public ::testing::TestWithParam<Model> {};

TEST_P(Generate, WritesARigidCardThatTheCheckerAccepts)
{
    const Model& m = GetParam();
    ASSERT_TRUE(fs::exists(m.path)) << m.path << " is missing: the test set-up unpacks libcgal-demo's meshes";
    const fs::path dir = fs::temp_directory_path() / ("origamic-e2e-" + m.name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path svg = dir / "card.svg", report = dir / "card.json";
    const auto r = runCommand(quoted(cliProgram().string()) + " generate " + quoted(m.path.string()) + " --orient "
                              + m.orient + " -o " + quoted(svg.string()) + " --pdf " + quoted((dir / "card.pdf").string())
                              + " --dxf " + quoted((dir / "card.dxf").string()) + " --png "
                              + quoted((dir / "card.png").string()) + " --report " + quoted(report.string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("the card is rigid"), std::string::npos) << r.output;

    const auto check = origamic::checker::checkCardSvgFile(svg.string());
    ASSERT_TRUE(check.readable) << origamic::checker::formatReport(check);
    EXPECT_TRUE(check.valid) << origamic::checker::formatReport(check);
    EXPECT_TRUE(check.rigid) << origamic::checker::formatReport(check);
    EXPECT_GE(check.faces.size(), 4u);

    std::ifstream in(report);
    const auto json = nlohmann::json::parse(in);
    EXPECT_EQ(json.at("format"), "origamic-card-report");
    EXPECT_TRUE(json.at("stability").at("rigid").get<bool>());
    EXPECT_GE(json.at("layers").size(), m.minLayers);
    for (const auto& layer : json.at("layers")) EXPECT_TRUE(layer.at("rigid").get<bool>()) << layer.at("reason");
    EXPECT_GE(json.at("silhouette_iou").get<double>(), 0.85) << "the issue's target";
    for (const fs::path& p : {dir / "card.pdf", dir / "card.dxf", dir / "card.png"}) EXPECT_GT(fs::file_size(p), 100u) << p;
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, Generate, ::testing::ValuesIn(models()),
                         [](const auto& info) { return info.param.name; });

} // namespace
