// The .oaproj project file: exact round trips, embedded models that outlive their files, a
// specific error for every kind of bad file, and saves that never damage the previous file.

#include "../mesh/MeshTestUtil.h"
#include "TestPaths.h"
#include "common/Error.h"
#include "project/Project.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

namespace origamic {
namespace {

using test::TempDir;
using json = nlohmann::ordered_json;

std::string readBytes(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string cubeObj()
{
    std::ostringstream s;
    for (int i = 0; i < 8; ++i) {
        const Vec3 v = test::cubeVertex(i);
        s << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    }
    for (const auto& q : test::cubeQuads())
        s << "f " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
    return s.str();
}

/// Doubles compared by their bits: the file must give back exactly what was saved (-0.0 included).
void expectSameBits(double a, double b, const std::string& what)
{
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << what << ": " << a << " vs " << b;
}
void expectSameBits(const Vec3& a, const Vec3& b, const std::string& what)
{
    expectSameBits(a.x, b.x, what + ".x");
    expectSameBits(a.y, b.y, what + ".y");
    expectSameBits(a.z, b.z, what + ".z");
}
void expectSameBits(const Vec2& a, const Vec2& b, const std::string& what)
{
    expectSameBits(a.x, b.x, what + ".x");
    expectSameBits(a.y, b.y, what + ".y");
}

void expectSameProject(const Project& a, const Project& b)
{
    ASSERT_EQ(a.models.size(), b.models.size());
    for (std::size_t i = 0; i < a.models.size(); ++i) {
        const ProjectModel &m = a.models[i], &n = b.models[i];
        const std::string at = "model " + std::to_string(i);
        EXPECT_EQ(m.path, n.path) << at;
        EXPECT_EQ(m.file.name, n.file.name) << at;
        EXPECT_TRUE(m.file.bytes == n.file.bytes) << at << ": embedded bytes differ";
        EXPECT_TRUE(m.file.companions == n.file.companions) << at << ": companions differ";
        EXPECT_EQ(m.placement.orientation.up, n.placement.orientation.up) << at;
        EXPECT_EQ(m.placement.orientation.front, n.placement.orientation.front) << at;
        expectSameBits(m.placement.rotationDeg, n.placement.rotationDeg, at + " rotation");
        expectSameBits(m.placement.scale, n.placement.scale, at + " scale");
        expectSameBits(m.placement.fitFraction, n.placement.fitFraction, at + " fit");
        expectSameBits(m.placement.offsetMm, n.placement.offsetMm, at + " offset");
    }
    const PipelineParams &p = a.params, &q = b.params;
    // Every double parameter, in declaration order (a name in a failure message is its index here).
    const auto doubles = [](const PipelineParams& x) {
        return std::vector<double>{x.card.widthMm,     x.card.heightMm,    x.card.pxPerMm,       x.shape.light.x,
                                   x.shape.light.y,    x.shape.light.z,    x.shape.k,            x.shape.alpha,
                                   x.shape.beta,       x.shape.cannyHigh,  x.shape.cannyLow,     x.layers.kappaMm,
                                   x.layout.delta11,   x.layout.delta12,   x.layout.delta21,     x.layout.delta22,
                                   x.layout.epsilon,   x.layout.minConnectionMm, x.layout.verticalWidthMm, x.layout.nu};
    };
    const std::vector<double> pd = doubles(p), qd = doubles(q);
    for (std::size_t i = 0; i < pd.size(); ++i) expectSameBits(pd[i], qd[i], "parameter " + std::to_string(i));
    EXPECT_EQ(p.shape.erodePx, q.shape.erodePx);
    expectSameBits(p.shape.depthBandMm, q.shape.depthBandMm, "depth band");
    EXPECT_EQ(p.shape.searchDepthBands, q.shape.searchDepthBands);
    EXPECT_EQ(p.layers.mode, q.layers.mode);
    EXPECT_EQ(p.layers.searchDepthModes, q.layers.searchDepthModes);
    EXPECT_EQ(p.maxRefinements, q.maxRefinements);
    ASSERT_EQ(p.merges.size(), q.merges.size());
    for (std::size_t g = 0; g < p.merges.size(); ++g) {
        ASSERT_EQ(p.merges[g].size(), q.merges[g].size());
        for (std::size_t k = 0; k < p.merges[g].size(); ++k)
            expectSameBits(p.merges[g][k], q.merges[g][k], "merge " + std::to_string(g) + "/" + std::to_string(k));
    }
    ASSERT_EQ(p.edits.size(), q.edits.size());
    for (std::size_t e = 0; e < p.edits.size(); ++e) {
        EXPECT_EQ(p.edits[e].kind, q.edits[e].kind);
        expectSameBits(p.edits[e].anchorMm, q.edits[e].anchorMm, "edit anchor");
        expectSameBits(p.edits[e].otherMm, q.edits[e].otherMm, "edit other");
        EXPECT_EQ(p.edits[e].rank, q.edits[e].rank);
        EXPECT_EQ(p.edits[e].removeFromCard, q.edits[e].removeFromCard);
    }
    EXPECT_EQ(a.uiState, b.uiState);
}

/// Every field away from its default, with doubles that a short decimal would not give back.
Project awkwardProject(const TempDir& dir)
{
    Project p;
    Placement first;
    first.orientation = {Axis::NegZ, Axis::PosX};
    first.rotationDeg = {0.1 + 0.2, -0.0, 5e-324};  // 0.30000000000000004, a negative zero, the smallest subnormal
    first.scale = 1.0 / 3.0;
    first.fitFraction = std::nextafter(1.0, 0.0);
    first.offsetMm = {1.0 / 7.0, -1e-300, 1.7976931348623157e308};
    p.models.push_back(projectModelFromFile(test::sampleModel(), first));
    Placement second;
    second.orientation = {Axis::PosX, Axis::NegY};
    second.fitFraction = 0.123456789012345678;
    p.models.push_back(projectModelFromFile(dir.write("cube.obj", cubeObj()), second));

    PipelineParams& q = p.params;
    q.card = {std::nextafter(150.0, 200.0), 222.22222222222223, 3.3333333333333335};
    q.shape.light = {-0.4500000000000001, 0.75, 3.141592653589793};
    q.shape.k = 0.1 + 0.2;
    q.shape.alpha = -2.718281828459045;
    q.shape.beta = 1e-7;
    q.shape.cannyHigh = 0.7000000000000001;
    q.shape.cannyLow = 0.1 * 3;
    q.shape.erodePx = 7;
    q.shape.depthBandMm = 2.5;
    q.shape.searchDepthBands = false;  // not the default, so a reader that ignored it would show
    q.layers.mode = DepthMode::LongestPath;
    q.layers.searchDepthModes = false;  // not the default either
    q.layers.kappaMm = 6.000000000000001;
    q.layout = {0.07, 1.1, 0.0, 2.5, 0.6000000000000001, 3.5, 4.25, 1.0 / 3.0};
    q.maxRefinements = 17;
    std::mt19937_64 random(20261213);
    // Random bit patterns reach exponents and mantissas no hand-picked list does.
    const auto anyFinite = [&] {
        for (;;) {
            const double d = std::bit_cast<double>(random());
            if (std::isfinite(d)) return d;
        }
    };
    for (int g = 0; g < 4; ++g) {
        MergeGroup group;
        for (int k = 0; k < 25; ++k) group.push_back({anyFinite(), anyFinite()});
        q.merges.push_back(group);
    }
    q.merges.push_back({});
    q.edits.push_back({GraphEdit::Kind::MoveToRank, {12.5, 30.25}, {}, 3, false});
    q.edits.push_back({GraphEdit::Kind::Delete, {-4.1, 2.2}, {}, 0, true});
    q.edits.push_back({GraphEdit::Kind::Merge, {anyFinite(), anyFinite()}, {anyFinite(), anyFinite()}, -1, false});
    q.edits.push_back({GraphEdit::Kind::HoldShelf, {-20.5, 60.25}, {-22.0, 50.75}, 0, false});
    q.edits.push_back({GraphEdit::Kind::HoldStrip, {2.5, 37.3}, {10.125, 0}, 0, false});
    q.edits.push_back({GraphEdit::Kind::HoldAuto, {2.5, 37.3}, {}, 0, false});
    p.uiState = {{"camera", R"({"azimuth": 30.5, "elevation": -10})"},
                 {"a/b~c", "keys with pointer characters"},
                 {"说明", "非 ASCII 文本"},
                 {"empty", ""}};
    return p;
}

/// Loads expecting an InputError naming the project file, at `location`, with every fragment.
void expectLoadError(const std::filesystem::path& file, const std::string& location,
                     std::initializer_list<std::string> fragments)
{
    try {
        (void)loadProject(file);
        ADD_FAILURE() << "expected an InputError for " << file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string()) << e.what();
        EXPECT_EQ(e.location(), location) << e.what();
        const std::string what = e.what();
        EXPECT_NE(what.find(file.string()), std::string::npos) << what;
        for (const auto& f : fragments)
            EXPECT_NE(what.find(f), std::string::npos) << "missing '" << f << "' in: " << what;
    }
}

/// A valid saved project as JSON, changed by `edit` and written back as `name`.
std::filesystem::path editedProject(const TempDir& dir, const std::string& name, const std::function<void(json&)>& edit)
{
    static const std::string good = [] {
        const TempDir scratch;
        Project p;
        p.models.push_back(projectModelFromFile(scratch.write("cube.obj", cubeObj())));
        p.params.merges.push_back({{1, 2}, {3, 4}});
        p.params.edits.push_back({GraphEdit::Kind::Merge, {1, 1}, {2, 2}, 0, false});
        saveProject(p, scratch.path() / "good.oaproj");
        return readBytes(scratch.path() / "good.oaproj");
    }();
    json j = json::parse(good);
    edit(j);
    return dir.write(name, j.dump(2));
}

std::vector<std::string> folderEntries(const std::filesystem::path& folder)
{
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// ---- Round trip ----

TEST(ProjectRoundTrip, ProjectsSavedBeforeTheBandSearchKeepTheirSegments)
{
    TempDir dir;
    const auto old = editedProject(dir, "old.oaproj", [](json& j) {
        j["params"]["shape"].erase("depth_band_search");
        j["params"]["shape"]["depth_band_mm"] = 3;
    });
    const Project loaded = loadProject(old);
    EXPECT_FALSE(loaded.params.shape.searchDepthBands) << "an older file was made with one cut";
    EXPECT_EQ(loaded.params.shape.depthBandMm, 3);
    EXPECT_TRUE(PipelineParams{}.shape.searchDepthBands) << "a new project searches";
    const auto bad = editedProject(dir, "bad.oaproj", [](json& j) { j["params"]["shape"]["depth_band_search"] = "yes"; });
    try {
        loadProject(bad);
        ADD_FAILURE() << "a string is not a boolean";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/params/shape/depth_band_search"), std::string::npos) << e.what();
    }
}

TEST(ProjectRoundTrip, ProjectsSavedBeforeTheModeSearchKeepTheirQuantization)
{
    TempDir dir;
    const auto old = editedProject(dir, "old.oaproj", [](json& j) {
        j["params"]["layers"].erase("depth_mode_search");
        j["params"]["layers"]["depth_mode"] = "longest-path";
    });
    const Project loaded = loadProject(old);
    EXPECT_FALSE(loaded.params.layers.searchDepthModes) << "an older file was made in one mode";
    EXPECT_EQ(loaded.params.layers.mode, DepthMode::LongestPath);
    EXPECT_TRUE(PipelineParams{}.layers.searchDepthModes) << "a new project searches";
    const auto bad = editedProject(dir, "bad.oaproj", [](json& j) { j["params"]["layers"]["depth_mode_search"] = 1; });
    try {
        loadProject(bad);
        ADD_FAILURE() << "a number is not a boolean";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/params/layers/depth_mode_search"), std::string::npos) << e.what();
    }
}

TEST(ProjectRoundTrip, EveryFieldComesBackBitExact)
{
    TempDir dir;
    const Project saved = awkwardProject(dir);
    const auto file = dir.path() / "awkward.oaproj";
    saveProject(saved, file);
    const Project loaded = loadProject(file);
    expectSameProject(saved, loaded);

    // Saving what was loaded writes the same text: nothing drifts over many sessions.
    const auto again = dir.path() / "again.oaproj";
    saveProject(loaded, again);
    EXPECT_EQ(readBytes(file), readBytes(again));
}

TEST(ProjectRoundTrip, FileIsTheDocumentedJson)
{
    TempDir dir;
    const auto file = dir.path() / "doc.oaproj";
    saveProject(awkwardProject(dir), file);
    const json j = json::parse(readBytes(file));
    EXPECT_EQ(j["format"], "origamic-project");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["units"]["length"], "mm");
    EXPECT_EQ(j["models"][0]["placement"]["up"], "-z");
    EXPECT_EQ(j["models"][1]["file"]["name"], "cube.obj");
    EXPECT_EQ(j["models"][1]["file"]["size_bytes"], cubeObj().size());
    EXPECT_EQ(j["params"]["layers"]["depth_mode"], "longest-path");
    EXPECT_EQ(j["params"]["graph_edits"][1]["kind"], "delete");
    EXPECT_EQ(j["ui_state"]["camera"], R"({"azimuth": 30.5, "elevation": -10})");
    // Human-readable: indented, one key per line.
    EXPECT_NE(readBytes(file).find("\n  \"version\": 1,\n"), std::string::npos);
}

TEST(ProjectRoundTrip, DefaultProjectWithoutModels)
{
    TempDir dir;
    const Project empty;
    saveProject(empty, dir.path() / "empty.oaproj");
    const Project loaded = loadProject(dir.path() / "empty.oaproj");
    expectSameProject(empty, loaded);
    EXPECT_TRUE(sceneOf(loaded).models.empty());
}

/// The JSON example of docs/project-format.md.
std::string documentedExample()
{
    const std::string doc = readBytes(ORIGAMIC_PROJECT_FORMAT_DOC);
    const std::size_t start = doc.find("```json\n");
    const std::size_t end = start == std::string::npos ? start : doc.find("```\n", start + 8);
    if (end == std::string::npos) return {};
    return doc.substr(start + 8, end - start - 8);
}

/// Pointers of every object key, arrays represented by their first element: the file's shape.
void collectKeys(const json& j, const std::string& at, std::set<std::string>& out)
{
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            out.insert(at + "/" + k);
            if (at != "/ui_state") collectKeys(v, at + "/" + k, out);  // the studio's own keys vary
        }
    } else if (j.is_array() && !j.empty()) {
        collectKeys(j[0], at + "/0", out);
    }
}

TEST(ProjectRoundTrip, DocumentedExampleLoadsAndHasTheWrittenShape)
{
    TempDir dir;
    const std::string example = documentedExample();
    ASSERT_FALSE(example.empty()) << "no json example in " << ORIGAMIC_PROJECT_FORMAT_DOC;
    const auto file = dir.write("example.oaproj", example);
    const Project p = loadProject(file);
    ASSERT_EQ(p.models.size(), 1u);
    EXPECT_EQ(p.models[0].file.name, "triangle.obj");
    EXPECT_EQ(p.models[0].placement.rotationDeg.y, 15);
    EXPECT_EQ(p.params.layers.kappaMm, 8);
    ASSERT_EQ(p.params.merges.size(), 1u);
    EXPECT_EQ(p.params.merges[0].size(), 2u);
    ASSERT_EQ(p.params.edits.size(), 1u);
    EXPECT_EQ(p.params.edits[0].kind, GraphEdit::Kind::MoveToRank);
    EXPECT_EQ(p.uiState.at("camera"), R"({"azimuth": 30, "elevation": 10})");
    EXPECT_EQ(sceneOf(p).models.at(0).mesh->triangles.size(), 1u);

    // What saveProject writes has exactly the keys the documentation shows.
    std::set<std::string> documented, written;
    collectKeys(json::parse(example), "", documented);
    const auto again = dir.path() / "again.oaproj";
    saveProject(p, again);
    collectKeys(json::parse(readBytes(again)), "", written);
    EXPECT_EQ(written, documented);
}

// ---- Embedded models ----

TEST(ProjectModels, MovedModelStillLoadsFromTheEmbeddedCopy)
{
    TempDir dir;
    const auto model = dir.write("cube.obj", cubeObj());
    const Mesh original = loadMesh(model);
    Project p;
    p.models.push_back(projectModelFromFile(model));
    EXPECT_EQ(modelFileState(p.models[0]), ModelFileState::Unchanged);
    EXPECT_TRUE(p.models[0].path.is_absolute());
    saveProject(p, dir.path() / "cube.oaproj");

    std::filesystem::create_directory(dir.path() / "elsewhere");
    std::filesystem::rename(model, dir.path() / "elsewhere" / "cube.obj");
    const Project loaded = loadProject(dir.path() / "cube.oaproj");
    EXPECT_EQ(modelFileState(loaded.models[0]), ModelFileState::Missing);
    const Scene scene = sceneOf(loaded, "cube.oaproj");
    ASSERT_EQ(scene.models.size(), 1u);
    const Mesh& mesh = *scene.models[0].mesh;
    EXPECT_EQ(mesh.name, "cube");
    EXPECT_EQ(mesh.triangles, original.triangles);
    ASSERT_EQ(mesh.positions.size(), original.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) EXPECT_EQ(mesh.positions[i], original.positions[i]);
}

TEST(ProjectModels, ChangedFileOnDiskIsReportedButTheCopyWins)
{
    TempDir dir;
    const auto model = dir.write("cube.obj", cubeObj());
    Project p;
    p.models.push_back(projectModelFromFile(model));
    saveProject(p, dir.path() / "cube.oaproj");
    // Someone replaces the model with a single triangle.
    dir.write("cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Project loaded = loadProject(dir.path() / "cube.oaproj");
    EXPECT_EQ(modelFileState(loaded.models[0]), ModelFileState::Changed);
    EXPECT_EQ(sceneOf(loaded).models[0].mesh->triangles.size(), 12u);
}

TEST(ProjectModels, SampleBunnyGeneratesTheSameSceneAfterARoundTrip)
{
    TempDir dir;
    Project p;
    p.models.push_back(projectModelFromFile(test::sampleModel()));
    saveProject(p, dir.path() / "bunny.oaproj");
    const Scene scene = sceneOf(loadProject(dir.path() / "bunny.oaproj"));
    const Mesh direct = loadMesh(test::sampleModel());
    ASSERT_EQ(scene.models.size(), 1u);
    EXPECT_EQ(scene.models[0].mesh->triangles, direct.triangles);
    EXPECT_EQ(scene.models[0].mesh->positions.size(), direct.positions.size());
    EXPECT_EQ(scene.models[0].mesh->report.format, "obj");
}

TEST(ProjectModels, GltfExternalBufferIsEmbeddedToo)
{
    TempDir dir;
    std::string buffer;  // one triangle, three float positions
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) test::put(buffer, v);
    dir.write("tri.bin", buffer);
    const auto gltf = dir.write(
        "tri.gltf", R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":4}]}],)"
                    R"("buffers":[{"byteLength":36,"uri":"tri.bin"}],)"
                    R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],)"
                    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
                    R"("min":[0,0,0],"max":[1,1,0]}]})");
    ASSERT_EQ(loadMesh(gltf).triangles.size(), 1u);
    Project p;
    p.models.push_back(projectModelFromFile(gltf));
    ASSERT_EQ(p.models[0].file.companions.count("tri.bin"), 1u);
    saveProject(p, dir.path() / "tri.oaproj");
    std::filesystem::remove(gltf);
    std::filesystem::remove(dir.path() / "tri.bin");
    const Scene scene = sceneOf(loadProject(dir.path() / "tri.oaproj"));
    EXPECT_EQ(scene.models.at(0).mesh->triangles.size(), 1u);

    // A buffer outside the model's folder could not be recreated beside the copy: refused up front.
    const std::string outside = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"../tri.bin"}]})";
    try {
        (void)projectModelFromFile(dir.write("outside.gltf", outside));
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.location(), "buffers[0]");
        EXPECT_NE(std::string(e.what()).find("outside the model's folder"), std::string::npos) << e.what();
    }
}

TEST(ProjectModels, EmbeddedCopyThatDoesNotLoadNamesTheModel)
{
    TempDir dir;
    Project p;
    p.models.push_back(projectModelFromFile(dir.write("cube.obj", cubeObj())));
    p.models.push_back({"/gone/broken.obj", {"broken.obj", "this is not an obj file\n", {}}, {}});
    const auto file = dir.path() / "broken.oaproj";
    saveProject(p, file);
    const Project loaded = loadProject(file);  // the file itself is sound; the model is not
    try {
        (void)sceneOf(loaded, file.string());
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_EQ(e.location(), "/models/1/file");
        const std::string what = e.what();
        EXPECT_NE(what.find("broken.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("does not load"), std::string::npos) << what;
        EXPECT_EQ(what.find("origamic-model-copy-"), std::string::npos) << "names the temporary copy: " << what;
    }
}

TEST(ProjectModels, InMemoryLoaderNamesTheGivenFile)
{
    try {
        (void)loadMeshFromBytes({"words.obj", "hello world\nthis is not obj\n", {}});
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "words.obj");
        EXPECT_NE(std::string(e.what()).find("no OBJ statements"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)loadMeshFromBytes({"../escape.obj", cubeObj(), {}}), InputError);
    EXPECT_THROW((void)loadMeshFromBytes({"a.gltf", "{}", {{"../../x.bin", "1"}}}), InputError);
}

TEST(ProjectModels, TemporaryCopiesAreRemoved)
{
    TempDir dir, temp;
    const auto model = dir.write("cube.obj", cubeObj());
    const char* oldTmp = std::getenv("TMPDIR");
    const std::string savedTmp = oldTmp ? oldTmp : "";
    setenv("TMPDIR", temp.path().c_str(), 1);  // temp_directory_path() honours it, so the copies land here
    EXPECT_EQ(loadMeshFromBytes(readMeshFile(model)).triangles.size(), 12u);
    EXPECT_THROW((void)loadMeshFromBytes({"bad.off", "OFF\n3 1 0\n", {}}), InputError);
    const bool empty = std::filesystem::is_empty(temp.path());
    if (oldTmp) setenv("TMPDIR", savedTmp.c_str(), 1);
    else unsetenv("TMPDIR");
    EXPECT_TRUE(empty) << "a temporary copy was left in " << temp.path();
}

// ---- Bad files ----

TEST(ProjectErrors, NotJsonGivesLineAndColumn)
{
    TempDir dir;
    const auto file = dir.write("broken.oaproj", "{\n  \"format\": \"origamic-project\",\n  oops\n}\n");
    try {
        (void)loadProject(file);
        ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        // The fault is the 'o' at line 3, column 3; the parser may read into the word before it stops.
        EXPECT_EQ(e.location().rfind("line 3, column ", 0), 0u) << e.what();
        const int column = std::stoi(e.location().substr(std::string("line 3, column ").size()));
        EXPECT_GE(column, 3) << e.what();
        EXPECT_LE(column, 6) << e.what();
        EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    }
    expectLoadError(dir.write("empty.oaproj", ""), "", {"empty file"});
    expectLoadError(dir.write("array.oaproj", "[1, 2]"), "", {"not an Origamic project"});
    expectLoadError(dir.path() / "absent.oaproj", "", {"not found"});
}

TEST(ProjectErrors, NumberTooLargeForADoubleGivesItsPlace)
{
    // Found by fuzz_project: nlohmann reports this as out_of_range, not a parse error, and it once escaped.
    TempDir dir;
    expectLoadError(dir.write("huge.oaproj", "{\n  \"format\": \"origamic-project\",\n  \"version\": 1e400\n}\n"),
                    "line 3, column 14", {"not valid JSON", "the number 1e400 is too large for a double"});
}

TEST(ProjectErrors, WrongFormatName)
{
    TempDir dir;
    expectLoadError(editedProject(dir, "report.oaproj", [](json& j) { j["format"] = "origamic-card-report"; }),
                    "/format", {"origamic-card-report", "not an Origamic project"});
    expectLoadError(editedProject(dir, "noformat.oaproj", [](json& j) { j.erase("format"); }), "/format", {"missing"});
}

TEST(ProjectErrors, NewerVersionIsRefusedAndTheFileIsLeftAlone)
{
    TempDir dir;
    const auto file = editedProject(dir, "future.oaproj", [](json& j) { j["version"] = 3; });
    const std::string before = readBytes(file);
    const auto stamp = std::filesystem::last_write_time(file);
    expectLoadError(file, "/version",
                    {"written by a newer Origamic Studio: version 3, this one reads up to 1"});
    EXPECT_EQ(readBytes(file), before);
    EXPECT_EQ(std::filesystem::last_write_time(file), stamp);
    EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>{"future.oaproj"});

    expectLoadError(editedProject(dir, "zero.oaproj", [](json& j) { j["version"] = 0; }), "/version", {"version 0"});
    expectLoadError(editedProject(dir, "text.oaproj", [](json& j) { j["version"] = "1"; }), "/version",
                    {"expected an integer, found a string"});
}

TEST(ProjectErrors, MissingOrMistypedFieldIsNamedByItsPointer)
{
    TempDir dir;
    const struct {
        const char* pointer;
        json value;  // null = remove the field
        const char* fragment;
    } cases[] = {
        {"/models/0/placement/up", nullptr, "missing"},
        {"/models/0/placement/up", "sideways", "not an axis"},
        {"/models/0/placement/rotation_deg", json::array({1, 2}), "expected 3 numbers"},
        {"/models/0/placement/offset_mm/1", "0", "expected a number, found a string"},
        {"/models/0/file/name", "../cube.obj", "not a plain file name"},
        {"/models/0/path", 7, "expected a string, found an integer"},
        {"/params/shape/k", "0.5", "expected a number, found a string"},
        {"/params/shape/erode_px", 2.5, "expected an integer, found a number"},
        {"/params/layers/depth_mode", "deepest", "not a depth mode"},
        {"/params/layout/nu", nullptr, "missing"},
        {"/params/max_refinements", 1e12, "expected an integer"},
        {"/params/merges/0/points_mm/1", json::array({1}), "expected a point"},
        {"/params/graph_edits/0/kind", "split", "not an edit"},
        {"/params/graph_edits/0/remove_from_card", 0, "expected true or false"},
        {"/ui_state/camera", json::object(), "expected a string, found an object"},
        {"/units/length", "inch", "only \"mm\""},
        {"/models", json::object(), "expected an array"},
    };
    int n = 0;
    for (const auto& c : cases) {
        const auto file = editedProject(dir, "case" + std::to_string(n++) + ".oaproj", [&](json& j) {
            const json::json_pointer ptr(c.pointer);
            if (c.value.is_null()) j[ptr.parent_pointer()].erase(ptr.back());
            else j[ptr] = c.value;
        });
        SCOPED_TRACE(c.pointer);
        expectLoadError(file, c.pointer, {c.fragment});
    }
}

TEST(ProjectErrors, OutOfRangeParameterNamesTheFieldAndTheRule)
{
    TempDir dir;
    const struct {
        const char* pointer;
        json value;
        const char* option;  // validate()'s wording, kept in the message
    } cases[] = {
        {"/params/card/height_mm", 5, "--card"},
        {"/params/card/px_per_mm", 100, "--px-per-mm"},
        {"/params/shape/k", 1.5, "--k"},
        {"/params/shape/canny_low", 0.4, "--canny-low"},  // above canny_high 0.25
        {"/params/shape/light", json::array({0, 0, 0}), "--light"},
        {"/params/layers/kappa_mm", 500, "--kappa"},
        {"/params/layout/delta21", -1, "--delta"},
        {"/params/layout/vertical_width_mm", 0, "--vertical-width"},
        {"/params/max_refinements", -2, "--max-refinements"},
        {"/models/0/placement/front", "-y", "perpendicular"},
        {"/models/0/placement/fit_fraction", 1.5, "(0, 1]"},
        {"/models/0/placement/scale_mm_per_unit", -1, "≥ 0"},
    };
    int n = 0;
    for (const auto& c : cases) {
        const auto file = editedProject(dir, "range" + std::to_string(n++) + ".oaproj",
                                        [&](json& j) { j[json::json_pointer(c.pointer)] = c.value; });
        SCOPED_TRACE(c.pointer);
        expectLoadError(file, c.pointer, {c.option});
    }
}

TEST(ProjectErrors, CorruptEmbeddedCopy)
{
    TempDir dir;
    const auto replaceChar = [](char with) {
        return [with](json& j) {
            std::string b = j["models"][0]["file"]["base64"];
            b[5] = b[5] == with ? 'B' : with;
            j["models"][0]["file"]["base64"] = b;
        };
    };
    expectLoadError(editedProject(dir, "bang.oaproj", replaceChar('!')), "/models/0/file/base64",
                    {"corrupt base64", "'!' at offset 5"});
    expectLoadError(editedProject(dir, "short.oaproj",
                                  [](json& j) {
                                      std::string b = j["models"][0]["file"]["base64"];
                                      j["models"][0]["file"]["base64"] = b.substr(0, b.size() - 1);
                                  }),
                    "/models/0/file/base64", {"corrupt base64", "multiple of 4"});
    // Still valid base64, but not the bytes that were saved.
    expectLoadError(editedProject(dir, "edited.oaproj", replaceChar('A')), "/models/0/file/fnv1a64", {"damaged"});
    expectLoadError(editedProject(dir, "size.oaproj", [](json& j) { j["models"][0]["file"]["size_bytes"] = 3; }),
                    "/models/0/file/base64", {"size_bytes says 3"});
}

// ---- Saving ----

TEST(ProjectSave, FailedWriteLeavesTheOldFileIntact)
{
    TempDir dir;
    const auto file = dir.path() / "keep.oaproj";
    saveProject(Project{}, file);
    const std::string before = readBytes(file);

    Project big;
    big.models.push_back(projectModelFromFile(test::sampleModel()));
    // A file-size limit makes write() fail half way, like a full disk, even for root.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 16 * 1024;
    ASSERT_LT(small.rlim_cur, big.models[0].file.bytes.size());
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        saveProject(big, file);
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old), 0);
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("previous file is unchanged"), std::string::npos) << message;
    EXPECT_EQ(readBytes(file), before);
    EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>{"keep.oaproj"}) << "temporary file left behind";
    EXPECT_NO_THROW((void)loadProject(file));
}

TEST(ProjectSave, FailedRenameLeavesTheTargetAndNoTemporary)
{
    TempDir dir;
    const auto target = dir.path() / "taken.oaproj";
    std::filesystem::create_directory(target);
    dir.write("taken.oaproj/inside.txt", "keep me");
    EXPECT_THROW(saveProject(Project{}, target), std::runtime_error);
    EXPECT_EQ(readBytes(target / "inside.txt"), "keep me");
    EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>{"taken.oaproj"});
}

TEST(ProjectSave, UnwritableFolderLeavesTheOldFile)
{
    if (geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders; FailedWrite covers this case";
    TempDir dir;
    const auto file = dir.path() / "locked.oaproj";
    saveProject(Project{}, file);
    const std::string before = readBytes(file);
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    Project changed;
    changed.params.maxRefinements = 5;
    EXPECT_THROW(saveProject(changed, file), std::runtime_error);
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all);
    EXPECT_EQ(readBytes(file), before);
}

TEST(ProjectSave, ReplacesTheOldFileAndKeepsItsPermissions)
{
    TempDir dir;
    const auto file = dir.path() / "private.oaproj";
    saveProject(Project{}, file);
    std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    Project changed;
    changed.params.maxRefinements = 5;
    saveProject(changed, file);
    EXPECT_EQ(loadProject(file).params.maxRefinements, 5);
    EXPECT_EQ(std::filesystem::status(file).permissions() & std::filesystem::perms::all,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    EXPECT_EQ(folderEntries(dir.path()), std::vector<std::string>{"private.oaproj"});
}

TEST(ProjectSave, ThroughASymbolicLinkReplacesTheFileItNames)
{
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "real");
    const auto real = dir.path() / "real" / "card.oaproj";
    saveProject(Project{}, real);
    const auto link = dir.path() / "link.oaproj";
    std::filesystem::create_symlink(real, link);
    Project changed;
    changed.params.maxRefinements = 9;
    saveProject(changed, link);
    EXPECT_TRUE(std::filesystem::is_symlink(link));
    EXPECT_EQ(loadProject(real).params.maxRefinements, 9);
    EXPECT_EQ(folderEntries(dir.path() / "real"), std::vector<std::string>{"card.oaproj"});
}

TEST(ProjectSave, RefusesWhatCouldNotBeReadBack)
{
    TempDir dir;
    const auto file = dir.path() / "never.oaproj";
    Project p;
    p.params.layers.kappaMm = 0;
    EXPECT_THROW(saveProject(p, file), ParameterError);
    p = Project{};
    p.params.merges.push_back({{std::nan(""), 0}});
    EXPECT_THROW(saveProject(p, file), ParameterError);
    p = Project{};
    p.models.push_back({"x.obj", {"x.obj", cubeObj(), {}}, {}});
    p.models[0].placement.orientation = {Axis::PosY, Axis::NegY};
    EXPECT_THROW(saveProject(p, file), ParameterError);
    EXPECT_FALSE(std::filesystem::exists(file));
}

// ---- Recovery files ----

TEST(ProjectRecovery, PathsFollowXdgAndSeparateProjects)
{
    TempDir dir;
    const char* oldXdg = std::getenv("XDG_STATE_HOME");
    const std::string savedXdg = oldXdg ? oldXdg : "";
    setenv("XDG_STATE_HOME", dir.path().c_str(), 1);
    const auto a = recoveryPathFor("/home/u/cards/bunny.oaproj");
    const auto b = recoveryPathFor("/home/u/other/bunny.oaproj");
    EXPECT_EQ(a.parent_path(), dir.path() / "origamic" / "recovery");
    EXPECT_EQ(a.extension(), ".oaproj");
    EXPECT_EQ(a.filename().string().rfind("bunny-", 0), 0u) << a;
    EXPECT_NE(a, b);
    EXPECT_EQ(a, recoveryPathFor("/home/u/cards/./bunny.oaproj"));
    EXPECT_EQ(recoveryPathFor({}), dir.path() / "origamic" / "recovery" / "untitled.oaproj");
    setenv("XDG_STATE_HOME", "relative/state", 1);  // the spec says to ignore a relative value
    EXPECT_TRUE(recoveryPathFor({}).is_absolute());
    if (oldXdg) setenv("XDG_STATE_HOME", savedXdg.c_str(), 1);
    else unsetenv("XDG_STATE_HOME");
}

} // namespace
} // namespace origamic
