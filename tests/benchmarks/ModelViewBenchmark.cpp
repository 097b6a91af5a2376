// What a light drag costs the model view, frame by frame: a new light direction, the shading's n·l
// scalars recomputed and the VTK frame drawn (issue 14: at least 30 frames per second); and what a
// finished run costs the GUI thread in the 3D preview (its VTK panels rebuilt and drawn). Needs GL, so
// an X server: `xvfb-run -a -s "-screen 0 1600x1000x24" bench_model_view`. Mesa's software renderer
// under Xvfb draws on the CPU: a GPU draws faster, the scalars and VTK's arrays cost the same.

#include "BunnyCard.h"
#include "SyntheticScenes.h"
#include "document/StudioDocument.h"
#include "views/SuggestionsPanel.h"
#include "mesh/Clustering.h"
#include "mesh/Mesh.h"
#include "views/CardPictures.h"
#include "views/LayerGraphView.h"
#include "views/LayoutView.h"
#include "views/ModelLightView.h"
#include "views/PopupPreview.h"
#include "views/SegmentCanvas.h"
#include "vtk/VtkOpenGLWidget.h"

#include <QApplication>
#include <QGridLayout>
#include <QMouseEvent>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>

namespace origamic {
namespace {

/// The bundled bunny, or a UV sphere of 2 × n² triangles: "sphere6M" is the size of issue 15's model.
std::shared_ptr<const Mesh> mesh(const std::string& which)
{
    static std::map<std::string, std::shared_ptr<const Mesh>> cache;
    auto& slot = cache[which];
    if (!slot)
        slot = which == "bunny" ? std::make_shared<const Mesh>(loadMesh(ORIGAMIC_SAMPLE_MODEL))
                                : std::make_shared<const Mesh>(test::makeSphere({0, 0, 0}, 1, 1730, 1730));
    return slot;
}

/// A 900 × 600 model view of `scene`, shown, its first frame drawn: that frame builds the GPU arrays,
/// so it is not a frame of a drag.
void showFirstFrame(ui::ModelLightView& view, const ui::ModelLightScene& scene)
{
    view.resize(900, 600);
    view.setScene(scene);
    view.show();
    QCoreApplication::processEvents();
    view.vtkWidget()->repaint();
}

/// The light's direction `step` frames into a drag: 2° a frame along an arc over the viewer's hemisphere.
double dragAngle(int step) { return (step % 90) * 2 * std::numbers::pi / 180; }

/// One frame of a drag per iteration: the light moves 2° along an arc over the viewer's hemisphere.
/// With `cap`, the mesh is drawn from its clustered copy of at most `cap` triangles (the studio's previewOf).
void BM_LightDragFrame(benchmark::State& state, const std::string& which, bool preview)
{
    ui::ModelLightScene scene;
    scene.mesh = mesh(which);
    if (preview) {
        const auto cap = static_cast<std::size_t>(state.range(0));
        scene.drawn = cap == ui::kPreviewTriangles ? ui::previewOf(*scene.mesh)
                                                   : std::make_shared<const Mesh>(clusterVertices(*scene.mesh, cap));
    }
    ui::ModelLightView view;
    showFirstFrame(view, scene);
    int step = 0;
    for (auto _ : state) {
        const double a = dragAngle(step++);
        view.setLight(std::cos(a) * 0.7, 0.5, 0.5 + 0.3 * std::sin(a));
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    const std::size_t drawn = scene.drawn ? scene.drawn->triangles.size() : scene.mesh->triangles.size();
    state.counters["triangles_drawn"] = static_cast<double>(drawn);
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF at)
{
    const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(type, at, w->mapToGlobal(at), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, held, Qt::ShiftModifier);
    QCoreApplication::sendEvent(w, &e);
}

/// One frame of a Shift+drag of the light per iteration, by mouse events as a user makes them: the
/// huge mesh drawn still from its preview copy (kPreviewTriangles) and during the drag from its
/// coarser copy (draggedOf, kDragTriangles). The release, after the loop, draws the finer copy again.
void BM_LightDragByMouse(benchmark::State& state, const std::string& which)
{
    ui::ModelLightScene scene;
    scene.mesh = mesh(which);
    scene.drawn = ui::previewOf(*scene.mesh);
    scene.dragged = ui::draggedOf(*scene.mesh, scene.drawn);
    ui::ModelLightView view;
    showFirstFrame(view, scene);
    QWidget* gl = view.vtkWidget();
    const QPointF centre(gl->width() / 2.0, gl->height() / 2.0);
    sendMouse(gl, QEvent::MouseButtonPress, centre);
    sendMouse(gl, QEvent::MouseMove, centre + QPointF(1, 0));
    view.vtkWidget()->repaint();  // the first coarse frame builds its GPU arrays: not a drag frame
    const std::size_t drawn = view.drawnTriangles();
    int step = 0;
    for (auto _ : state) {
        const double a = dragAngle(step++);
        sendMouse(gl, QEvent::MouseMove, centre + QPointF(std::cos(a), std::sin(a)) * (gl->height() / 5.0));
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    sendMouse(gl, QEvent::MouseButtonRelease, centre);
    state.counters["triangles_drawn"] = static_cast<double>(drawn);
    state.counters["triangles_after_release"] = static_cast<double>(view.drawnTriangles());
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// A 900 × 700 3D preview, shown.
void showPreview(ui::PopupPreview& view)
{
    view.resize(900, 700);
    view.show();
    QCoreApplication::processEvents();
}

/// A finished run as the studio shows it with the 3D preview's tab raised: the card's panels rebuilt,
/// posed and drawn once (MainWindow::showStage). Argument 0: the studio's default card (BunnyCard.h).
void BM_PopupPreviewSetCard(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(0)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);  // as the runner hands it over
    ui::PopupPreview view;
    showPreview(view);
    for (auto _ : state) {
        view.setCard(shared);
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    state.SetLabel(std::to_string(card.layout.patches.size()) + " patches");
}

/// The preview's share when its panels come made (the worker's previewPictureOf): actors and the frame.
void BM_PopupPreviewSwapIn(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(0)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);
    const auto picture = ui::previewPictureOf(card.layout);
    ui::PopupPreview view;
    showPreview(view);
    for (auto _ : state) {
        view.setCard(shared, picture);
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    state.SetLabel(std::to_string(card.layout.patches.size()) + " patches");
}

/// The preview's frame alone, the card unchanged: what of BM_PopupPreviewSwapIn is drawing.
void BM_PopupPreviewFrame(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(0)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);
    ui::PopupPreview view;
    view.setCard(shared);
    showPreview(view);
    view.vtkWidget()->repaint();  // the first frame builds the GPU arrays
    for (auto _ : state) {
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
}

/// What a finished run costs the GUI thread in the default arrangement with the 3D preview shown
/// (issue 14: at most 16 ms at 1024²): the segment canvas, layout view, layer graph and preview in one
/// window, updated as MainWindow::showStage does and drawn (the preview's frame repainted, the rest
/// painted by the event loop), and the Suggestions dock's current card (tabbed behind Parameters: not drawn). Second argument 1: the pictures come made by the worker (picturesOf) and
/// are only swapped in; 0: the views make them on the GUI thread, as before issue 14's change; 2: as 1,
/// but each run brings pictures of their own (two sets of the card's, made apart, taken in turn), as a
/// rerun does: nothing the views keep from the last card (the preview's GPU arrays) fits the new one.
void BM_FinishedRunOnTheGuiThread(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(0)));
    const bool made = state.range(1) != 0;
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);
    const LayoutParams params;
    const ui::CardPicturesPtr sets[2] = {ui::picturesOf(card, &params),
                                         state.range(1) == 2 ? ui::picturesOf(card, &params) : nullptr};
    int run = 0;
    QWidget window;
    auto* grid = new QGridLayout(&window);
    auto* canvas = new ui::SegmentCanvas(&window);
    auto* layout = new ui::LayoutView(&window);
    auto* graph = new ui::LayerGraphView(&window);
    auto* preview = new ui::PopupPreview(&window);
    grid->addWidget(canvas, 0, 0);
    grid->addWidget(layout, 0, 1);
    grid->addWidget(graph, 1, 0);
    grid->addWidget(preview, 1, 1);
    ui::StudioDocument doc;
    ui::SuggestionsPanel suggestions(&doc);
    window.resize(1600, 1000);
    window.show();
    QCoreApplication::processEvents();
    for (auto _ : state) {
        const ui::CardPicturesPtr& pictures = sets[sets[1] ? run++ % 2 : 0];
        if (made) {
            canvas->setPicture(pictures->segments);
            layout->setCard(card, pictures->layout);
            graph->setLayoutParams(params);
            graph->setCard(shared, pictures->graph);
            preview->setCard(shared, pictures->preview);
            suggestions.setCurrentCard(*pictures->current);
        } else {
            canvas->setResult(card.shape, card.layout.card);
            layout->setCard(card);
            graph->setLayoutParams(params);
            graph->setCard(shared);
            preview->setCard(shared);
            suggestions.setCurrentCard(card);
        }
        preview->vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    state.SetLabel(std::to_string(card.layout.layers.layers.size()) + " layers, " + std::to_string(card.layout.patches.size())
                   + " patches" + (made ? ", pictures made in the worker" : ", pictures made here"));
}

/// One plain view of BM_FinishedRunOnTheGuiThread alone, shown: its picture swapped in and the view
/// painted at once (repaint, its children too). First argument: 0 the segment canvas, 1 the layout view, 2 the layer graph.
void BM_SwapInAndPaint(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(1)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);
    const LayoutParams params;
    const ui::CardPicturesPtr pictures = ui::picturesOf(card, &params);
    ui::SegmentCanvas canvas;
    ui::LayoutView layout;
    ui::LayerGraphView graph;
    QWidget* const views[] = {&canvas, &layout, &graph};
    QWidget* view = views[state.range(0)];
    view->resize(800, 500);
    view->show();
    QCoreApplication::processEvents();
    for (auto _ : state) {
        if (view == &canvas) canvas.setPicture(pictures->segments);
        if (view == &layout) layout.setCard(card, pictures->layout);
        if (view == &graph) {
            graph.setLayoutParams(params);
            graph.setCard(shared, pictures->graph);
        }
        view->repaint();
        QCoreApplication::processEvents();
    }
}

BENCHMARK(BM_SwapInAndPaint)->ArgsProduct({{0, 1, 2}, {1024, 0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FinishedRunOnTheGuiThread)->Args({1024, 1})->Args({0, 1})->Args({1024, 2})->Args({0, 2})->Args({1024, 0})->Args({0, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PopupPreviewFrame)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PopupPreviewSwapIn)->Arg(1024)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PopupPreviewSetCard)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LightDragFrame, bunny, std::string("bunny"), false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LightDragFrame, sphere6M_drawnWhole, std::string("sphere6M"), false)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_LightDragFrame, sphere6M_drawnFromPreview, std::string("sphere6M"), true)
    ->Arg(200000)->Arg(static_cast<long>(ui::kPreviewTriangles))->Arg(50000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LightDragByMouse, sphere6M, std::string("sphere6M"))->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
} // namespace origamic

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
