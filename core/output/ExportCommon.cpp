// Shared pieces of the writers (ExportCommon.h).
#include "output/ExportCommon.h"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

namespace origamic::exportdetail {

std::vector<std::optional<Rgb>> patchShades(const SheetLayout& layout)
{
    std::set<double> distances;
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer) distances.insert(p.distanceMm);
    const std::vector<double> sorted(distances.begin(), distances.end());  // deepest (smallest d) first
    auto layerShade = [&](double d) {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), d);
        const double t = sorted.size() > 1 ? double(it - sorted.begin()) / double(sorted.size() - 1) : 1.0;
        // Deep layers pale, front layers darker: the eye reads darker as nearer on a white card.
        return Rgb{0.80 - 0.35 * t, 0.86 - 0.33 * t, 0.93 - 0.25 * t};
    };
    std::map<int, double> layerDistance;
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer) layerDistance[p.layer] = p.distanceMm;

    std::vector<std::optional<Rgb>> out(layout.patches.size());
    for (const Patch& p : layout.patches) {
        const auto i = static_cast<std::size_t>(p.id);
        if (i >= out.size()) continue;
        if (p.kind == PatchKind::Layer) out[i] = layerShade(p.distanceMm);
        else if (p.kind == PatchKind::Connection) {
            double d = sorted.empty() ? 0 : sorted.back();
            if (p.connection >= 0 && static_cast<std::size_t>(p.connection) < layout.connections.size()) {
                const auto it = layerDistance.find(layout.connections[static_cast<std::size_t>(p.connection)].source);
                if (it != layerDistance.end()) d = it->second;
            }
            const Rgb c = layerShade(d);
            out[i] = Rgb{0.55 + 0.45 * c.r, 0.55 + 0.45 * c.g, 0.55 + 0.45 * c.b};  // lighter: it lies flat
        }
    }
    return out;
}

std::vector<PixelRect> patchRects(const LabelMap& sheet)
{
    std::vector<PixelRect> done, open;  // open: rectangles still growing down from the previous row
    for (int r = 0; r < sheet.height; ++r) {
        std::vector<PixelRect> row;
        for (int c = 0; c < sheet.width;) {
            const int id = sheet.at(c, r);
            int e = c + 1;
            while (e < sheet.width && sheet.at(e, r) == id) ++e;
            if (id >= 0) row.push_back({c, e, r, r + 1, id});
            c = e;
        }
        std::vector<PixelRect> next;
        std::size_t k = 0;
        for (PixelRect& run : row) {
            while (k < open.size() && open[k].c0 < run.c0) done.push_back(open[k++]);
            if (k < open.size() && open[k].c0 == run.c0 && open[k].c1 == run.c1 && open[k].patch == run.patch) {
                open[k].r1 = r + 1;
                next.push_back(open[k++]);
            } else
                next.push_back(run);
        }
        while (k < open.size()) done.push_back(open[k++]);
        open = std::move(next);
    }
    done.insert(done.end(), open.begin(), open.end());
    return done;
}

std::vector<LayerLabel> layerLabels(const SheetLayout& layout)
{
    const LabelMap& s = layout.sheet;
    std::vector<double> sx(layout.patches.size(), 0), sy(layout.patches.size(), 0);
    for (int r = 0; r < s.height; ++r)
        for (int c = 0; c < s.width; ++c) {
            const int id = s.at(c, r);
            if (id < 0 || static_cast<std::size_t>(id) >= layout.patches.size()) continue;
            sx[static_cast<std::size_t>(id)] += c + 0.5;
            sy[static_cast<std::size_t>(id)] += r + 0.5;
        }
    std::map<int, int> largest;  // layer → patch id
    for (const Patch& p : layout.patches) {
        if (p.kind != PatchKind::Layer || p.pixelCount <= 0) continue;
        auto it = largest.find(p.layer);
        if (it == largest.end() || layout.patches[static_cast<std::size_t>(it->second)].pixelCount < p.pixelCount)
            largest[p.layer] = p.id;
    }
    std::vector<LayerLabel> out;
    const double px = layout.card.pxPerMm;
    const int frontRows = layout.front.height > 0 ? layout.front.height : s.height / 2;
    for (auto [layer, id] : largest) {
        const auto i = static_cast<std::size_t>(id);
        const double n = layout.patches[i].pixelCount;
        const double cx = sx[i] / n, cy = sy[i] / n;
        // The centroid of a curved piece can fall outside it: take the patch pixel nearest to it.
        double best = 1e300;
        double bx = cx, by = cy;
        for (int r = 0; r < s.height; ++r)
            for (int c = 0; c < s.width; ++c) {
                if (s.at(c, r) != id) continue;
                const double d = std::hypot(c + 0.5 - cx, r + 0.5 - cy);
                if (d < best) best = d, bx = c + 0.5, by = r + 0.5;
            }
        out.push_back({layer, {bx / px - layout.card.widthMm / 2, (frontRows - by) / px}});
    }
    return out;
}

std::string num(double value)
{
    if (!std::isfinite(value)) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f", value);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

bool isStraight(const CubicSegment& s)
{
    auto off = [&](SheetPoint q) {
        const double dx = s.p1.x - s.p0.x, dv = s.p1.v - s.p0.v;
        const double l = std::hypot(dx, dv);
        return l > 0 ? std::abs((q.x - s.p0.x) * dv - (q.v - s.p0.v) * dx) / l : std::hypot(q.x - s.p0.x, q.v - s.p0.v);
    };
    return off(s.c0) < 1e-9 && off(s.c1) < 1e-9;
}

void flatten(const CubicSegment& s, double toleranceMm, std::vector<SheetPoint>& out)
{
    auto distToChord = [&](SheetPoint q) {
        const double dx = s.p1.x - s.p0.x, dv = s.p1.v - s.p0.v;
        const double l2 = dx * dx + dv * dv;
        const double t = l2 > 0 ? std::clamp(((q.x - s.p0.x) * dx + (q.v - s.p0.v) * dv) / l2, 0.0, 1.0) : 0.0;
        return std::hypot(q.x - (s.p0.x + t * dx), q.v - (s.p0.v + t * dv));
    };
    // The curve lies in its control hull, so flat control points bound the chord error.
    if (std::max(distToChord(s.c0), distToChord(s.c1)) <= toleranceMm) {
        out.push_back(s.p1);
        return;
    }
    auto mid = [](SheetPoint a, SheetPoint b) { return SheetPoint{(a.x + b.x) / 2, (a.v + b.v) / 2}; };
    const SheetPoint a = mid(s.p0, s.c0), b = mid(s.c0, s.c1), c = mid(s.c1, s.p1);
    const SheetPoint d = mid(a, b), e = mid(b, c), m = mid(d, e);
    flatten({s.p0, a, d, m}, toleranceMm, out);
    flatten({m, e, c, s.p1}, toleranceMm, out);
}

std::string cannotWrite(const std::filesystem::path& path, const std::string& reason)
{
    return "cannot write " + path.string() + ": " + reason;
}

void replaceFile(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& temporary)>& write)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path target = fs::is_symlink(path, ec) ? fs::weakly_canonical(path, ec) : path;
    if (fs::exists(target, ec)) {
        // Opened for appending, it is neither changed nor truncated: only asked whether it may be written.
        std::ofstream probe(target, std::ios::binary | std::ios::app);
        if (!probe) throw std::runtime_error(cannotWrite(path, std::strerror(errno)));
    }
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    const fs::path temporary = target.parent_path() / ("." + target.filename().string() + "." + std::to_string(stamp) + ".part");
    try {
        write(temporary);
    } catch (...) {
        const bool made = fs::exists(temporary, ec);
        fs::remove(temporary, ec);
        // A folder that takes no new file may still hold a file the user may write: written in place, as before.
        if (!made && fs::exists(target, ec)) return write(target);
        throw;
    }
    if (fs::exists(target, ec)) fs::permissions(temporary, fs::status(target, ec).permissions(), ec);
    fs::rename(temporary, target, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(temporary, ec);
        throw std::runtime_error(cannotWrite(path, reason));
    }
}

} // namespace origamic::exportdetail
