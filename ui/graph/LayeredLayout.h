#pragma once
// A layered (Sugiyama) drawing of a DAG whose layers are given: each node keeps its column, long
// edges pass through dummy vertices in the columns between, the order within each column comes
// from iterated barycenter sweeps with adjacent transpositions, and positions from isotonic
// regression towards the neighbours' mean (so chains run straight while nodes never overlap).
// Plain C++: the node editor and its tests share it.

#include <utility>
#include <vector>

namespace origamic::ui {

struct LayeredLayout {
    /// An edge as drawn: from `from` to `to` through one point per column strictly between.
    struct Route {
        int from = 0, to = 0;
        std::vector<double> positions; ///< Position of the dummy vertex in column(from)+1 .. column(to)-1.
    };
    std::vector<int> column;      ///< Per node, as given.
    std::vector<int> order;       ///< Per node: index within its column, top first, dummies counted.
    std::vector<double> position; ///< Per node: centre along the column (same unit as the heights).
    std::vector<Route> routes;    ///< Per edge, in the order given.
    int crossings = 0;            ///< Edge crossings between neighbouring columns of the final order.
};

/// Lays out nodes 0..column.size()-1. Edges must go from a smaller column to a larger one (others
/// are drawn but take no part in the ordering). `height[i]` is node i's extent along its column,
/// `dummyHeight` that of an edge passing through, `gap` the least free space between neighbours.
LayeredLayout layoutLayered(const std::vector<int>& column, const std::vector<std::pair<int, int>>& edges,
                            const std::vector<double>& height, double dummyHeight, double gap, int sweeps = 24);

} // namespace origamic::ui
