#include "graph/LayerGraphModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace origamic::ui {

namespace {

constexpr int kThumbnailPx = 112;

// Per layer a picture of it in colour among the grey silhouette, framed on the layer itself (at
// least a third of the silhouette's size) so that a small layer still shows where it sits.
std::vector<QImage> thumbnails(const LayerSet& set)
{
    const LabelMap& L = set.labels;
    const int n = static_cast<int>(set.layers.size());
    struct Box {
        int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
        void add(int x, int y)
        {
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    };
    std::vector<Box> box(static_cast<std::size_t>(n) + 1); // [0] the silhouette
    for (int y = 0; y < L.height; ++y) {
        const std::int32_t* row = L.data() + L.index(0, y);
        for (int x = 0; x < L.width;) {  // by runs of one label: a run's ends are all a box needs
            const int l = row[x];
            const int e = runEnd(row, x, L.width);
            if (l > 0 && l <= n)
                for (Box* b : {&box[0], &box[static_cast<std::size_t>(l)]}) {
                    b->add(x, y);
                    b->add(e - 1, y);
                }
            x = e;
        }
    }
    std::vector<QImage> out(static_cast<std::size_t>(n));
    if (box[0].x1 < 0) return out;
    const double minSide = std::max(box[0].x1 - box[0].x0, box[0].y1 - box[0].y0) / 3.0;
    const QRgb rest = qRgb(118, 124, 134);
    for (int id = 1; id <= n; ++id) {
        const Box& b = box[static_cast<std::size_t>(id)];
        if (b.x1 < 0) continue;
        // A square frame around the layer: twice its size, never below minSide.
        const double cx = (b.x0 + b.x1) / 2.0, cy = (b.y0 + b.y1) / 2.0;
        const double side = std::max({minSide, 1.6 * (b.x1 - b.x0 + 1), 1.6 * (b.y1 - b.y0 + 1)});
        const double scale = kThumbnailPx / side;
        const QRgb mine =
            LayerGraphModel::depthColour(set.layers[static_cast<std::size_t>(id - 1)].rank, set.rankCount).rgb();
        QImage img(kThumbnailPx, kThumbnailPx, QImage::Format_ARGB32_Premultiplied);
        img.fill(Qt::transparent);
        for (int ty = 0; ty < kThumbnailPx; ++ty) {
            auto* row = reinterpret_cast<QRgb*>(img.scanLine(ty));
            const int y = static_cast<int>(std::floor(cy - side / 2 + (ty + 0.5) / scale));
            if (y < 0 || y >= L.height) continue;
            for (int tx = 0; tx < kThumbnailPx; ++tx) {
                const int x = static_cast<int>(std::floor(cx - side / 2 + (tx + 0.5) / scale));
                if (x < 0 || x >= L.width) continue;
                const int l = L.at(x, y);
                if (l == id)
                    row[tx] = mine;
                else if (l > 0)
                    row[tx] = rest;
            }
        }
        out[static_cast<std::size_t>(id - 1)] = img;
    }
    return out;
}

} // namespace

LayerGraphModel::LayerGraphModel(QObject* parent) : QObject(parent) {}

QColor LayerGraphModel::depthColour(int rank, int rankCount)
{
    const double t = rankCount > 1 ? std::clamp(double(rank) / (rankCount - 1), 0.0, 1.0) : 0.0;
    return QColor::fromHsvF(float((28 + 182 * t) / 360.0), float(0.62 - 0.12 * t), float(0.96 - 0.18 * t));
}

void LayerGraphModel::clear()
{
    nodes_.clear();
    edges_.clear();
    parents_.clear();
    children_.clear();
    rankCount_ = 0;
    kappaMm_ = 0;
    emit graphReset();
}

LayerGraphModel::Graph LayerGraphModel::graphOf(const CardResult& card)
{
    // The first layout has the graph's layers (ids and all) unless slivers were absorbed before it.
    const bool sameIds = card.initialStability.layers.size() == card.initialLayers.layers.size();
    return build(card.initialLayers, &card.stability, &card.layout.layers, &card.holds, sameIds ? &card.initialStability : nullptr);
}

void LayerGraphModel::setCard(const CardResult& card)
{
    setGraph(graphOf(card), &card.holds);
}

void LayerGraphModel::setGraph(Graph graph, const std::vector<LayerHold>* holds)
{
    nodes_ = std::move(graph.nodes);
    edges_ = std::move(graph.edges);
    parents_ = std::move(graph.parents);
    children_ = std::move(graph.children);
    rankCount_ = graph.rankCount;
    kappaMm_ = graph.kappaMm;
    // Translated here, on the GUI thread: the language may have changed since the graph was made.
    if (holds)
        for (Node& node : nodes_)
            if (node.kind == NodeKind::Layer)
                for (const LayerHold& h : *holds)
                    if (h.layer == node.cardLayer) node.holdText = holdSummary(h);
    emit graphReset();
}

QString LayerGraphModel::holdSummary(const LayerHold& hold)
{
    switch (hold.kind) {
    case HoldKind::Ground: return tr("stands on the ground");
    case HoldKind::GroundStrip: return tr("on a strip to the ground");
    case HoldKind::SupportStrip: return tr("on a support strip hiding %1 mm²").arg(hold.hiddenMm2, 0, 'f', 0);
    case HoldKind::Shelf: return tr("on layer %1's shelf").arg(hold.onLayer);
    case HoldKind::Connections: return tr("held by its connections");
    case HoldKind::Unheld: return tr("nothing holds it");
    case HoldKind::Hidden: return tr("hidden by the layers in front");
    }
    return {};
}

void LayerGraphModel::setLayers(const LayerSet& set, const StabilityReport* stability)
{
    setGraph(build(set, stability, nullptr), nullptr);
}

LayerGraphModel::Graph LayerGraphModel::build(const LayerSet& set, const StabilityReport* stability,
                                              const LayerSet* cardLayers, const std::vector<LayerHold>* holds,
                                              const StabilityReport* initial)
{
    Graph out;
    std::vector<Node>& nodes = out.nodes;
    out.rankCount = set.rankCount;
    out.kappaMm = set.kappaMm;
    const LayerGraph graph(set);
    const int n = graph.layerCount();
    const double pxArea = set.card.pxPerMm > 0 ? 1.0 / (set.card.pxPerMm * set.card.pxPerMm) : 0.0;
    std::map<int, const LayerStability*> verdict;
    if (stability)
        for (const LayerStability& s : stability->layers) verdict[s.layer] = &s;
    const std::vector<QImage> thumbs = thumbnails(set);
    // Per layer, the layers under its bottom edge and how many pixels rest on each.
    std::vector<std::map<int, int>> under(set.layers.size() + 1);
    for (int y = 0; y + 1 < set.labels.height; ++y)
        for (int x = 0; x < set.labels.width; ++x) {
            const int a = set.labels.at(x, y), b = set.labels.at(x, y + 1);
            if (a > 0 && b > 0 && a != b) ++under[static_cast<std::size_t>(a)][b];
        }

    Node groundNode;
    groundNode.id = ground();
    groundNode.kind = NodeKind::Ground;
    groundNode.rank = -1;
    groundNode.rigidity = Rigidity::Rigid;
    nodes.push_back(groundNode);
    for (const Layer& l : set.layers) {
        Node node;
        node.id = l.id;
        node.rank = l.rank;
        node.distanceMm = l.distanceMm;
        node.meanDepth = l.meanDepth;
        node.areaMm2 = l.pixelCount * pxArea;
        node.touchesGround = l.touchesGround;
        node.anchorMm = QPointF(l.anchorMm.x, l.anchorMm.y);
        node.cardLayer = cardLayers ? layerAt(*cardLayers, l.anchorMm) : l.id;
        node.thumbnail = thumbs[static_cast<std::size_t>(l.id - 1)];
        node.request = l.hold.kind;
        node.rankChosen = l.rankOverride >= 0;
        std::vector<std::pair<int, int>> rests;
        for (const auto& [b, count] : under[static_cast<std::size_t>(l.id)]) rests.push_back({count, b});
        std::sort(rests.rbegin(), rests.rend());
        for (const auto& [count, b] : rests) node.restsOn.push_back(b);
        if (const auto it = verdict.find(node.cardLayer); it != verdict.end()) {
            const LayerStability& s = *it->second;
            node.rigidity = s.rigid ? Rigidity::Rigid : Rigidity::NotRigid;
            node.paperRule = s.paperRule;
            node.paperStable = s.paperStable;
            node.reason = QString::fromStdString(s.reason);
            node.movingPatches = s.movingPatches;
        }
        if (initial)
            for (const LayerStability& s : initial->layers)
                if (s.layer == l.id) {
                    node.initialRigidity = s.rigid ? Rigidity::Rigid : Rigidity::NotRigid;
                    node.initialReason = QString::fromStdString(s.reason);
                }
        if (holds)
            for (const LayerHold& h : *holds)
                if (h.layer == node.cardLayer) {
                    node.hold = h.kind;
                    node.holdChosen = h.chosen;
                }
        nodes.push_back(std::move(node));
    }
    Node backdropNode;
    backdropNode.id = n + 1;
    backdropNode.kind = NodeKind::Backdrop;
    backdropNode.rank = out.rankCount;
    backdropNode.rigidity = Rigidity::Rigid;
    nodes.push_back(backdropNode);

    out.parents.assign(nodes.size(), {});
    out.children.assign(nodes.size(), {});
    for (const auto& [a, b] : graph.edges()) {
        out.edges.push_back({a, b, graph.sharedBorder(a, b)});
        out.children[static_cast<std::size_t>(a)].push_back(b);
        out.parents[static_cast<std::size_t>(b)].push_back(a);
    }
    return out;
}

const LayerGraphModel::Node* LayerGraphModel::node(int id) const
{
    if (id < 0 || id >= static_cast<int>(nodes_.size())) return nullptr;
    return &nodes_[static_cast<std::size_t>(id)];
}

std::vector<int> LayerGraphModel::parents(int node) const
{
    if (!this->node(node)) return {};
    return parents_[static_cast<std::size_t>(node)];
}

std::vector<int> LayerGraphModel::children(int node) const
{
    if (!this->node(node)) return {};
    return children_[static_cast<std::size_t>(node)];
}

bool LayerGraphModel::neighbours(int a, int b) const
{
    return std::any_of(edges_.begin(), edges_.end(), [&](const Edge& e) {
        return ((e.from == a && e.to == b) || (e.from == b && e.to == a)) && e.sharedBorderPx > 0;
    });
}

int LayerGraphModel::column(int node) const
{
    const Node* nd = this->node(node);
    if (!nd) return -1;
    return nd->rank + 1;
}

int LayerGraphModel::nodeOfCardLayer(int cardLayer) const
{
    return nodeOfCardLayer(nodes_, cardLayer);
}

int LayerGraphModel::nodeOfCardLayer(const std::vector<Node>& nodes, int cardLayer)
{
    int best = 0;
    double area = -1;
    for (const Node& nd : nodes)
        if (nd.kind == NodeKind::Layer && nd.cardLayer == cardLayer && nd.areaMm2 > area) {
            best = nd.id;
            area = nd.areaMm2;
        }
    return best;
}

QString LayerGraphModel::nodeName(int node) const
{
    const Node* nd = this->node(node);
    if (!nd) return tr("node %1").arg(node);
    switch (nd->kind) {
    case NodeKind::Ground: return tr("the ground");
    case NodeKind::Backdrop: return tr("the backdrop");
    case NodeKind::Layer: break;
    }
    return tr("layer %1").arg(node);
}

LayerGraphModel::EditCheck LayerGraphModel::moveToRank(int node, int rank) const
{
    EditCheck check;
    const Node* nd = this->node(node);
    if (!nd) {
        check.reason = tr("There is no node %1 in the layer graph.").arg(node);
        return check;
    }
    if (nd->kind != NodeKind::Layer) {
        check.reason = tr("%1 keeps its place: only layers move to another depth.").arg(nodeName(node));
        return check;
    }
    // The core's own range: the ranks 0..rankCount−1 of the quantized set.
    if (rank < 0 || rank >= rankCount_) {
        check.reason = tr("Rank %1 is outside 0..%2: %3 cannot go in front of the front rank or behind the "
                          "deepest one.")
                           .arg(rank)
                           .arg(rankCount_ - 1)
                           .arg(nodeName(node));
        return check;
    }
    if (rank == nd->rank) {
        check.reason = tr("%1 already stands at rank %2.").arg(nodeName(node)).arg(rank);
        return check;
    }
    for (int p : parents(node)) {
        if (!isLayer(p)) continue;
        const int pr = nodes_[static_cast<std::size_t>(p)].rank;
        // The core refuses a rank shared with a neighbour: both would be one flat sheet with a cut between.
        if (pr == rank) {
            check.reason = tr("%1 would share rank %2 with its neighbour %3: two neighbouring layers at one depth "
                              "would be one flat sheet.")
                               .arg(nodeName(node))
                               .arg(rank)
                               .arg(nodeName(p));
            return check;
        }
        if (pr > rank) {
            check.reason = tr("%1 must stay behind %2 (rank %3), the shallower neighbour that holds it: rank %4 "
                              "would invert the graph's order.")
                               .arg(nodeName(node))
                               .arg(nodeName(p))
                               .arg(pr)
                               .arg(rank);
            return check;
        }
    }
    for (int c : children(node)) {
        if (!isLayer(c)) continue;
        const int cr = nodes_[static_cast<std::size_t>(c)].rank;
        if (cr == rank) {
            check.reason = tr("%1 would share rank %2 with its neighbour %3: two neighbouring layers at one depth "
                              "would be one flat sheet.")
                               .arg(nodeName(node))
                               .arg(rank)
                               .arg(nodeName(c));
            return check;
        }
        if (cr < rank) {
            check.reason = tr("%1 must stay in front of %2 (rank %3), the deeper neighbour it holds: rank %4 "
                              "would invert the graph's order.")
                               .arg(nodeName(node))
                               .arg(nodeName(c))
                               .arg(cr)
                               .arg(rank);
            return check;
        }
    }
    check.accepted = true;
    check.edit.kind = GraphEdit::Kind::MoveToRank;
    check.edit.anchorMm = {nd->anchorMm.x(), nd->anchorMm.y()};
    check.edit.rank = rank;
    return check;
}

LayerGraphModel::EditCheck LayerGraphModel::deleteLayer(int node, bool removeFromCard) const
{
    EditCheck check;
    const Node* nd = this->node(node);
    if (!nd) {
        check.reason = tr("There is no node %1 in the layer graph.").arg(node);
        return check;
    }
    if (nd->kind == NodeKind::Ground) {
        check.reason = tr("The ground cannot be deleted: it is the lower half of the card that every layer "
                          "stands on.");
        return check;
    }
    if (nd->kind == NodeKind::Backdrop) {
        check.reason = tr("The backdrop cannot be deleted: it is the upper half of the card that holds the "
                          "layers from behind.");
        return check;
    }
    if (removeFromCard && layerCount() == 1) {
        check.reason = tr("%1 is the only layer: removing it would leave an empty card.").arg(nodeName(node));
        return check;
    }
    if (!removeFromCard) {
        bool hasNeighbour = false;
        for (int other = 1; other <= layerCount(); ++other) hasNeighbour = hasNeighbour || neighbours(node, other);
        if (!hasNeighbour) {
            check.reason = tr("%1 touches no other layer, so there is nothing to join; remove it from the card "
                              "instead.")
                               .arg(nodeName(node));
            return check;
        }
    }
    check.accepted = true;
    check.edit.kind = GraphEdit::Kind::Delete;
    check.edit.anchorMm = {nd->anchorMm.x(), nd->anchorMm.y()};
    check.edit.removeFromCard = removeFromCard;
    return check;
}

LayerGraphModel::EditCheck LayerGraphModel::mergeLayers(int a, int b) const
{
    EditCheck check;
    for (int v : {a, b})
        if (!isLayer(v)) {
            check.reason = node(v) ? tr("%1 cannot be merged: only layers merge.").arg(nodeName(v))
                                   : tr("There is no node %1 in the layer graph.").arg(v);
            return check;
        }
    if (a == b) {
        check.reason = tr("Pick two different layers to merge.");
        return check;
    }
    if (!neighbours(a, b)) {
        check.reason = tr("%1 and %2 are not neighbours: only layers that share a border can become one.")
                           .arg(nodeName(a))
                           .arg(nodeName(b));
        return check;
    }
    const Node& na = nodes_[static_cast<std::size_t>(a)];
    const Node& nb = nodes_[static_cast<std::size_t>(b)];
    check.accepted = true;
    check.edit.kind = GraphEdit::Kind::Merge;
    check.edit.anchorMm = {na.anchorMm.x(), na.anchorMm.y()};
    check.edit.otherMm = {nb.anchorMm.x(), nb.anchorMm.y()};
    return check;
}

namespace {

/// A hold choice's edit for layer node `nd`, accepted.
LayerGraphModel::EditCheck holdEdit(const LayerGraphModel::Node& nd, GraphEdit::Kind kind, Vec2 other = {})
{
    LayerGraphModel::EditCheck check;
    check.accepted = true;
    check.edit.kind = kind;
    check.edit.anchorMm = {nd.anchorMm.x(), nd.anchorMm.y()};
    check.edit.otherMm = other;
    return check;
}

} // namespace

const LayerGraphModel::Node* LayerGraphModel::layerNode(int node, EditCheck& check) const
{
    if (isLayer(node)) return &nodes_[static_cast<std::size_t>(node)];
    check.reason = tr("There is no layer %1 in the layer graph.").arg(node);
    return nullptr;
}

LayerGraphModel::EditCheck LayerGraphModel::holdOnShelf(int node, int lower) const
{
    EditCheck check;
    const Node* nd = layerNode(node, check);
    const Node* nl = nd ? layerNode(lower, check) : nullptr;
    if (!nl) return check;
    if (std::find(nd->restsOn.begin(), nd->restsOn.end(), lower) == nd->restsOn.end()) {
        check.reason = tr("%1 does not rest on %2: a layer can only stand on the shelf of a layer under its bottom edge.")
                           .arg(nodeName(node))
                           .arg(nodeName(lower));
        return check;
    }
    return holdEdit(*nd, GraphEdit::Kind::HoldShelf, {nl->anchorMm.x(), nl->anchorMm.y()});
}

LayerGraphModel::EditCheck LayerGraphModel::holdByStrip(int node) const
{
    EditCheck check;
    const Node* nd = layerNode(node, check);
    if (!nd) return check;
    if (nd->touchesGround) {
        check.reason = tr("%1 already stands on the ground: it needs no strip.").arg(nodeName(node));
        return check;
    }
    return holdEdit(*nd, GraphEdit::Kind::HoldStrip, {nd->anchorMm.x(), 0});
}

LayerGraphModel::EditCheck LayerGraphModel::holdAuto(int node) const
{
    EditCheck check;
    const Node* nd = layerNode(node, check);
    if (!nd) return check;
    if (nd->request == HoldRequest::Kind::None && !nd->rankChosen) {
        check.reason = tr("The program already chooses what holds %1.").arg(nodeName(node));
        return check;
    }
    return holdEdit(*nd, GraphEdit::Kind::HoldAuto);
}

} // namespace origamic::ui
