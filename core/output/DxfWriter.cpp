// DXF for cutting plotters via dime: layers CUT, MOUNTAIN, VALLEY, OUTLINE; cuts as polylines (Export.h).
#include "output/Export.h"
#include "output/ExportCommon.h"

#include <dime/Layer.h>
#include <dime/Model.h>
#include <dime/Output.h>
#include <dime/entities/Line.h>
#include <dime/entities/Polyline.h>
#include <dime/entities/Vertex.h>
#include <dime/sections/EntitiesSection.h>
#include <dime/sections/HeaderSection.h>
#include <dime/sections/TablesSection.h>
#include <dime/tables/LayerTable.h>
#include <dime/tables/Table.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace origamic {

namespace {

using namespace exportdetail;

constexpr double kFlattenToleranceMm = 0.05;

// AutoCAD colour index per layer: white/black, red, blue, grey.
struct LayerDef {
    const char* name;
    int16 colour;
};
constexpr LayerDef kLayers[] = {{"CUT", 7}, {"MOUNTAIN", 1}, {"VALLEY", 5}, {"OUTLINE", 8}};

} // namespace

void writeDxf(const CardOutline& outline, const std::filesystem::path& path)
{
    const double W = outline.widthMm, H = outline.heightMm;
    // DXF y is up: the sheet's bottom-left corner at the origin.
    auto vec = [&](double x, double v) { return dimeVec3f(dxfdouble(x + W / 2), dxfdouble(v + H / 2), 0); };

    dimeModel model;
    model.init();

    // $INSUNITS = 4 (millimetres), so CAD and plotter software do not guess inches.
    auto* header = new dimeHeaderSection(model.getMemHandler());
    {
        const int codes[] = {70};
        dimeParam value;
        value.int16_data = 4;
        header->setVariable("$INSUNITS", codes, &value, 1, model.getMemHandler());
        const int verCodes[] = {1};
        dimeParam ver;
        ver.string_data = "AC1009";
        header->setVariable("$ACADVER", verCodes, &ver, 1, model.getMemHandler());
    }
    model.insertSection(header);

    auto* tables = new dimeTablesSection(model.getMemHandler());
    auto* layerTable = new dimeTable(model.getMemHandler());
    layerTable->setTableName("LAYER");
    const dimeLayer* layers[4] = {};
    for (int k = 0; k < 4; ++k) {
        auto* entry = new dimeLayerTable;
        entry->setLayerName(kLayers[k].name, model.getMemHandler());
        entry->setColorNumber(kLayers[k].colour);
        entry->registerLayer(&model);
        layerTable->insertTableEntry(entry);
        layers[k] = model.addLayer(kLayers[k].name, kLayers[k].colour);
    }
    tables->insertTable(layerTable);
    model.insertSection(tables);
    model.insertSection(new dimeEntitiesSection(model.getMemHandler()));

    auto addLine = [&](const dimeLayer* layer, dimeVec3f a, dimeVec3f b) {
        auto* line = new dimeLine;
        line->setLayer(layer);
        line->setCoords(0, a);
        line->setCoords(1, b);
        model.addEntity(line);
    };
    auto addPolyline = [&](const dimeLayer* layer, const std::vector<SheetPoint>& pts, bool closed) {
        auto* poly = new dimePolyline;
        poly->setLayer(layer);
        if (closed) poly->setFlags(dimePolyline::CLOSED);
        std::vector<dimeVertex*> vertices;
        for (const SheetPoint& q : pts) {
            auto* vtx = new dimeVertex;
            vtx->setCoords(vec(q.x, q.v));
            vtx->setLayer(layer);
            vertices.push_back(vtx);
        }
        poly->setCoordVertices(vertices.data(), static_cast<int>(vertices.size()));
        model.addEntity(poly);
    };

    // Outline as four lines, so every kind is on its own layer.
    addLine(layers[3], vec(-W / 2, -H / 2), vec(W / 2, -H / 2));
    addLine(layers[3], vec(W / 2, -H / 2), vec(W / 2, H / 2));
    addLine(layers[3], vec(W / 2, H / 2), vec(-W / 2, H / 2));
    addLine(layers[3], vec(-W / 2, H / 2), vec(-W / 2, -H / 2));
    for (const FoldLine& f : outline.folds)
        addLine(layers[f.kind == FoldKind::Mountain ? 1 : 2], vec(f.a.x, f.a.v), vec(f.b.x, f.b.v));
    for (const CutPath& c : outline.cuts) {
        if (c.segments.empty()) continue;
        std::vector<SheetPoint> pts{c.segments.front().p0};
        for (const CubicSegment& s : c.segments) flatten(s, kFlattenToleranceMm, pts);
        if (c.closed && pts.size() > 1) pts.pop_back();  // the CLOSED flag joins last to first
        if (pts.size() == 2 && !c.closed) addLine(layers[0], vec(pts[0].x, pts[0].v), vec(pts[1].x, pts[1].v));
        else addPolyline(layers[0], pts, c.closed);
    }

    replaceFile(path, [&](const std::filesystem::path& temporary) {
        FILE* fp = std::fopen(temporary.c_str(), "wb");
        if (!fp) throw std::runtime_error(cannotWrite(path, std::strerror(errno)));
        bool ok = false;
        {
            dimeOutput out;
            out.setFileHandle(fp);
            ok = model.write(&out);
        }
        const bool closedOk = std::fclose(fp) == 0;
        if (!ok || !closedOk) throw std::runtime_error(cannotWrite(path, "DXF output failed"));
    });
}

} // namespace origamic
