// Projection and shape-stage timings on real meshes at 512², 1024² and 2048² (docs/performance.md).

#include "mesh/Clustering.h"
#include "mesh/Mesh.h"
#include "projection/Projection.h"
#include "shape/Shape.h"

#include "SyntheticScenes.h"
#include "TestPaths.h"

#include "pipeline/Pipeline.h"
#include "pipeline/Stages.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>

namespace origamic {
namespace {

// A card whose front view is n x n pixels: 100 mm wide, a 100 mm backdrop.
CardSpec squareView(int n)
{
    CardSpec card;
    card.widthMm = 100;
    card.heightMm = 200;
    card.pxPerMm = n / 100.0;
    return card;
}

const Scene& scene(const std::string& which)
{
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    auto& slot = cache[which];
    if (!slot) {
        slot = std::make_unique<Scene>();
        // The models of docs/results.md by name (the dino seen from +x, as there), CGAL's bunny.
        Mesh mesh = which == "sphere100k" ? test::makeSphere({0, 0, 0}, 1, 224, 224)
            : which == "bunny"            ? loadMesh(test::sampleModel())
            : which == "bunny00"          ? loadMesh(test::cgalMesh("bunny00.off"))
                                          : loadMesh(test::cgalMesh(which + ".off"));
        mesh.updateClosed();
        SceneModel model{std::move(mesh), {}};
        model.placement.orientation.front = which == "dino" ? Axis::PosX : Axis::PosZ;  // side views
        slot->models.push_back(std::move(model));
    }
    return *slot;
}

// Everything upstream of a step, computed once per (mesh, size).
struct Prepared {
    ProjectionMaps maps;
    ShapeResult result;
};

const Prepared& prepared(const std::string& which, int n)
{
    static std::map<std::pair<std::string, int>, std::unique_ptr<Prepared>> cache;
    auto& slot = cache[{which, n}];
    if (!slot) {
        slot = std::make_unique<Prepared>();
        slot->maps = project(scene(which), squareView(n));
        slot->result = runShapeStage(slot->maps, ShapeParams{});
    }
    return *slot;
}

void label(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    std::size_t triangles = 0;
    for (const auto& m : scene(which).models) triangles += m.mesh->triangles.size();
    state.SetLabel(which + " " + std::to_string(triangles) + " tris, " + std::to_string(p.result.segmentInfo.size()) +
                   " segments");
}

void BM_Project(benchmark::State& state, const std::string& which)
{
    const CardSpec card = squareView(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(project(scene(which), card));
    label(state, which);
}

void BM_Shading(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    const ShapeParams params;
    for (auto _ : state) benchmark::DoNotOptimize(bilevelShading(p.maps, params.light, params.k));
    label(state, which);
}

void BM_DepthRemap(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(remapDepth(depthMap(p.maps), p.maps.coverage, 1, 1));
    label(state, which);
}

void BM_Edges(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    const ShapeParams params;
    for (auto _ : state) {
        benchmark::DoNotOptimize(detectEdges(p.result.shading, p.maps.coverage, params.cannyHigh, params.cannyLow));
        benchmark::DoNotOptimize(detectEdges(p.result.remappedDepth, p.maps.coverage, params.cannyHigh, params.cannyLow));
    }
    label(state, which);
}

void BM_Pieces(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    LabelMap pieces;
    for (auto _ : state) benchmark::DoNotOptimize(splitPieces(p.maps.coverage, p.result.shadingEdges, p.result.depthEdges, pieces));
    label(state, which);
}

void BM_ErodeAndGrow(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    LabelMap segments;
    for (auto _ : state) benchmark::DoNotOptimize(erodeAndGrow(p.result.pieces, p.maps.coverage, ShapeParams{}.erodePx, segments));
    label(state, which);
}

void BM_DescribeSegments(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(describeSegments(p.result.segments, p.result.remappedDepth, p.maps.card));
    label(state, which);
}

void BM_ShapeStage(benchmark::State& state, const std::string& which)
{
    const auto& p = prepared(which, static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(runShapeStage(p.maps, ShapeParams{}));
    label(state, which);
}

void BM_Whole(benchmark::State& state, const std::string& which)
{
    const CardSpec card = squareView(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(runShapeStage(project(scene(which), card), ShapeParams{}));
    label(state, which);
}

#define ORIGAMIC_SHAPE_BENCH(fn)                                                                      \
    BENCHMARK_CAPTURE(fn, bunny, std::string("bunny"))->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond); \
    BENCHMARK_CAPTURE(fn, bunny00, std::string("bunny00"))->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)

ORIGAMIC_SHAPE_BENCH(BM_Project);
// The "100k triangles at 1024²" case: a UV sphere of 224 x 224 quads (100,352 triangles).
BENCHMARK_CAPTURE(BM_Project, sphere100k, std::string("sphere100k"))->Arg(1024)->Unit(benchmark::kMillisecond);
ORIGAMIC_SHAPE_BENCH(BM_Shading);
ORIGAMIC_SHAPE_BENCH(BM_DepthRemap);
ORIGAMIC_SHAPE_BENCH(BM_Edges);
ORIGAMIC_SHAPE_BENCH(BM_Pieces);
ORIGAMIC_SHAPE_BENCH(BM_ErodeAndGrow);
ORIGAMIC_SHAPE_BENCH(BM_DescribeSegments);
ORIGAMIC_SHAPE_BENCH(BM_ShapeStage);
ORIGAMIC_SHAPE_BENCH(BM_Whole);

/// The whole pipeline of `origamic generate` (projection to a rigid layout, no file output): with
/// the default depth-band search, and with the thesis' segments alone (`--depth-band 0`). Wall time,
/// and the CPU of every thread: the refinement's starts run on threads.
void BM_Pipeline(benchmark::State& state, const std::string& which, bool searchBands)
{
    PipelineParams params;
    params.card = squareView(static_cast<int>(state.range(0)));
    params.shape.searchDepthBands = searchBands;
    params.layers.searchDepthModes = searchBands;
    std::size_t layers = 0;
    bool rigid = false;
    std::map<std::string, double> stageMs;  // summed over iterations; reported as a mean per run
    for (auto _ : state) {
        const CardResult r = generateCard(scene(which), params);
        layers = r.layout.layers.layers.size();
        rigid = r.rigid();
        for (const StageTime& t : r.times) stageMs[t.stage] += t.milliseconds;
        benchmark::DoNotOptimize(layers);
    }
    // Where the time goes, per stage, so a regression points at its stage (milliseconds per run).
    for (const auto& [stage, ms] : stageMs)
        state.counters[stage] = benchmark::Counter(ms / static_cast<double>(state.iterations()));
    state.SetLabel(which + ": " + std::to_string(layers) + " layers, " + (rigid ? "rigid" : "not rigid"));
}
BENCHMARK_CAPTURE(BM_Pipeline, bunny, std::string("bunny"), true)->Arg(512)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, bunnyOneCut, std::string("bunny"), false)->Arg(512)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
// The other four models of docs/results.md at 1024² (issue 14: a benchmark per model).
BENCHMARK_CAPTURE(BM_Pipeline, cow, std::string("cow"), true)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, cowOneCut, std::string("cow"), false)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, elephant, std::string("elephant"), true)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, elephantOneCut, std::string("elephant"), false)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, dino, std::string("dino"), true)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, dinoOneCut, std::string("dino"), false)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, pig, std::string("pig"), true)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pipeline, pigOneCut, std::string("pig"), false)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
// The animals the method was not tuned for (docs/results.md), each seen along z (its `+y,+z` row).
#define ORIGAMIC_PIPELINE(name)                                                                     \
    BENCHMARK_CAPTURE(BM_Pipeline, name, std::string(#name), true)                                 \
        ->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond)
ORIGAMIC_PIPELINE(bear);
ORIGAMIC_PIPELINE(bull);
ORIGAMIC_PIPELINE(camel);
ORIGAMIC_PIPELINE(diplodocus);
ORIGAMIC_PIPELINE(elk);
ORIGAMIC_PIPELINE(lion);
ORIGAMIC_PIPELINE(triceratops);
ORIGAMIC_PIPELINE(armadillo);
ORIGAMIC_PIPELINE(bear_bis);
BENCHMARK_CAPTURE(BM_Pipeline, ChineseDragon, std::string("ChineseDragon-10kv"), true)
    ->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

/// A layout-only rerun as the studio makes it (`PipelineRunner`: a graph edit keeps the projection and
/// the chosen cut, issue 14): the layers, layout and refinement again on the kept shape stage. With
/// `edit`, the smallest first layer deleted; without `keepChoice`, the search's choice is forgotten and
/// the modes are searched again before the edited card is made (the rerun before the choice was kept).
void BM_LayoutRerun(benchmark::State& state, const std::string& which, bool searchBands, bool edit, bool keepChoice)
{
    PipelineParams params;
    params.card = squareView(static_cast<int>(state.range(0)));
    params.shape.searchDepthBands = searchBands;
    params.layers.searchDepthModes = searchBands;
    CardResult kept;
    runProjectionStage(scene(which), params, kept);
    runShapeAndLayoutStages(params, kept);
    if (edit && !kept.initialLayers.layers.empty()) {
        const auto smallest = std::min_element(kept.initialLayers.layers.begin(), kept.initialLayers.layers.end(),
                                               [](const Layer& a, const Layer& b) { return a.pixelCount < b.pixelCount; });
        params.edits.push_back(GraphEdit{GraphEdit::Kind::Delete, smallest->anchorMm, {}, 0, false});
    }
    if (!keepChoice) kept.choice.reset();
    std::size_t layers = 0;
    for (auto _ : state) {
        state.PauseTiming();
        CardResult r = kept;  // the runner's cache, copied so every iteration starts from the same stage
        state.ResumeTiming();
        runLayoutStage(params, r);
        layers = r.layout.layers.layers.size();
        benchmark::DoNotOptimize(layers);
    }
    state.SetLabel(which + ": " + std::to_string(layers) + " layers");
}
// The refinement runs its starts on threads: CPU time counts them all.
#define ORIGAMIC_RERUN(name, ...) \
    BENCHMARK_CAPTURE(BM_LayoutRerun, name, std::string("bunny"), __VA_ARGS__)->Arg(1024)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond)
ORIGAMIC_RERUN(bunny, true, false, true);
ORIGAMIC_RERUN(bunnyOneCut, false, false, true);
ORIGAMIC_RERUN(bunnyEdited, true, true, true);
ORIGAMIC_RERUN(bunnyEditedSearchingAgain, true, true, false);

// The studio's drawn copy of a big mesh (ui's previewOf), made on the loading thread: a sphere of
// 2 x 1730² triangles, the size of the issue-15 model, clustered to 100,000 (ui's kPreviewTriangles).
void BM_ClusterVertices(benchmark::State& state)
{
    static const Mesh big = test::makeSphere({0, 0, 0}, 1, 1730, 1730);
    std::size_t kept = 0;
    for (auto _ : state) kept = clusterVertices(big, static_cast<std::size_t>(state.range(0))).triangles.size();
    state.counters["triangles_in"] = static_cast<double>(big.triangles.size());
    state.counters["triangles_kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_ClusterVertices)->Arg(100000)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace origamic

BENCHMARK_MAIN();
