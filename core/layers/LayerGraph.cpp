// The layer DAG of thesis §4.2.2 / paper §3.2 on Boost.Graph: ground → layers → backdrop.

#include "layers/Layers.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/topological_sort.hpp>

#include <algorithm>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace origamic {

namespace {

// Bidirectional so parents() can read in-edges without a second graph.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS>;

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

} // namespace

struct LayerGraph::Impl {
    int n = 0;
    Graph graph;
    std::map<std::pair<int, int>, int> border;  // Shared border in pixels over vertex pairs (min, max).
    std::vector<double> distance, meanDepth;    // Per layer id (index 0 unused).
    bool byDistance = false;

    bool shallower(int a, int b) const
    {
        const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
        if (byDistance && distance[ua] != distance[ub]) return distance[ua] > distance[ub];
        if (meanDepth[ua] != meanDepth[ub]) return meanDepth[ua] < meanDepth[ub];
        return a < b;  // Equal keys: the id decides, so the order is strict and the graph acyclic.
    }
};

LayerGraph::LayerGraph(const LayerSet& set, Order order) : impl_(std::make_unique<Impl>())
{
    Impl& g = *impl_;
    g.n = static_cast<int>(set.layers.size());
    g.byDistance = order == Order::Distance || (order == Order::Auto && set.rankCount > 0);
    g.distance.assign(static_cast<std::size_t>(g.n) + 1, 0.0);
    g.meanDepth.assign(static_cast<std::size_t>(g.n) + 1, 0.0);
    for (const Layer& l : set.layers) {
        if (l.id < 1 || l.id > g.n) throw std::logic_error("LayerGraph: layer ids must be 1..N");
        g.distance[static_cast<std::size_t>(l.id)] = l.distanceMm;
        g.meanDepth[static_cast<std::size_t>(l.id)] = l.meanDepth;
    }
    g.graph = Graph(static_cast<std::size_t>(g.n) + 2);
    const int backdropV = g.n + 1;

    // Label 0 is visible backdrop; map it to the backdrop vertex so one table holds every border.
    const LabelMap& L = set.labels;
    const auto vertexOf = [&](std::int32_t label) {
        if (label < 0 || label > g.n) throw std::logic_error("LayerGraph: label outside 0..N in the layer map");
        return label == 0 ? backdropV : static_cast<int>(label);
    };
    std::vector<int> groundPx(static_cast<std::size_t>(g.n) + 1, 0);
    // Borders are counted by runs of one label into a dense table, then moved into the map (a map
    // lookup per border pixel cost more than the scan); a huge layer count uses the map directly.
    const std::size_t nv = static_cast<std::size_t>(g.n) + 2;
    const bool dense = nv <= 1024;
    std::vector<int> table(dense ? nv * nv : 0, 0);
    const auto count = [&](int a, int b) {
        if (dense) ++table[static_cast<std::size_t>(std::min(a, b)) * nv + static_cast<std::size_t>(std::max(a, b))];
        else ++g.border[key(a, b)];
    };
    for (int y = 0; y < L.height; ++y) {
        const std::int32_t* row = L.data() + L.index(0, y);
        const std::int32_t* below = y + 1 < L.height ? row + L.width : nullptr;
        for (int x = 0; x < L.width;) {  // by runs of one label: one border to the right per run
            const std::int32_t l = row[x];
            const int e = runEnd(row, x, L.width);
            const int a = vertexOf(l);
            if (e < L.width) count(a, vertexOf(row[e]));
            if (below == nullptr) {
                if (a != backdropV) groundPx[static_cast<std::size_t>(a)] += e - x;  // Last row stands on y = 0.
            } else if (below[x] != l || runEnd(below, x, e) < e) {  // a run over the same label borders nothing below
                for (int i = x; i < e; ++i)
                    if (below[i] != l) count(a, vertexOf(below[i]));
            }
            x = e;
        }
    }
    if (dense)
        for (std::size_t a = 0; a < nv; ++a)
            for (std::size_t b = a + 1; b < nv; ++b)
                if (const int len = table[a * nv + b]; len > 0) g.border[key(static_cast<int>(a), static_cast<int>(b))] = len;

    for (int a = 1; a <= g.n; ++a)
        if (groundPx[static_cast<std::size_t>(a)] > 0) {
            g.border[key(Ground, a)] = groundPx[static_cast<std::size_t>(a)];
            boost::add_edge(static_cast<std::size_t>(Ground), static_cast<std::size_t>(a), g.graph);
        }
    std::vector<bool> hasDeeper(static_cast<std::size_t>(g.n) + 1, false);
    std::vector<bool> seesBackdrop(static_cast<std::size_t>(g.n) + 1, false);
    for (const auto& [pair, length] : g.border) {
        const auto [a, b] = pair;
        if (a == Ground) continue;
        if (b == backdropV) {
            seesBackdrop[static_cast<std::size_t>(a)] = true;
            continue;
        }
        // Definition 2: the edge points from the shallower neighbour to the deeper one.
        const int from = g.shallower(a, b) ? a : b, to = from == a ? b : a;
        boost::add_edge(static_cast<std::size_t>(from), static_cast<std::size_t>(to), g.graph);
        hasDeeper[static_cast<std::size_t>(from)] = true;
    }
    // The backdrop is deeper than every layer: it holds those that show it or have nothing deeper.
    for (int a = 1; a <= g.n; ++a)
        if (seesBackdrop[static_cast<std::size_t>(a)] || !hasDeeper[static_cast<std::size_t>(a)])
            boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(backdropV), g.graph);
}

LayerGraph::~LayerGraph() = default;

int LayerGraph::backdrop() const { return impl_->n + 1; }
int LayerGraph::layerCount() const { return impl_->n; }

std::vector<std::pair<int, int>> LayerGraph::edges() const
{
    std::vector<std::pair<int, int>> out;
    for (auto [it, end] = boost::edges(impl_->graph); it != end; ++it)
        out.emplace_back(static_cast<int>(boost::source(*it, impl_->graph)),
                         static_cast<int>(boost::target(*it, impl_->graph)));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<int> LayerGraph::parents(int vertex) const
{
    std::vector<int> out;
    if (vertex < 0 || vertex > backdrop()) return out;
    for (auto [it, end] = boost::in_edges(static_cast<std::size_t>(vertex), impl_->graph); it != end; ++it)
        out.push_back(static_cast<int>(boost::source(*it, impl_->graph)));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<int> LayerGraph::children(int vertex) const
{
    std::vector<int> out;
    if (vertex < 0 || vertex > backdrop()) return out;
    for (auto [it, end] = boost::out_edges(static_cast<std::size_t>(vertex), impl_->graph); it != end; ++it)
        out.push_back(static_cast<int>(boost::target(*it, impl_->graph)));
    std::sort(out.begin(), out.end());
    return out;
}

int LayerGraph::sharedBorder(int a, int b) const
{
    const auto it = impl_->border.find(key(a, b));
    return it == impl_->border.end() ? 0 : it->second;
}

bool LayerGraph::shallower(int a, int b) const
{
    if (a < 1 || b < 1 || a > impl_->n || b > impl_->n) throw std::out_of_range("LayerGraph::shallower: not a layer id");
    return impl_->shallower(a, b);
}

std::vector<int> LayerGraph::sortTopologically(int vertexCount, const std::vector<std::pair<int, int>>& edgeList)
{
    Graph g(static_cast<std::size_t>(std::max(vertexCount, 0)));
    for (const auto& [a, b] : edgeList) {
        if (a < 0 || b < 0 || a >= vertexCount || b >= vertexCount)
            throw std::out_of_range("sortTopologically: edge names a vertex outside the graph");
        boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g);
    }
    std::vector<std::size_t> reversed;
    try {
        boost::topological_sort(g, std::back_inserter(reversed));
    } catch (const boost::not_a_dag&) {
        // Boost only says "not a DAG"; strong components name the vertices that form the cycles.
        std::vector<int> component(boost::num_vertices(g));
        const auto idMap = boost::get(boost::vertex_index, g);
        boost::strong_components(g, boost::make_iterator_property_map(component.begin(), idMap));
        std::map<int, std::vector<int>> members;
        for (std::size_t v = 0; v < component.size(); ++v) members[component[v]].push_back(static_cast<int>(v));
        std::vector<int> onCycle;
        for (const auto& [c, vs] : members)
            if (vs.size() > 1) onCycle.insert(onCycle.end(), vs.begin(), vs.end());
        for (const auto& [a, b] : edgeList)
            if (a == b) onCycle.push_back(a);  // A self-loop is a cycle of one vertex.
        std::sort(onCycle.begin(), onCycle.end());
        onCycle.erase(std::unique(onCycle.begin(), onCycle.end()), onCycle.end());
        std::ostringstream msg;
        msg << "layer graph is not acyclic: a cycle runs through vertices";
        for (int v : onCycle) msg << ' ' << v;
        throw std::logic_error(msg.str());
    }
    // Boost emits vertices in reverse topological order.
    return std::vector<int>(reversed.rbegin(), reversed.rend());
}

std::vector<int> LayerGraph::topologicalOrder() const
{
    std::vector<int> order = sortTopologically(backdrop() + 1, edges());
    // Islands unreachable from the ground may come out before it; the ground has no parents,
    // so moving it to the front keeps the order valid and makes it start "from the ground".
    const auto g = std::find(order.begin(), order.end(), Ground);
    std::rotate(order.begin(), g, std::next(g));
    return order;
}

std::vector<int> LayerGraph::longestPathIndex() const
{
    // Paper eq. 4's k: layers on the longest path from the ground. A vertex's count is its deepest
    // parent's plus one if it is a layer; an island without parents counts from itself (1).
    std::vector<int> index(static_cast<std::size_t>(backdrop()) + 1, 0);
    for (int v : topologicalOrder()) {
        int best = 0;
        for (int p : parents(v)) best = std::max(best, index[static_cast<std::size_t>(p)]);
        const bool isLayer = v != Ground && v != backdrop();
        index[static_cast<std::size_t>(v)] = best + (isLayer ? 1 : 0);
    }
    return index;
}

} // namespace origamic
