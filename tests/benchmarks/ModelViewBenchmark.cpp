// What a light drag costs the model view, frame by frame: a new light direction, the shading's n·l
// scalars recomputed and the VTK frame drawn (issue 14: at least 30 frames per second); and what a
// finished run costs the GUI thread in the 3D preview (its VTK panels rebuilt and drawn). Needs GL, so
// an X server: `xvfb-run -a -s "-screen 0 1600x1000x24" bench_model_view`. Mesa's software renderer
// under Xvfb draws on the CPU: a GPU draws faster, the scalars and VTK's arrays cost the same.

#include "BunnyCard.h"
#include "SyntheticScenes.h"
#include "document/StudioDocument.h"
#include "mesh/Clustering.h"
#include "mesh/Mesh.h"
#include "views/ModelLightView.h"
#include "views/PopupPreview.h"
#include "vtk/VtkOpenGLWidget.h"

#include <QApplication>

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
    view.resize(900, 600);
    view.setScene(scene);
    view.show();
    QCoreApplication::processEvents();
    view.vtkWidget()->repaint();  // the first frame builds the GPU arrays: not a drag frame
    int step = 0;
    for (auto _ : state) {
        const double a = (step++ % 90) * 2 * std::numbers::pi / 180;
        view.setLight(std::cos(a) * 0.7, 0.5, 0.5 + 0.3 * std::sin(a));
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    const std::size_t drawn = scene.drawn ? scene.drawn->triangles.size() : scene.mesh->triangles.size();
    state.counters["triangles_drawn"] = static_cast<double>(drawn);
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// A finished run as the studio shows it with the 3D preview's tab raised: the card's panels rebuilt,
/// posed and drawn once (MainWindow::showStage). Argument 0: the studio's default card (BunnyCard.h).
void BM_PopupPreviewSetCard(benchmark::State& state)
{
    const CardResult& card = bench::bunnyCard(static_cast<int>(state.range(0)));
    const std::shared_ptr<const CardResult> shared(std::shared_ptr<const CardResult>(), &card);  // as the runner hands it over
    ui::PopupPreview view;
    view.resize(900, 700);
    view.show();
    QCoreApplication::processEvents();
    for (auto _ : state) {
        view.setCard(shared);
        view.vtkWidget()->repaint();
        QCoreApplication::processEvents();
    }
    state.SetLabel(std::to_string(card.layout.patches.size()) + " patches");
}

BENCHMARK(BM_PopupPreviewSetCard)->Arg(1024)->Arg(2048)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LightDragFrame, bunny, std::string("bunny"), false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LightDragFrame, sphere6M_drawnWhole, std::string("sphere6M"), false)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_LightDragFrame, sphere6M_drawnFromPreview, std::string("sphere6M"), true)
    ->Arg(200000)->Arg(static_cast<long>(ui::kPreviewTriangles))->Arg(50000)->Unit(benchmark::kMillisecond)->UseRealTime();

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
