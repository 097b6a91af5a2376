// What one pipeline run costs the studio's GUI thread: each view's update from a finished card of the
// bundled bunny (the worker thread does the pipeline; these run on the GUI thread and are what could
// make the window stutter). Offscreen platform; the VTK views are in bench_model_view (GL).
// Argument N: the front view's pixels across (BunnyCard.h); 0: the studio's default card.

#include "BunnyCard.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/SegmentCanvas.h"
#include "views/TeachingPanel.h"

#include <QApplication>

#include <benchmark/benchmark.h>

namespace origamic {
namespace {

using bench::bunnyCard;

template <class View, class Update>
void viewBenchmark(benchmark::State& state, Update update)
{
    const CardResult& c = bunnyCard(static_cast<int>(state.range(0)));
    View view;
    view.resize(900, 700);
    for (auto _ : state) {
        update(view, c);
        QCoreApplication::processEvents();
    }
    state.SetLabel(std::to_string(c.layout.layers.layers.size()) + " layers, " + std::to_string(c.layout.patches.size()) + " patches");
}

/// The worker thread's share of drawing a card: fitting its cut curves (output/CardOutline.h).
void BM_OutlineOfInTheWorker(benchmark::State& state)
{
    const CardResult& c = bunnyCard(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(outlineOf(c.layout));
}

void BM_LayoutViewSetCard(benchmark::State& state)
{
    viewBenchmark<ui::LayoutView>(state, [](ui::LayoutView& v, const CardResult& c) { v.setCard(c); });
}
void BM_SegmentCanvasSetResult(benchmark::State& state)
{
    viewBenchmark<ui::SegmentCanvas>(state,
                                     [](ui::SegmentCanvas& v, const CardResult& c) { v.setResult(c.shape, c.layout.card); });
}
void BM_LayerGraphViewSetCard(benchmark::State& state)
{
    viewBenchmark<ui::LayerGraphView>(state, [](ui::LayerGraphView& v, const CardResult& c) { v.setCard(c); });
}
void BM_TeachingPanelSetCard(benchmark::State& state)
{
    viewBenchmark<ui::TeachingPanel>(state, [](ui::TeachingPanel& v, const CardResult& c) { v.setCard(c); });
}
BENCHMARK(BM_OutlineOfInTheWorker)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayoutViewSetCard)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentCanvasSetResult)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayerGraphViewSetCard)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TeachingPanelSetCard)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace origamic

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
