// The suggestion search (core/suggest) as `origamic suggest` runs it, on the five models of
// docs/results.md: 48 candidates at half resolution, the best 6 again at full resolution, on 1 and
// 2 threads (docs/performance.md).

#include "TestPaths.h"
#include "common/Memory.h"
#include "mesh/Mesh.h"
#include "suggest/Suggest.h"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace origamic {
namespace {

/// The five models of docs/results.md, each seen from its side as there.
const Scene& sceneOf(const std::string& name)
{
    static std::map<std::string, Scene> scenes;
    if (auto it = scenes.find(name); it != scenes.end()) return it->second;
    Scene s;
    SceneModel model{loadMesh(name == "bunny" ? test::sampleModel() : test::cgalMesh(name + ".off")), {}};
    model.placement.orientation.front = name == "dino" ? Axis::PosX : Axis::PosZ;
    s.models.push_back(std::move(model));
    return scenes.emplace(name, std::move(s)).first->second;
}

void BM_Suggest(benchmark::State& state, const std::string& model)
{
    SuggestionSearch search;  // 48 candidates, top 6 at full resolution, default card (150 x 200 mm, 5 px/mm)
    search.threads = static_cast<int>(state.range(0));
    const PipelineParams params;
    int best = 0;
    double bestScore = 0;
    for (auto _ : state) {
        const SuggestionSet set = suggest(sceneOf(model), params, search);
        best = set.suggestions.empty() ? 0 : set.suggestions.front().score.layers;
        bestScore = set.suggestions.empty() ? 0 : set.suggestions.front().score.total;
        benchmark::DoNotOptimize(best);
    }
    // Coarse candidates plus full-resolution reruns, per second of wall time.
    state.counters["candidates/s"] = benchmark::Counter(static_cast<double>(search.candidates + search.fullResolution),
                                                        benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(model + ": best " + std::to_string(best) + " layers, score " + std::to_string(bestScore));
}
BENCHMARK_CAPTURE(BM_Suggest, bunny, std::string("bunny"))->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Suggest, cow, std::string("cow"))->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Suggest, elephant, std::string("elephant"))->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Suggest, dino, std::string("dino"))->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Suggest, pig, std::string("pig"))->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

} // namespace
} // namespace origamic

int main(int argc, char** argv)
{
    origamic::retainLargeAllocations();  // before any thread starts, as the programs do (common/Memory.h)
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
