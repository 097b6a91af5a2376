// End to end on the bundled bunny: mesh → front view → segments → layers → layout. Checks what
// GEOMETRY.md demands of any layout, not a particular picture.
#include "TestPaths.h"
#include "layout/Layout.h"
#include "layout/LayoutDetail.h"

#include "layers/Layers.h"
#include "mesh/Mesh.h"
#include "mesh/Placement.h"
#include "projection/Projection.h"
#include "shape/Shape.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

using namespace origamic;

namespace {

const SheetLayout& bunnyLayout()
{
    static const SheetLayout layout = [] {
        Scene scene;
        SceneModel model{loadMesh(test::sampleModel()), {}};
        scene.models.push_back(std::move(model));
        const CardSpec card;  // 150 x 200 mm at 5 px/mm
        const ProjectionMaps maps = project(scene, card);
        const ShapeResult shape = runShapeStage(maps, ShapeParams{});
        const LayerSet layers = buildLayers(shape, card, LayerParams{});
        const auto t0 = std::chrono::steady_clock::now();
        SheetLayout l = layoutCard(layers, LayoutParams{});
        std::printf("bunny: %zu layers, %zu connections, layoutCard %.1f ms\n", layers.layers.size(),
                    l.connections.size(),
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        for (const Connection& c : l.connections)
            std::printf("  %s %d -> %d at h = %.1f mm, x [%.1f, %.1f], width %.1f mm, score %.1f, erosion %.2f\n",
                        c.kind == ConnectionKind::Horizontal ? "H" : "V", c.source, c.target, c.heightMm, c.x0Mm,
                        c.x1Mm, c.widthMm, c.score, c.erosion);
        for (const std::string& n : l.notes) std::printf("  note: %s\n", n.c_str());
        return l;
    }();
    return layout;
}

} // namespace

TEST(LayoutBunny, EveryFoldLiesAtHMinusD)
{
    const SheetLayout& l = bunnyLayout();
    ASSERT_FALSE(l.layers.layers.empty());
    ASSERT_FALSE(l.connections.empty());
    for (const Fold& f : l.folds) {
        const Patch& v = l.patches[static_cast<std::size_t>(f.verticalPatch)];
        const Patch& h = l.patches[static_cast<std::size_t>(f.horizontalPatch)];
        ASSERT_TRUE(v.vertical());
        ASSERT_FALSE(h.vertical());
        EXPECT_NEAR(f.vMm, h.heightMm - v.distanceMm, 1e-9);
    }
}

TEST(LayoutBunny, EverySheetPixelHasOneOwner)
{
    const SheetLayout& l = bunnyLayout();
    std::vector<int> counted(l.patches.size(), 0);
    for (int id : l.sheet.pixels) {
        ASSERT_LT(id, static_cast<int>(l.patches.size()));
        if (id >= 0) ++counted[static_cast<std::size_t>(id)];
    }
    for (const Patch& p : l.patches) EXPECT_EQ(counted[static_cast<std::size_t>(p.id)], p.pixelCount) << p.id;
    // Layers keep their distance; connections fold only at v = h − d_source and h − d_far.
    for (const Patch& p : l.patches)
        if (p.kind == PatchKind::Layer) {
            const double d = l.layers.layers[static_cast<std::size_t>(p.layer - 1)].distanceMm;
            EXPECT_DOUBLE_EQ(p.distanceMm, std::lround(d * l.card.pxPerMm) / l.card.pxPerMm);
        }
}

TEST(LayoutBunny, ConnectionsAreAtLeastMinConnectionWide)
{
    const SheetLayout& l = bunnyLayout();
    const LayoutParams params;
    for (std::size_t i = 0; i < l.connections.size(); ++i) {
        const Connection& c = l.connections[i];
        EXPECT_GE(c.widthMm + 1e-9, params.minConnectionMm) << "connection " << i;
        EXPECT_GT(c.score, 0);
        if (c.kind == ConnectionKind::Horizontal) {
            EXPECT_LE(c.erosion, params.epsilon + 1e-9);
        }
        EXPECT_GT(l.layers.layers.at(static_cast<std::size_t>(c.source - 1)).distanceMm,
                  c.target == 0 ? 0 : l.layers.layers.at(static_cast<std::size_t>(c.target - 1)).distanceMm);
    }
    for (const std::string& n : l.notes) EXPECT_EQ(n.find("had no room"), std::string::npos) << n;
}

TEST(LayoutBunny, ReinforcingEveryLayerKeepsTheGeometry)
{
    SheetLayout l = bunnyLayout();
    const LayoutParams params;
    for (const Layer& layer : l.layers.layers) reinforceLayer(l, layer.id, params);
    for (const Fold& f : l.folds) {
        const Patch& v = l.patches[static_cast<std::size_t>(f.verticalPatch)];
        const Patch& h = l.patches[static_cast<std::size_t>(f.horizontalPatch)];
        EXPECT_NEAR(f.vMm, h.heightMm - v.distanceMm, 1e-9);
    }
    for (std::size_t i = 0; i < l.connections.size(); ++i)
        EXPECT_GE(l.connections[i].widthMm + 1e-9, params.minConnectionMm) << "connection " << i;
}
