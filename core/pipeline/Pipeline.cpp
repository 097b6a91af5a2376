#include "pipeline/Pipeline.h"
#include "pipeline/Stages.h"

#include "common/Error.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <set>

namespace origamic {

void PipelineParams::validate() const
{
    if (!(card.widthMm >= 20 && card.widthMm <= 2000)) throw ParameterError("--card", "width must be 20..2000 mm");
    if (!(card.heightMm >= 20 && card.heightMm <= 2000)) throw ParameterError("--card", "height must be 20..2000 mm");
    if (!(card.pxPerMm >= 0.5 && card.pxPerMm <= 50)) throw ParameterError("--px-per-mm", "must be 0.5..50");
    shape.validate();
    layers.validate();
    layout.validate();
    if (maxRefinements < 0) throw ParameterError("--max-refinements", "must not be negative");
}

namespace {

int connectionCount(const SheetLayout& layout, int layer)
{
    int n = 0;
    for (const Connection& c : layout.connections) n += (c.source == layer || c.target == layer) ? 1 : 0;
    return n;
}

/// §5.4: first a layer with no connection, then one with a single connection, then any other;
/// within a priority the smallest layer, so the big layers of the relief are kept longest.
int pickUnstableLayer(const SheetLayout& layout, const StabilityReport& report)
{
    int best = 0, bestPriority = std::numeric_limits<int>::max(), bestPixels = 0;
    for (const LayerStability& s : report.layers) {
        if (s.rigid) continue;
        const int n = connectionCount(layout, s.layer);
        const int priority = n == 0 ? 0 : n == 1 ? 1 : 2;
        const int pixels = layout.layers.layers[static_cast<std::size_t>(s.layer - 1)].pixelCount;
        if (priority < bestPriority || (priority == bestPriority && pixels < bestPixels)) {
            bestPriority = priority;
            bestPixels = pixels;
            best = s.layer;
        }
    }
    return best;
}

int rigidLayerCount(const StabilityReport& report)
{
    return static_cast<int>(std::count_if(report.layers.begin(), report.layers.end(),
                                          [](const LayerStability& s) { return s.rigid; }));
}

/// The neighbour nearest in depth (§5.4, §4.2.2), 0 when the layer has none.
int nearestNeighbourInDepth(const LayerSet& set, int layer)
{
    const LayerGraph graph(set);
    std::set<int> neighbours;
    for (int v : graph.parents(layer)) neighbours.insert(v);
    for (int v : graph.children(layer)) neighbours.insert(v);
    const double depth = set.layers[static_cast<std::size_t>(layer - 1)].meanDepth;
    int best = 0;
    double bestGap = std::numeric_limits<double>::max();
    for (int v : neighbours) {
        if (v < 1 || v > graph.layerCount()) continue;
        const double gap = std::abs(set.layers[static_cast<std::size_t>(v - 1)].meanDepth - depth);
        if (gap < bestGap) {
            bestGap = gap;
            best = v;
        }
    }
    return best;
}

std::string describeLayer(const LayerSet& set, int layer)
{
    const Vec2 a = set.layers[static_cast<std::size_t>(layer - 1)].anchorMm;
    char buf[96];
    std::snprintf(buf, sizeof buf, "layer %d (at %.1f, %.1f mm)", layer, a.x, a.y);
    return buf;
}

} // namespace

void refineUntilRigid(LayerSet layers, const PipelineParams& params, CardResult& result)
{
    result.layout = layoutCard(layers, params.layout);
    result.stability = assessStability(result.layout);
    result.initialStability = result.stability;
    for (int round = 0; round < params.maxRefinements && !result.stability.rigid; ++round) {
        if (stopIfCancelled(params, result)) return;
        // Physics first: a connection that makes a layer rigid keeps the layer's shape.
        bool changed = false;
        for (const LayerStability& s : result.stability.layers) {
            if (s.rigid) continue;
            if (reinforceLayer(result.layout, s.layer, params.layout)) {
                changed = true;
                result.refinementLog.push_back("reinforced " + describeLayer(result.layout.layers, s.layer));
            }
        }
        if (changed) {
            result.stability = assessStability(result.layout);
            if (result.stability.rigid) break;
        }
        // A floating layer that still moves may stand on the ground by a strip of its own; kept only
        // when the linkage then holds more layers than before (GEOMETRY.md decides, not the picture).
        for (std::size_t i = 0; i < result.stability.layers.size(); ++i) {
            const LayerStability s = result.stability.layers[i];  // the report is replaced below
            if (s.rigid) continue;
            if (!groundStripFits(result.layout, s.layer, params.layout)) {
                addGroundStrip(result.layout, s.layer, params.layout);  // only notes why not
                continue;
            }
            SheetLayout before = result.layout;
            if (!addGroundStrip(result.layout, s.layer, params.layout)) continue;
            StabilityReport after = assessStability(result.layout);
            if (rigidLayerCount(after) > rigidLayerCount(result.stability)) {
                result.stability = std::move(after);
                result.refinementLog.push_back("stood " + describeLayer(result.layout.layers, s.layer)
                                               + " on the ground with a strip of its own");
            } else
                result.layout = std::move(before);
        }
        if (result.stability.rigid) break;
        const int unstable = pickUnstableLayer(result.layout, result.stability);
        if (unstable == 0) {
            // The refinement merges layers that move; here every layer is rigid and a piece between them moves.
            std::string ids;
            for (int id : result.stability.linkage.moving) {
                const Patch& patch = result.layout.patches[static_cast<std::size_t>(id)];
                ids += (ids.empty() ? "" : ", ") + std::to_string(id) + " ("
                    + (patch.kind == PatchKind::Connection ? "connection " + std::to_string(patch.connection)
                       : patch.kind == PatchKind::Layer    ? "layer " + std::to_string(patch.layer)
                       : patch.kind == PatchKind::Ground   ? std::string("a loose piece of ground")
                                                           : std::string("a loose piece of backdrop"))
                    + ")";
            }
            result.failure = "every layer is rigid, but sheet patch" + std::string(result.stability.linkage.moving.size() == 1 ? " " : "es ")
                + ids + " can still move, and the refinement only merges layers that move";
            return;
        }
        const int into = nearestNeighbourInDepth(result.layout.layers, unstable);
        if (into == 0) {
            result.failure = describeLayer(result.layout.layers, unstable)
                + " is not rigid and has no neighbouring layer to merge into: "
                + result.stability.layers[static_cast<std::size_t>(unstable - 1)].reason;
            return;
        }
        result.refinementLog.push_back("merged " + describeLayer(result.layout.layers, unstable) + " into "
                                       + describeLayer(result.layout.layers, into));
        layers = result.layout.layers;
        mergeLayers(layers, unstable, into, params.layers);
        result.layout = layoutCard(layers, params.layout);
        result.stability = assessStability(result.layout);
    }
    if (!result.stability.rigid) {
        std::string why;
        for (const LayerStability& s : result.stability.layers)
            if (!s.rigid) {
                why = describeLayer(result.layout.layers, s.layer) + ": " + s.reason;
                break;
            }
        result.failure = "the card is still not rigid after " + std::to_string(params.maxRefinements)
            + " refinement rounds; " + (why.empty() ? "a connection or loose piece moves" : why);
    }
}

double silhouetteIoU(const SheetLayout& layout, const Mask& silhouette)
{
    if (silhouette.empty()) return 0;
    Mask popup(silhouette.width, silhouette.height, 0);
    const double p = layout.card.pxPerMm;
    // Per patch: how many rows a layer patch's sheet cell lies below its front view pixel, or −1.
    std::vector<int> shift(layout.patches.size(), -1);
    for (std::size_t i = 0; i < layout.patches.size(); ++i)
        if (layout.patches[i].kind == PatchKind::Layer) shift[i] = static_cast<int>(std::lround(layout.patches[i].distanceMm * p));
    for (int r = 0; r < layout.sheet.height; ++r) {
        const int* row = layout.sheet.data() + layout.sheet.index(0, r);
        for (int c = 0; c < layout.sheet.width; ++c) {
            if (row[c] < 0 || shift[static_cast<std::size_t>(row[c])] < 0) continue;
            const int rf = r - shift[static_cast<std::size_t>(row[c])];  // back from v = y − d
            if (popup.contains(c, rf)) popup.at(c, rf) = 1;
        }
    }
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < popup.pixels.size(); ++i) {
        both += (popup.pixels[i] && silhouette.pixels[i]) ? 1 : 0;
        either += (popup.pixels[i] || silhouette.pixels[i]) ? 1 : 0;
    }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 0;
}

CardResult generateCard(const Scene& scene, const PipelineParams& params)
{
    params.validate();
    CardResult result;
    if (stopIfCancelled(params, result)) return result;
    runProjectionStage(scene, params, result);
    if (stopIfCancelled(params, result)) return result;
    runShapeStageOf(params, result);
    if (stopIfCancelled(params, result)) return result;
    runLayoutStage(params, result);
    return result;
}

bool stopIfCancelled(const PipelineParams& params, CardResult& result)
{
    if (!params.cancelled || !params.cancelled()) return false;
    result.cancelled = true;
    result.failure = "cancelled";
    return true;
}

} // namespace origamic
