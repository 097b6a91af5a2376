// The JSON report (docs/report-format.md): everything a reader needs to check or rebuild the card.
#include "output/Export.h"
#include "output/ExportCommon.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

namespace origamic {

namespace {

constexpr double kLengthToleranceMm = 0.001;  // flattening for a cut's length

const char* kindName(PatchKind k)
{
    switch (k) {
    case PatchKind::Backdrop: return "backdrop";
    case PatchKind::Ground: return "ground";
    case PatchKind::Layer: return "layer";
    case PatchKind::Connection: return "connection";
    }
    return "layer";
}

} // namespace

void writeReport(const SheetLayout& layout, const StabilityReport& stability, const ReportContext& context,
                 const std::filesystem::path& path)
{
    using json = nlohmann::ordered_json;  // keys in document order, as docs/report-format.md lists them
    const double px = layout.card.pxPerMm > 0 ? layout.card.pxPerMm : 1;
    const double pxArea = 1 / (px * px);
    json j;
    j["format"] = "origamic-card-report";
    j["version"] = 1;
    j["units"] = "mm";
    j["sheet"] = {{"width", layout.card.widthMm}, {"height", layout.card.heightMm}, {"px_per_mm", layout.card.pxPerMm}};
    j["central_fold"] = {{"v", 0}, {"y_svg", layout.card.heightMm / 2}};
    j["model"] = context.modelPath;
    j["model_to_card"] = json::array();
    for (double m : context.modelToCard.m) j["model_to_card"].push_back(m);

    std::map<int, const LayerStability*> byLayer;
    for (const LayerStability& s : stability.layers) byLayer[s.layer] = &s;
    j["layers"] = json::array();
    for (const Layer& l : layout.layers.layers) {
        json e = {{"id", l.id},
                  {"depth_rank", l.rank},
                  {"distance", l.distanceMm},
                  {"mean_depth", l.meanDepth},
                  {"area_mm2", l.pixelCount * pxArea},
                  {"touches_ground", l.touchesGround},
                  {"anchor", {{"x", l.anchorMm.x}, {"y", l.anchorMm.y}}}};
        const auto it = byLayer.find(l.id);
        const LayerStability* s = it == byLayer.end() ? nullptr : it->second;
        e["paper_rule"] = s ? static_cast<int>(s->paperRule) : 0;
        e["paper_stable"] = s ? s->paperStable : false;
        e["rigid"] = s ? s->rigid : false;
        e["moving_patches"] = s ? s->movingPatches : std::vector<int>{};
        e["reason"] = s ? s->reason : std::string("not assessed");
        const auto h = std::find_if(context.holds.begin(), context.holds.end(), [&](const LayerHold& x) { return x.layer == l.id; });
        if (h != context.holds.end()) {
            json held = {{"kind", holdKindName(h->kind)},
                         {"rigid", h->rigid},
                         {"chosen", h->chosen},
                         {"measured_rank", h->measuredRank},
                         {"rank", h->rank},
                         {"depth_error_mm", h->depthErrorMm},
                         {"measured_distance", l.measuredMm},
                         {"description", h->describe()},
                         {"repairs", h->repairs}};
            if (h->kind == HoldKind::Shelf) {
                held["on_layer"] = h->onLayer;
                held["shoulder"] = h->shoulder;
            }
            if (h->kind == HoldKind::SupportStrip) held["hidden_mm2"] = h->hiddenMm2;
            e["held_by"] = held;
        }
        j["layers"].push_back(e);
    }

    if (!context.initialLayers.empty()) {
        j["initial_layers"] = json::array();
        for (const Layer& l : context.initialLayers)
            j["initial_layers"].push_back({{"id", l.id},
                                           {"depth_rank", l.rank},
                                           {"distance", l.distanceMm},
                                           {"area_mm2", l.pixelCount * pxArea},
                                           {"anchor", {{"x", l.anchorMm.x}, {"y", l.anchorMm.y}}}});
    }

    j["connections"] = json::array();
    for (std::size_t i = 0; i < layout.connections.size(); ++i) {
        const Connection& c = layout.connections[i];
        j["connections"].push_back({{"index", i},
                                    {"source", c.source},
                                    {"target", c.target},
                                    {"kind", c.kind == ConnectionKind::Horizontal ? "horizontal" : "vertical"},
                                    {"height", c.heightMm},
                                    {"x0", c.x0Mm},
                                    {"x1", c.x1Mm},
                                    {"width", c.widthMm},
                                    {"score", c.score},
                                    {"erosion", c.erosion},
                                    {"reinforcement", c.reinforcement}});
    }

    j["patches"] = json::array();
    for (const Patch& p : layout.patches) {
        json e = {{"id", p.id}, {"kind", kindName(p.kind)}, {"vertical", p.vertical()}, {"layer", p.layer},
                  {"connection", p.connection}, {"area_mm2", p.pixelCount * pxArea}};
        if (p.vertical()) e["distance"] = p.distanceMm;
        else e["height"] = p.heightMm;
        j["patches"].push_back(e);
    }

    j["folds"] = json::array();
    for (const Fold& f : layout.folds)
        j["folds"].push_back({{"kind", f.kind == FoldKind::Mountain ? "mountain" : "valley"},
                              {"v", f.vMm},
                              {"x0", f.x0Mm},
                              {"x1", f.x1Mm},
                              {"vertical_patch", f.verticalPatch},
                              {"horizontal_patch", f.horizontalPatch}});

    // The cuts as drawn: how many nodes a cutting machine's software gets for each.
    j["cuts"] = json::array();
    if (context.outline)
        for (const CutPath& c : context.outline->cuts) {
            if (c.segments.empty()) continue;
            int lines = 0;
            std::vector<SheetPoint> pts{c.segments.front().p0};
            for (const CubicSegment& s : c.segments) {
                lines += exportdetail::isStraight(s) ? 1 : 0;
                exportdetail::flatten(s, kLengthToleranceMm, pts);
            }
            double length = 0;
            for (std::size_t k = 0; k + 1 < pts.size(); ++k) length += std::hypot(pts[k + 1].x - pts[k].x, pts[k + 1].v - pts[k].v);
            const int pieces = static_cast<int>(c.segments.size());
            j["cuts"].push_back({{"nodes", pieces + (c.closed ? 0 : 1)},
                                 {"curves", pieces - lines},
                                 {"lines", lines},
                                 {"closed", c.closed},
                                 {"length", length}});
        }

    j["stability"] = {{"rigid", stability.rigid},
                      {"paper_stable", stability.paperStable},
                      {"degrees_of_freedom", stability.linkage.degreesOfFreedom},
                      {"free_patches", stability.linkage.freePatches},
                      {"constraint_rows", stability.linkage.constraintRows},
                      {"rank", stability.linkage.rank},
                      {"moving_patches", stability.linkage.moving}};

    json params = json::object();
    for (const auto& [k, v] : context.parameters) params[k] = v;
    for (const auto& [k, v] : context.textParameters) params[k] = v;
    j["parameters"] = params;
    json times = json::object();
    double total = 0;
    for (const StageTime& t : context.times) {
        // A stage run twice (e.g. after an edit) adds up rather than hiding the first run.
        times[t.stage] = times.value(t.stage, 0.0) + t.milliseconds;
        total += t.milliseconds;
    }
    if (!times.contains("total")) times["total"] = total;
    j["times_ms"] = times;
    j["silhouette_iou"] = context.silhouetteIoU;
    j["depth_agreement"] = context.depthAgreement;
    j["refinement"] = context.refinementLog;
    json notes = json::array();
    for (const std::string& n : layout.notes) notes.push_back(n);
    for (const LayerNote& n : layout.layers.notes) notes.push_back(n.message);
    j["notes"] = notes;

    const std::string text = j.dump(2) + '\n';
    exportdetail::replaceFile(path, [&](const std::filesystem::path& temporary) {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) throw std::runtime_error(exportdetail::cannotWrite(path, std::strerror(errno)));
        file << text;
        file.close();
        if (!file) throw std::runtime_error(exportdetail::cannotWrite(path, "write failed"));
    });
}

} // namespace origamic
