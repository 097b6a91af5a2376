#pragma once
// The fixture card of the views' benchmarks: the bundled bunny on a 100 × 200 mm card whose front
// view is n × n/2 pixels (as bench_shape's), with its cut curves fitted as the studio's worker does;
// n = 0 is the card the studio opens on the bundled bunny (every parameter at its default, both
// searches: 4 layers where the n-pixel cards have one or two).

#include "output/CardOutline.h"
#include "pipeline/Pipeline.h"

#include <map>
#include <memory>

namespace origamic::bench {

inline const CardResult& bunnyCard(int n)
{
    static std::map<int, std::unique_ptr<CardResult>> cache;
    auto& slot = cache[n];
    if (!slot) {
        Scene scene;
        scene.models.push_back({loadMesh(ORIGAMIC_SAMPLE_MODEL), {}});
        PipelineParams params;
        if (n > 0) {
            params.card.widthMm = 100;
            params.card.heightMm = 200;
            params.card.pxPerMm = n / 100.0;
            // One cut in one quantization: the searches' ten cards would take minutes at 2048 pixels.
            params.shape.searchDepthBands = false;
            params.layers.searchDepthModes = false;
        }
        slot = std::make_unique<CardResult>(generateCard(scene, params));
        slot->outline = std::make_shared<const CardOutline>(outlineOf(slot->layout));
    }
    return *slot;
}

} // namespace origamic::bench
