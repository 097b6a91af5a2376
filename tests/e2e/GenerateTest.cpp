// End to end: `origamic generate` on real meshes, its SVG judged only by the independent checker.
#include "RunProcess.h"
#include "SvgChecker.h"
#include "TestPaths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace origamic::test;
namespace fs = std::filesystem;

namespace {

struct Model {
    std::string name;
    fs::path path;
    std::string orient;  ///< UP,FRONT so the front view is the animal's side (shared/DATA.md).
    /// Layers of at least 1 % of the card's front view that the refinement keeps rigid at least, so
    /// the count cannot slip back (docs/results.md; the target is 4).
    std::size_t minLayers = 1;
    std::string options{};  ///< More options of `generate`.
    /// Depth agreement the card keeps at least (the target is 0.5; -1: no bound).
    double minAgreement = -1;
};

std::vector<Model> models()
{
    return {{"bunny", sampleModel(), "+y,+z", 4, "", 0.5},
            {"cow", cgalMesh("cow.off"), "+y,+z", 4, "", 0.5},
            {"elephant", cgalMesh("elephant.off"), "+y,+z", 4, "", 0.5},
            {"dino", cgalMesh("dino.off"), "+y,+x", 4, "", 0.5},
            // A face seen from the front: one dome of 95 % of the view until its snout (a cap of the
            // depth bands) was split out of it again once the face stood (docs/results.md).
            {"pig", cgalMesh("pig.off"), "+y,+z", 5, "", 0.5},
            // Animals the refinement was not tuned for, which once ended with exit 3 (a piece of one
            // pixel that no fold held): the piece is cut off now (docs/results.md).
            {"bull", cgalMesh("bull.off"), "+y,+x", 7},
            // 3 layers with the fifth start's 1 mm card (depth agreement 0.35), 2 since the depth bands
            // keep caps (0.66, IoU 0.97): one of three animals that lost a layer then (docs/results.md).
            {"diplodocus", cgalMesh("diplodocus.off"), "+y,+z", 2},
            // Exit 3 once: every layer rigid, but a connection and a loose piece of backdrop flapped.
            {"elk", cgalMesh("elk.off"), "+y,+z", 4},
            // An invalid SVG once: a cut met the central fold at a grazing angle and its fitted
            // curve crossed the fold line, joining a layer to the ground the fold parts.
            {"elkOtherSide", cgalMesh("elk.off"), "+y,+x", 3},
            // An invalid SVG reported rigid once: a shelf held by a 0.8 mm fold the checker could not see.
            {"bunnyBand2", sampleModel(), "+y,+z", 2, "--depth-band 2"},
            // Exit 3 once: at this resolution a connection's edit left 5 px beside the last layer's
            // neck that no fold held and that the layer's own pixels could not cut.
            {"pigFine", cgalMesh("pig.off"), "+y,+z", 1, "--card 100x200 --px-per-mm 10.24"}};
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
                              + m.orient + " " + m.options + " -o " + quoted(svg.string()) + " --pdf " + quoted((dir / "card.pdf").string())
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
    double area = 0;
    for (const auto& layer : json.at("layers")) area += layer.at("area_mm2").get<double>();
    std::size_t large = 0;
    for (const auto& layer : json.at("layers")) {
        EXPECT_TRUE(layer.at("rigid").get<bool>()) << layer.at("reason");

        // Every layer says what holds it, and the CLI prints the same per layer.
        ASSERT_TRUE(layer.contains("held_by")) << layer.dump();
        const bool onSheet = layer.at("held_by").at("kind") != "hidden";
        large += onSheet && layer.at("area_mm2").get<double>() >= 0.01 * area ? 1 : 0;
        EXPECT_NE(layer.at("held_by").at("kind").get<std::string>(), "nothing") << layer.dump();
        EXPECT_NE(r.output.find("layer " + std::to_string(layer.at("id").get<int>()) + ": rigid, "), std::string::npos) << r.output;
    }
    EXPECT_GE(large, m.minLayers) << "layers of at least 1 % of the front view";
    // A horizontal connection laid beyond ε (eq. 5.5) because none within it would hold its layer is
    // named in the notes, with its own erosion: physics overrode the thesis' rule, and the report says where.
    const double epsilon = json.at("parameters").at("epsilon").get<double>();
    for (const auto& con : json.at("connections")) {
        if (con.at("kind") != "horizontal" || con.at("erosion").get<double>() <= epsilon) continue;
        char erosion[32];
        std::snprintf(erosion, sizeof erosion, "%.2f", con.at("erosion").get<double>());
        const auto named = std::any_of(json.at("notes").begin(), json.at("notes").end(), [&](const auto& n) {
            const std::string note = n.template get<std::string>();
            return note.find("beyond ε (its erosion Δ = " + std::string(erosion)) != std::string::npos;
        });
        EXPECT_TRUE(named) << "connection " << con.dump() << " erodes beyond ε and no note says so";
    }
    const double agreement = json.at("depth_agreement").get<double>();
    EXPECT_TRUE(agreement >= -1 && agreement <= 1) << agreement;
    EXPECT_GE(agreement, m.minAgreement) << "the card's depths against the model's";
    EXPECT_GE(json.at("silhouette_iou").get<double>(), 0.85) << "the issue's target";
    for (const fs::path& p : {dir / "card.pdf", dir / "card.dxf", dir / "card.png"}) EXPECT_GT(fs::file_size(p), 100u) << p;
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, Generate, ::testing::ValuesIn(models()),
                         [](const auto& info) { return info.param.name; });

} // namespace
