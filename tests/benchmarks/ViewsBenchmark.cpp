// What one pipeline run costs the studio's GUI thread: each view's update from a finished card of the
// bundled bunny (the worker thread does the pipeline; these run on the GUI thread and are what could
// make the window stutter). Offscreen platform; the VTK views are in bench_model_view (GL).
// Argument N: the front view's pixels across (BunnyCard.h); 0: the studio's default card. Since the
// worker makes the views' pictures (views/CardPictures.h), BM_CardPicturesInTheWorker is the worker's
// share and the *SwapIn benchmarks the GUI thread's, view by view (all of them at once, with the
// preview and the frames drawn: BM_FinishedRunOnTheGuiThread in bench_model_view).

#include "BunnyCard.h"
#include "views/CardPictures.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/SegmentCanvas.h"
#include "views/SuggestionsPanel.h"
#include "document/StudioDocument.h"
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
/// The worker thread's share of showing a card since issue 14: every view's picture (CardPictures.h),
/// with the graph's hold forecasts under the default connection parameters.
void BM_CardPicturesInTheWorker(benchmark::State& state)
{
    const CardResult& c = bunnyCard(static_cast<int>(state.range(0)));
    const LayoutParams params;
    for (auto _ : state) benchmark::DoNotOptimize(ui::picturesOf(c, &params));
}

/// Its parts: 0 the canvas's, 1 the layout view's, 2 the graph's without and 3 with its forecasts, 4 the
/// preview's, 5 the Suggestions dock's, 6 the teaching panel's (made only while the panel is shown).
void BM_PictureInTheWorker(benchmark::State& state)
{
    const CardResult& c = bunnyCard(static_cast<int>(state.range(1)));
    const LayoutParams params;
    const auto part = state.range(0);
    for (auto _ : state) {
        if (part == 0) benchmark::DoNotOptimize(ui::segmentPictureOf(c.shape, c.layout.card));
        if (part == 1) benchmark::DoNotOptimize(ui::layoutPictureOf(c));
        if (part == 2 || part == 3) benchmark::DoNotOptimize(ui::graphPictureOf(c, part == 3 ? &params : nullptr));
        if (part == 4) benchmark::DoNotOptimize(ui::previewPictureOf(c.layout));
        if (part == 5) benchmark::DoNotOptimize(ui::currentCardPictureOf(c));
        if (part == 6) benchmark::DoNotOptimize(ui::teachingPictureOf(c));
    }
}

/// The GUI thread's share per view: the picture made beforehand is only swapped in.
void BM_SegmentCanvasSwapIn(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    const auto picture = ui::segmentPictureOf(card.shape, card.layout.card);
    viewBenchmark<ui::SegmentCanvas>(state, [&](ui::SegmentCanvas& v, const CardResult&) { v.setPicture(picture); });
}
void BM_LayoutViewSwapIn(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    const auto picture = ui::layoutPictureOf(card);
    viewBenchmark<ui::LayoutView>(state, [&](ui::LayoutView& v, const CardResult& c) { v.setCard(c, picture); });
}
void BM_TeachingPanelSwapIn(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    const auto picture = ui::teachingPictureOf(card);
    viewBenchmark<ui::TeachingPanel>(state, [&](ui::TeachingPanel& v, const CardResult& c) { v.setCard(c, picture); });
}
void BM_LayerGraphViewSwapIn(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);  // as the runner hands it over
    const LayoutParams params;
    const auto picture = ui::graphPictureOf(card, &params);
    viewBenchmark<ui::LayerGraphView>(state, [&](ui::LayerGraphView& v, const CardResult&) {
        v.setLayoutParams(params);
        v.setCard(shared, picture);
    });
}
BENCHMARK(BM_CardPicturesInTheWorker)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
/// The Suggestions dock's "current card" line, which every shown layout stage updates on the GUI thread too
/// (MainWindow::showStage): its thumbnail of the card and the card's score.
void BM_SuggestionsPanelSetCurrentCard(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    ui::StudioDocument doc;
    ui::SuggestionsPanel panel(&doc);
    panel.resize(300, 700);
    for (auto _ : state) {
        panel.setCurrentCard(card);
        QCoreApplication::processEvents();
    }
}

void BM_SuggestionsPanelSwapIn(benchmark::State& state)
{
    const CardResult& card = bunnyCard(static_cast<int>(state.range(0)));
    const auto picture = ui::currentCardPictureOf(card);
    ui::StudioDocument doc;
    ui::SuggestionsPanel panel(&doc);
    panel.resize(300, 700);
    for (auto _ : state) {
        panel.setCurrentCard(*picture);
        QCoreApplication::processEvents();
    }
}

BENCHMARK(BM_SuggestionsPanelSetCurrentCard)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SuggestionsPanelSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PictureInTheWorker)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {1024, 0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentCanvasSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayoutViewSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LayerGraphViewSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TeachingPanelSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond);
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
