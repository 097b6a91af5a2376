// The suggestion search (core/suggest) on the bundled bunny as `origamic suggest` runs it: 48
// candidates at half resolution, the best 6 again at full resolution, on 1 and 2 threads
// (docs/performance.md).

#include "TestPaths.h"
#include "common/Memory.h"
#include "mesh/Mesh.h"
#include "suggest/Suggest.h"

#include <benchmark/benchmark.h>

#include <string>

namespace origamic {
namespace {

const Scene& bunny()
{
    static const Scene scene = [] {
        Scene s;
        s.models.push_back({loadMesh(test::sampleModel()), {}});
        return s;
    }();
    return scene;
}

void BM_Suggest(benchmark::State& state)
{
    SuggestionSearch search;  // 48 candidates, top 6 at full resolution, default card (150 x 200 mm, 5 px/mm)
    search.threads = static_cast<int>(state.range(0));
    const PipelineParams params;
    int best = 0;
    double bestScore = 0;
    for (auto _ : state) {
        const SuggestionSet set = suggest(bunny(), params, search);
        best = set.suggestions.empty() ? 0 : set.suggestions.front().score.layers;
        bestScore = set.suggestions.empty() ? 0 : set.suggestions.front().score.total;
        benchmark::DoNotOptimize(best);
    }
    // Coarse candidates plus full-resolution reruns, per second of wall time.
    state.counters["candidates/s"] = benchmark::Counter(static_cast<double>(search.candidates + search.fullResolution),
                                                        benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel("bunny: best " + std::to_string(best) + " layers, score " + std::to_string(bestScore));
}
BENCHMARK(BM_Suggest)->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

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
