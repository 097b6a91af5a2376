#include "graph/LayeredLayout.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace origamic::ui {

namespace {

struct Proper {
    std::vector<int> column; // Per vertex (nodes first, then dummies).
    std::vector<double> height;
    std::vector<std::vector<int>> up, down;  // Neighbours in the column before / after.
    std::map<int, std::vector<int>> columns; // Column → vertices in order.
    std::vector<int> index;                  // Vertex → place in its column.

    void reindex()
    {
        for (auto& [c, vs] : columns)
            for (std::size_t i = 0; i < vs.size(); ++i) index[static_cast<std::size_t>(vs[i])] = static_cast<int>(i);
    }
    int at(int v) const { return index[static_cast<std::size_t>(v)]; }

    // Crossings among the segments of u and w towards one side if u stays above w.
    int crossingsIfAbove(int u, int w) const
    {
        int n = 0;
        for (const auto* side : {&up, &down})
            for (int a : (*side)[static_cast<std::size_t>(u)])
                for (int b : (*side)[static_cast<std::size_t>(w)]) n += at(a) > at(b);
        return n;
    }

    int crossings() const
    {
        int n = 0;
        for (const auto& [c, vs] : columns) {
            std::vector<std::pair<int, int>> segs;
            for (int v : vs)
                for (int d : down[static_cast<std::size_t>(v)]) segs.emplace_back(at(v), at(d));
            for (std::size_t i = 0; i < segs.size(); ++i)
                for (std::size_t j = i + 1; j < segs.size(); ++j)
                    n += (segs[i].first - segs[j].first) * (segs[i].second - segs[j].second) < 0;
        }
        return n;
    }

    // Orders one column by the mean place of its neighbours on one side; loners keep their place.
    void sortByBarycenter(std::vector<int>& vs, const std::vector<std::vector<int>>& side)
    {
        std::vector<std::pair<double, int>> keyed;
        for (int v : vs) {
            const auto& ns = side[static_cast<std::size_t>(v)];
            double key = at(v);
            if (!ns.empty()) {
                key = 0;
                for (int n : ns) key += at(n);
                key /= static_cast<double>(ns.size());
            }
            keyed.emplace_back(key, v);
        }
        std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t i = 0; i < vs.size(); ++i) vs[i] = keyed[i].second;
    }

    // Swaps neighbours in a column while that removes crossings (the "transpose" heuristic).
    void transpose()
    {
        for (bool improved = true; improved;) {
            improved = false;
            for (auto& [c, vs] : columns)
                for (std::size_t i = 0; i + 1 < vs.size(); ++i) {
                    const int u = vs[i], w = vs[i + 1];
                    if (crossingsIfAbove(w, u) < crossingsIfAbove(u, w)) {
                        std::swap(vs[i], vs[i + 1]);
                        index[static_cast<std::size_t>(u)] = static_cast<int>(i + 1);
                        index[static_cast<std::size_t>(w)] = static_cast<int>(i);
                        improved = true;
                    }
                }
        }
    }
};

// Least squares placement of one column: y_i as near `target_i` as possible with
// y_{i+1} − y_i ≥ sep_i, by pool-adjacent-violators on y_i − (sum of the separations above i).
std::vector<double> placeColumn(const std::vector<double>& target, const std::vector<double>& sep)
{
    const std::size_t n = target.size();
    std::vector<double> offset(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) offset[i] = offset[i - 1] + sep[i - 1];
    struct Block {
        double sum;
        int count;
    };
    std::vector<Block> blocks;
    for (std::size_t i = 0; i < n; ++i) {
        blocks.push_back({target[i] - offset[i], 1});
        while (blocks.size() > 1) {
            const Block& b = blocks.back();
            const Block& a = blocks[blocks.size() - 2];
            if (a.sum / a.count <= b.sum / b.count) break;
            const Block merged{a.sum + b.sum, a.count + b.count};
            blocks.pop_back();
            blocks.back() = merged;
        }
    }
    std::vector<double> y;
    std::size_t i = 0;
    for (const Block& b : blocks)
        for (int k = 0; k < b.count; ++k, ++i) y.push_back(b.sum / b.count + offset[i]);
    return y;
}

} // namespace

LayeredLayout layoutLayered(const std::vector<int>& column, const std::vector<std::pair<int, int>>& edges,
                            const std::vector<double>& height, double dummyHeight, double gap, int sweeps)
{
    const int n = static_cast<int>(column.size());
    LayeredLayout out;
    out.column = column;
    Proper g;
    g.column = column;
    g.height.assign(static_cast<std::size_t>(n), 1.0);
    for (int v = 0; v < n && static_cast<std::size_t>(v) < height.size(); ++v)
        g.height[static_cast<std::size_t>(v)] = height[static_cast<std::size_t>(v)];
    g.up.resize(static_cast<std::size_t>(n));
    g.down.resize(static_cast<std::size_t>(n));
    const auto link = [&](int a, int b) {
        g.down[static_cast<std::size_t>(a)].push_back(b);
        g.up[static_cast<std::size_t>(b)].push_back(a);
    };

    // Long edges become chains of dummy vertices, one per column crossed.
    std::vector<std::vector<int>> chain(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const auto [a, b] = edges[e];
        if (a < 0 || b < 0 || a >= n || b >= n) continue;
        const int ca = column[static_cast<std::size_t>(a)], cb = column[static_cast<std::size_t>(b)];
        if (cb <= ca) continue;
        int prev = a;
        for (int c = ca + 1; c < cb; ++c) {
            const int d = static_cast<int>(g.column.size());
            g.column.push_back(c);
            g.height.push_back(dummyHeight);
            g.up.emplace_back();
            g.down.emplace_back();
            chain[e].push_back(d);
            link(prev, d);
            prev = d;
        }
        link(prev, b);
    }
    const std::size_t total = g.column.size();
    g.index.assign(total, 0);
    for (std::size_t v = 0; v < total; ++v) g.columns[g.column[v]].push_back(static_cast<int>(v));
    g.reindex();

    // Barycenter sweeps left to right and back, each followed by transpositions; keep the best order.
    auto best = g.columns;
    int bestCrossings = g.crossings();
    for (int s = 0; s < sweeps && bestCrossings > 0; ++s) {
        const bool forward = s % 2 == 0;
        if (forward) {
            for (auto it = g.columns.begin(); it != g.columns.end(); ++it) {
                g.sortByBarycenter(it->second, g.up);
                g.reindex();
            }
        } else {
            for (auto it = g.columns.rbegin(); it != g.columns.rend(); ++it) {
                g.sortByBarycenter(it->second, g.down);
                g.reindex();
            }
        }
        g.transpose();
        const int c = g.crossings();
        if (c < bestCrossings) {
            bestCrossings = c;
            best = g.columns;
        }
    }
    g.columns = best;
    g.reindex();
    out.crossings = g.crossings();

    // Positions: start stacked, then pull every vertex towards its neighbours' mean, column by column.
    std::vector<double> y(total, 0.0);
    const auto sepOf = [&](int a, int b) {
        return (g.height[static_cast<std::size_t>(a)] + g.height[static_cast<std::size_t>(b)]) / 2 + gap;
    };
    for (auto& [c, vs] : g.columns) {
        double at = 0;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            if (i > 0) at += sepOf(vs[i - 1], vs[i]);
            y[static_cast<std::size_t>(vs[i])] = at;
        }
        for (int v : vs) y[static_cast<std::size_t>(v)] -= at / 2; // Centre each column on 0.
    }
    for (int pass = 0; pass < 16; ++pass) {
        const auto place = [&](const std::vector<int>& vs) {
            std::vector<double> target, sep;
            for (std::size_t i = 0; i < vs.size(); ++i) {
                const int v = vs[i];
                // Dummy-to-dummy links weigh more, so long edges straighten first (Sugiyama's priority).
                double sum = 0, weight = 0;
                for (const auto* side : {&g.up, &g.down})
                    for (int u : (*side)[static_cast<std::size_t>(v)]) {
                        const double w = (v >= n && u >= n) ? 4.0 : 1.0;
                        sum += w * y[static_cast<std::size_t>(u)];
                        weight += w;
                    }
                target.push_back(weight > 0 ? sum / weight : y[static_cast<std::size_t>(v)]);
                if (i + 1 < vs.size()) sep.push_back(sepOf(v, vs[i + 1]));
            }
            const std::vector<double> placed = placeColumn(target, sep);
            for (std::size_t i = 0; i < vs.size(); ++i) y[static_cast<std::size_t>(vs[i])] = placed[i];
        };
        if (pass % 2 == 0)
            for (auto it = g.columns.begin(); it != g.columns.end(); ++it) place(it->second);
        else
            for (auto it = g.columns.rbegin(); it != g.columns.rend(); ++it) place(it->second);
    }

    out.order.assign(static_cast<std::size_t>(n), 0);
    out.position.assign(static_cast<std::size_t>(n), 0.0);
    for (int v = 0; v < n; ++v) {
        out.order[static_cast<std::size_t>(v)] = g.at(v);
        out.position[static_cast<std::size_t>(v)] = y[static_cast<std::size_t>(v)];
    }
    for (std::size_t e = 0; e < edges.size(); ++e) {
        LayeredLayout::Route r;
        r.from = edges[e].first;
        r.to = edges[e].second;
        for (int d : chain[e]) r.positions.push_back(y[static_cast<std::size_t>(d)]);
        out.routes.push_back(std::move(r));
    }
    return out;
}

} // namespace origamic::ui
