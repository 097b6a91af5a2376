// Per-layer stability: the thesis' three rules on the layer graph of the sheet's folds, and the
// side-view linkage that decides (GEOMETRY.md, "Stability is rigidity").
#include "stability/Stability.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <string>

namespace origamic {

namespace {

constexpr int kBackdrop = 0;
constexpr int kGround = 1;
constexpr double kModeTolerance = 1e-7;  // same threshold as "moving" on unit-norm modes

/// Rank of a block of mode components (entries are O(1) or rounding noise). Jacobi, not BDCSVD:
/// Eigen 3.4's divide and conquer once took the studio's worker down here (SIGSEGV inside
/// computeSVDofM, ui.MainWindow under CI), and these blocks are only a few modes wide.
int modeRank(const Eigen::MatrixXd& m)
{
    if (m.size() == 0) return 0;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    const Eigen::VectorXd& s = svd.singularValues();
    int r = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i)
        if (s(i) > kModeTolerance) ++r;
    return r;
}

/// Mode components of `patches` (rows) over all modes (columns), dθ in length units so that
/// every row has the scale of the unit-norm modes; `turnOnly` keeps the dθ rows alone.
Eigen::MatrixXd restrictedModes(const LinkageResult& linkage, const std::vector<int>& patches, bool turnOnly)
{
    const int per = turnOnly ? 1 : 3;
    Eigen::MatrixXd m(static_cast<Eigen::Index>(per * patches.size()), static_cast<Eigen::Index>(linkage.modes.size()));
    for (std::size_t k = 0; k < linkage.modes.size(); ++k)
        for (std::size_t i = 0; i < patches.size(); ++i) {
            const std::array<double, 3>& v = linkage.modes[k][static_cast<std::size_t>(patches[i])];
            const auto r = static_cast<Eigen::Index>(per * i);
            const auto c = static_cast<Eigen::Index>(k);
            if (turnOnly) {
                m(r, c) = v[2] * linkage.lengthScaleMm;
            } else {
                m(r, c) = v[0];
                m(r + 1, c) = v[1];
                m(r + 2, c) = v[2] * linkage.lengthScaleMm;
            }
        }
    return m;
}

std::string joinIds(const std::vector<int>& ids)
{
    std::string s;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0) s += i + 1 == ids.size() ? " and " : ", ";
        s += std::to_string(ids[i]);
    }
    return s;
}

std::string layerList(const std::vector<int>& ids)
{
    return (ids.size() == 1 ? "layer " : "layers ") + joinIds(ids);
}

std::string ruleName(PaperRule r) { return "rule " + std::to_string(static_cast<int>(r)); }

/// What the rules see of one layer: its patches and what their folds reach.
struct LayerLinks {
    std::vector<int> patches;
    std::vector<int> connectors;  // horizontal patches (not the ground) folding with one of its patches
    bool onGround = false;
    bool toBackdrop = false;
    std::vector<int> neighbours;  // other layers sharing a connector, ascending
};

} // namespace

std::vector<Hinge> hingesOf(const SheetLayout& layout)
{
    std::vector<Hinge> hinges;
    hinges.reserve(layout.folds.size());
    const auto count = static_cast<int>(layout.patches.size());
    for (const Fold& f : layout.folds) {
        if (f.verticalPatch < 0 || f.verticalPatch >= count || f.horizontalPatch < 0 || f.horizontalPatch >= count)
            continue;  // a fold naming a patch the layout no longer has pins nothing
        hinges.push_back({f.verticalPatch, f.horizontalPatch,
                          layout.patches[static_cast<std::size_t>(f.verticalPatch)].distanceMm,
                          layout.patches[static_cast<std::size_t>(f.horizontalPatch)].heightMm});
    }
    return distinctHinges(hinges);
}

StabilityReport assessStability(const SheetLayout& layout)
{
    StabilityReport report;
    const auto n = layout.patches.size();
    const std::vector<Hinge> hinges = hingesOf(layout);
    std::vector<int> fixed;
    for (int p : {kBackdrop, kGround})
        if (static_cast<std::size_t>(p) < n) fixed.push_back(p);
    report.linkage = analyseLinkage(static_cast<int>(n), fixed, hinges);
    const LinkageResult& linkage = report.linkage;

    std::vector<std::set<int>> adjacent(n);
    for (const Hinge& h : hinges) {
        // The central fold joins the two held patches: no chain runs through it.
        const bool bothHeld = (h.a == kBackdrop || h.a == kGround) && (h.b == kBackdrop || h.b == kGround);
        if (h.a == h.b || bothHeld) continue;
        adjacent[static_cast<std::size_t>(h.a)].insert(h.b);
        adjacent[static_cast<std::size_t>(h.b)].insert(h.a);
    }
    std::vector<char> moves(n, 0);
    for (int p : linkage.moving) moves[static_cast<std::size_t>(p)] = 1;

    // Layer ids in ascending order, and the layer graph the rules read from the folds.
    std::vector<int> ids;
    for (const Layer& l : layout.layers.layers) ids.push_back(l.id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::map<int, LayerLinks> links;
    for (int id : ids) links[id];
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer && links.count(p.layer)) links[p.layer].patches.push_back(p.id);
    std::vector<int> layerOfPatch(n, 0);
    for (const Patch& p : layout.patches)
        if (p.kind == PatchKind::Layer) layerOfPatch[static_cast<std::size_t>(p.id)] = p.layer;
    for (auto& [id, l] : links) {
        std::set<int> connectors, neighbours;
        for (int p : l.patches)
            for (int q : adjacent[static_cast<std::size_t>(p)]) {
                if (q == kGround) l.onGround = true;
                else if (q != kBackdrop) connectors.insert(q);
            }
        for (int c : connectors)
            for (int q : adjacent[static_cast<std::size_t>(c)]) {
                if (q == kBackdrop) l.toBackdrop = true;
                const int other = layerOfPatch[static_cast<std::size_t>(q)];
                if (other > 0 && other != id && links.count(other)) neighbours.insert(other);
            }
        l.connectors.assign(connectors.begin(), connectors.end());
        l.neighbours.assign(neighbours.begin(), neighbours.end());
    }

    // The rules breadth-first, as the thesis traverses the graph: each round sees the layers made
    // stable by the rounds before it, so a rule's supporters are always earlier layers.
    std::map<int, PaperRule> rule;
    std::map<int, int> round;
    for (const auto& [id, l] : links)
        if (l.onGround && l.toBackdrop) {
            rule[id] = PaperRule::GroundAndBackdrop;
            round[id] = 0;
        }
    for (int r = 1;; ++r) {
        std::map<int, PaperRule> found;
        for (const auto& [id, l] : links) {
            if (rule.count(id)) continue;
            const auto stable = static_cast<int>(std::count_if(l.neighbours.begin(), l.neighbours.end(),
                                                               [&](int x) { return rule.count(x) > 0; }));
            if ((l.onGround || l.toBackdrop) && stable >= 1) found[id] = PaperRule::GroundOrBackdropAndStable;
            else if (stable >= 2) found[id] = PaperRule::TwoStableLayers;
        }
        if (found.empty()) break;
        for (const auto& [id, fr] : found) {
            rule[id] = fr;
            round[id] = r;
        }
    }

    // Moving patches joined by hinges: the chain whose freedom a layer shares.
    auto chainOf = [&](const std::vector<int>& seeds) {
        std::set<int> seen(seeds.begin(), seeds.end());
        std::queue<int> q;
        for (int s : seeds) q.push(s);
        while (!q.empty()) {
            const int p = q.front();
            q.pop();
            for (int x : adjacent[static_cast<std::size_t>(p)])
                if (moves[static_cast<std::size_t>(x)] && seen.insert(x).second) q.push(x);
        }
        return std::vector<int>(seen.begin(), seen.end());
    };
    auto label = [&](int p) -> std::string {
        if (p == kBackdrop) return "backdrop";
        if (p == kGround) return "ground";
        const Patch& pt = layout.patches[static_cast<std::size_t>(p)];
        switch (pt.kind) {
        case PatchKind::Layer: return "layer " + std::to_string(pt.layer);
        case PatchKind::Connection: return "connection";
        case PatchKind::Ground: return "loose ground piece";
        case PatchKind::Backdrop: return "loose backdrop piece";
        }
        return "patch";
    };
    // Shortest hinge paths from `from` through moving patches to each still patch it reaches.
    auto pathsToStill = [&](int from) {
        std::map<int, int> prev{{from, -1}};
        std::vector<int> ends;
        std::queue<int> q;
        q.push(from);
        while (!q.empty()) {
            const int p = q.front();
            q.pop();
            for (int x : adjacent[static_cast<std::size_t>(p)]) {
                if (prev.count(x)) continue;
                prev[x] = p;
                if (moves[static_cast<std::size_t>(x)]) q.push(x);
                else ends.push_back(x);  // in order of distance
            }
        }
        std::vector<std::vector<int>> out;
        for (int e : ends) {
            std::vector<int> path;
            for (int p = e; p != -1; p = prev[p]) path.push_back(p);
            std::reverse(path.begin(), path.end());
            out.push_back(path);
        }
        return out;
    };
    // The chain through `p` between the two nearest still patches on different sides, ground first.
    auto chainThrough = [&](int p) {
        const std::vector<std::vector<int>> paths = pathsToStill(p);
        std::vector<int> chain;
        if (paths.empty()) return chain;
        const std::vector<int>* first = &paths[0];
        for (const auto& path : paths)
            if (path.back() == kGround) { first = &path; break; }
        const std::vector<int>* second = nullptr;
        for (const auto& path : paths)
            if (&path != first && path.back() != first->back() && (path.size() < 2 || first->size() < 2 || path[1] != (*first)[1])) {
                second = &path;
                break;
            }
        chain.assign(first->rbegin(), first->rend());
        if (second) chain.insert(chain.end(), second->begin() + 1, second->end());
        if (chain.back() == kGround || (chain.front() == kBackdrop && chain.back() != kBackdrop))
            std::reverse(chain.begin(), chain.end());
        return chain;
    };
    auto describe = [&](const std::vector<int>& nodes) {
        std::string s;
        for (std::size_t i = 0; i < nodes.size(); ++i) s += (i ? " → " : "") + label(nodes[i]);
        return s;
    };

    // Every connection of the layer ends, beyond the layer itself, on patches that do not move: the
    // GEOMETRY.md slide (connections to the backdrop or rigid layers stay parallel).
    auto heldOnlyByStill = [&](const LayerLinks& l) {
        const std::set<int> own(l.patches.begin(), l.patches.end());
        return std::all_of(l.connectors.begin(), l.connectors.end(), [&](int c) {
            const std::set<int>& ends = adjacent[static_cast<std::size_t>(c)];
            return std::all_of(ends.begin(), ends.end(),
                               [&](int q) { return own.count(q) > 0 || !moves[static_cast<std::size_t>(q)]; });
        });
    };

    bool allPaperStable = true;
    for (const auto& [id, l] : links) {
        LayerStability ls;
        ls.layer = id;
        ls.paperRule = rule.count(id) ? rule[id] : PaperRule::None;
        ls.paperStable = ls.paperRule != PaperRule::None;

        std::vector<int> movingOwn;
        for (int p : l.patches)
            if (moves[static_cast<std::size_t>(p)]) movingOwn.push_back(p);
        std::set<int> movingAll(movingOwn.begin(), movingOwn.end());
        for (int c : l.connectors)
            if (moves[static_cast<std::size_t>(c)]) movingAll.insert(c);
        ls.movingPatches.assign(movingAll.begin(), movingAll.end());
        ls.rigid = movingOwn.empty();

        if (l.patches.empty()) {
            // Nothing of it reached the sheet: nothing can move, but there is nothing for the rules to hold either.
            ls.reason = "rigid, though no thesis rule applies: the layer has no patch on the sheet (front layers took its area)";
            report.layers.push_back(ls);
            continue;
        }
        allPaperStable = allPaperStable && ls.paperStable;

        std::vector<int> supporters;  // stable neighbours from earlier rounds
        for (int x : l.neighbours)
            if (round.count(x) && round.count(id) && round[x] < round[id]) supporters.push_back(x);
        std::string held;  // what the rules see, for the sentences below
        {
            std::vector<std::string> parts;
            if (l.onGround) parts.push_back("stands on the ground");
            if (l.toBackdrop) parts.push_back("a connection reaches the backdrop");
            if (!l.neighbours.empty()) parts.push_back("connected to " + layerList(l.neighbours));
            for (std::size_t i = 0; i < parts.size(); ++i) held += (i ? "; " : "") + parts[i];
            if (held.empty()) held = "no connection at all";
        }

        if (ls.rigid) {
            switch (ls.paperRule) {
            case PaperRule::GroundAndBackdrop:
                ls.reason = "rigid: stands on the ground and its connection reaches the backdrop";
                break;
            case PaperRule::GroundOrBackdropAndStable:
                ls.reason = std::string("rigid: ") + (l.onGround ? "stands on the ground" : "its connection reaches the backdrop")
                    + " and it is connected to stable " + layerList(supporters);
                break;
            case PaperRule::TwoStableLayers:
                ls.reason = "rigid: connected to stable " + layerList(supporters);
                break;
            case PaperRule::None:
                ls.reason = "rigid: the linkage holds it (" + held + "), though none of the thesis' rules calls it stable";
                break;
            }
            report.layers.push_back(ls);
            continue;
        }

        // Why it moves, most telling first: a piece with no fold, a slide, else the chain's freedom.
        std::string why;
        std::vector<int> loose;
        for (int p : l.patches)
            if (adjacent[static_cast<std::size_t>(p)].empty()) loose.push_back(p);
        std::vector<int> hingedMoving;
        for (int p : movingOwn)
            if (!adjacent[static_cast<std::size_t>(p)].empty()) hingedMoving.push_back(p);
        if (!loose.empty()) {
            why = loose.size() == l.patches.size()
                ? "falls out: no fold holds it"
                : "falls out: " + std::to_string(loose.size()) + " of its " + std::to_string(l.patches.size())
                    + " pieces " + (loose.size() == 1 ? "has" : "have") + " no fold holding it";
        } else if (heldOnlyByStill(l) && modeRank(restrictedModes(linkage, hingedMoving, false))
                                             > modeRank(restrictedModes(linkage, hingedMoving, true))) {
            // Some motion moves it without turning it: the connections stay parallel and it translates.
            why = l.onGround ? "slides: it can move without turning"
                             : "slides up and down: held only by connections to vertical patches (" + held + ")";
        } else {
            const std::vector<int> chain = chainOf(hingedMoving);
            const int dof = modeRank(restrictedModes(linkage, chain, false));
            const std::string dofText = std::to_string(dof) + (dof == 1 ? " degree" : " degrees") + " of freedom";
            const std::vector<int> through = chainThrough(hingedMoving.front());
            const bool twoEnds = through.size() >= 2 && !moves[static_cast<std::size_t>(through.front())]
                && !moves[static_cast<std::size_t>(through.back())] && through.front() != through.back();
            if (through.empty())
                why = "not rigid: " + dofText + "; nothing ties it to the ground, the backdrop or a rigid layer";
            else if (twoEnds)
                why = "not rigid: " + dofText + " in the chain " + describe(through);
            else {
                const std::vector<int> hang = pathsToStill(hingedMoving.front()).front();
                why = "not rigid: " + dofText + ", hanging only from the " + label(hang.back()) + " (" + describe(hang) + ")";
            }
        }
        if (ls.paperStable)
            ls.reason = "the thesis' " + ruleName(ls.paperRule) + " calls it stable, but it "
                + (why.rfind("not rigid", 0) == 0 ? "is " + why : why);
        else
            ls.reason = why;
        report.layers.push_back(ls);
    }
    report.paperStable = allPaperStable;
    report.rigid = linkage.rigid();
    return report;
}

} // namespace origamic
