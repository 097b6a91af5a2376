#include "suggest/Suggest.h"

#include "common/Error.h"
#include "common/Stopwatch.h"
#include "output/CardOutline.h"
#include "pipeline/Stages.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <thread>

namespace origamic {

const char* const scoreFormula =
    "score = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m; L layers of at least 1 % of the card, "
    "D their distinct distances, rho depth agreement, IoU silhouette IoU, w narrowest connection, C cut length; "
    "cards that are not rigid are left out";

namespace {

constexpr double kPi = 3.14159265358979323846;

double halton(int index, int base)
{
    double f = 1, r = 0;
    for (int i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

/// Two decimals: the printed parameters, given back to `generate`, are then exactly the searched ones.
double round2(double v) { return std::round(v * 100) / 100; }

double cubicLength(const CubicSegment& s)
{
    const auto at = [&](double t) {
        const double u = 1 - t;
        return SheetPoint{u * u * u * s.p0.x + 3 * u * u * t * s.c0.x + 3 * u * t * t * s.c1.x + t * t * t * s.p1.x,
                          u * u * u * s.p0.v + 3 * u * u * t * s.c0.v + 3 * u * t * t * s.c1.v + t * t * t * s.p1.v};
    };
    double length = 0;
    SheetPoint last = s.p0;
    for (int i = 1; i <= 8; ++i) {
        const SheetPoint p = at(i / 8.0);
        length += std::hypot(p.x - last.x, p.v - last.v);
        last = p;
    }
    return length;
}

/// Runs task(i) for i in [0, count) on `threads` jthreads pulling from one counter; the first
/// exception stops the rest and is rethrown here, so a bad candidate cannot terminate the program.
void runParallel(int count, int threads, const std::stop_token& stop, const std::function<void(int)>& task)
{
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    const auto work = [&] {
        for (int i = next++; i < count && !stop.stop_requested(); i = next++) {
            try {
                task(i);
            } catch (...) {
                std::lock_guard lock(failureMutex);
                if (!failure) failure = std::current_exception();
                next = count;
            }
        }
    };
    {
        std::vector<std::jthread> workers;
        for (int t = 1; t < std::min(threads, count); ++t) workers.emplace_back(work);
        work();
    }  // the jthreads join here
    if (failure) std::rethrow_exception(failure);
}

Scene turned(const Scene& scene, double turnDeg)
{
    Scene s = scene;
    if (!s.models.empty()) s.models.front().placement.rotationDeg.y += turnDeg;
    return s;
}

/// A card at `card`'s resolution for one candidate, from its turn's projection.
CardResult runCandidate(const ProjectionMaps& projection, PipelineParams params, const std::stop_token& stop)
{
    params.cancelled = [stop] { return stop.stop_requested(); };
    CardResult result;
    result.projection = projection;
    runShapeAndLayoutStages(params, result);
    return result;
}

/// Indices of `order` (best first) taken greedily while at least minDistance from every one taken.
std::vector<int> diverse(const std::vector<int>& order, const std::vector<SuggestionCandidate>& candidates,
                         double minDistance, std::size_t wanted)
{
    std::vector<int> taken;
    for (int i : order) {
        if (taken.size() >= wanted) break;
        const bool far = std::all_of(taken.begin(), taken.end(), [&](int j) {
            return candidateDistance(candidates[static_cast<std::size_t>(i)], candidates[static_cast<std::size_t>(j)])
                >= minDistance;
        });
        if (far) taken.push_back(i);
    }
    return taken;
}

/// Candidates with a finite score, best first (ties: the earlier candidate).
std::vector<int> ranked(const std::vector<SuggestionScore>& scores)
{
    std::vector<int> order;
    for (std::size_t i = 0; i < scores.size(); ++i)
        if (std::isfinite(scores[i].total)) order.push_back(static_cast<int>(i));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return scores[static_cast<std::size_t>(a)].total > scores[static_cast<std::size_t>(b)].total;
    });
    return order;
}

/// Monotone progress: the count and the callback under one lock.
class Progress {
public:
    Progress(const std::function<void(int, int)>& callback, int total) : callback_(callback), total_(total) {}
    void step(int n = 1)
    {
        std::lock_guard lock(mutex_);
        done_ = std::min(total_, done_ + n);
        if (callback_) callback_(done_, total_);
    }
    void finish() { step(total_ - done_); }

private:
    const std::function<void(int, int)>& callback_;
    std::mutex mutex_;
    int total_ = 0, done_ = 0;
};

} // namespace

SuggestionScore scoreCard(const CardResult& card)
{
    SuggestionScore s;
    s.total = -std::numeric_limits<double>::infinity();
    long long areaAtFirst = 0;
    for (const Layer& l : card.initialLayers.layers) areaAtFirst += l.pixelCount;
    for (const Layer& l : card.initialLayers.layers)
        if (l.pixelCount >= 0.01 * static_cast<double>(areaAtFirst)) ++s.layersAtFirst;
    if (!card.rigid() || card.cancelled) return s;
    const auto& layers = card.layout.layers.layers;
    long long area = 0;
    for (const Layer& l : layers) area += l.pixelCount;
    std::set<long long> distances;
    for (const Layer& l : layers) {
        const bool hidden = std::any_of(card.holds.begin(), card.holds.end(),
                                        [&](const LayerHold& h) { return h.layer == l.id && h.kind == HoldKind::Hidden; });
        if (hidden || l.pixelCount < 0.01 * static_cast<double>(area)) continue;
        ++s.layers;
        distances.insert(std::llround(l.distanceMm * 100));
    }
    s.distances = static_cast<int>(distances.size());
    s.agreement = card.depthAgreement;
    s.iou = card.silhouetteIoU;
    s.narrowestMm = 0;
    for (std::size_t i = 0; i < card.layout.connections.size(); ++i) {
        const double w = card.layout.connections[i].widthMm;
        s.narrowestMm = i == 0 ? w : std::min(s.narrowestMm, w);
    }
    // The studio's worker has fitted the curves already; fitting them again would hold the GUI thread.
    const std::shared_ptr<const CardOutline> outline =
        card.outline ? card.outline : std::make_shared<const CardOutline>(outlineOf(card.layout));
    for (const CutPath& cut : outline->cuts)
        for (const CubicSegment& seg : cut.segments) s.cutMm += cubicLength(seg);
    s.total = s.layers + 0.5 * s.distances + 2 * s.agreement + 2 * s.iou + 0.5 * std::min(s.narrowestMm, 3.0) / 3.0
            - 0.25 * s.cutMm / 1000;
    return s;
}

LayerGain layerGainOf(const SuggestionSet& set, int gain)
{
    LayerGain g;
    g.gain = gain;
    if (set.coarse.empty()) return g;
    g.own = set.coarse.front().layers;
    for (const SuggestionScore& s : set.coarse) {
        g.best = std::max(g.best, s.layers);
        g.mostAtFirst = std::max(g.mostAtFirst, s.layersAtFirst);
        if (s.layersAtFirst >= g.own + gain) ++g.enoughAtFirst;
    }
    return g;
}

double candidateDistance(const SuggestionCandidate& a, const SuggestionCandidate& b)
{
    const double la = length(a.light), lb = length(b.light);
    const double cosine = la > 0 && lb > 0 ? dot(a.light, b.light) / (la * lb) : 1;
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / kPi;
    return angle + std::abs(a.turnDeg - b.turnDeg) + 50 * std::abs(a.k - b.k) + (a.mode != b.mode ? 10 : 0)
         + 2 * std::abs(a.kappaMm - b.kappaMm);
}

void SuggestionSearch::validate() const
{
    if (candidates < 1 || candidates > 10000) throw ParameterError("--candidates", "must be 1..10000");
    if (fullResolution < 1 || fullResolution > candidates) throw ParameterError("--full", "must be 1..candidates");
    if (count < 1 || count > fullResolution) throw ParameterError("-n", "must be 1..the full-resolution survivors");
    if (!(coarseScale > 0 && coarseScale <= 1)) throw ParameterError("--coarse", "must be in (0, 1]");
    if (!(minDistance >= 0)) throw ParameterError("--min-distance", "must not be negative");
    if (!(maxTurnDeg >= 0 && maxTurnDeg <= 30)) throw ParameterError("--max-turn", "must be 0..30 degrees");
    if (threads < 0 || threads > 1024) throw ParameterError("--threads", "must be 0..1024");
    for (const SuggestionCandidate& c : explicitCandidates)
        if (!(c.light.z > 0)) throw ParameterError("--light", "a suggestion's light must face the viewer (z > 0)");
}

std::vector<SuggestionCandidate> suggestionCandidates(const PipelineParams& params, const SuggestionSearch& search)
{
    if (!search.explicitCandidates.empty()) return search.explicitCandidates;
    std::vector<SuggestionCandidate> out;
    // The caller's own band when fixed; with the automatic search, the thesis' segments.
    const double band = params.shape.searchDepthBands ? 0 : params.shape.depthBandMm;
    out.push_back({params.shape.light, params.shape.k, 0, params.layers.mode, params.layers.kappaMm, band});
    const double ks[] = {0.3, 0.4, 0.5, 0.6, 0.7};
    const double kappas[] = {4, 6, 8};
    const DepthMode modes[] = {DepthMode::Rank, DepthMode::LongestPath, DepthMode::Measured};
    const double t = std::round(search.maxTurnDeg);
    const double turns[] = {-t, -std::round(t / 2), 0, std::round(t / 2), t};
    // Elevations from 20° to 80° off the viewing axis: nearer the axis every face is lit alike.
    const double cosLow = std::cos(80 * kPi / 180), cosHigh = std::cos(20 * kPi / 180);
    for (int i = 1; out.size() < static_cast<std::size_t>(search.candidates); ++i) {
        const double phi = 2 * kPi * halton(i, 2);
        const double cz = cosLow + halton(i, 3) * (cosHigh - cosLow);
        const double sz = std::sqrt(1 - cz * cz);
        SuggestionCandidate c;
        c.light = {round2(sz * std::cos(phi)), round2(sz * std::sin(phi)), round2(cz)};
        c.k = ks[static_cast<int>(halton(i, 5) * 5)];
        c.turnDeg = turns[static_cast<int>(halton(i, 7) * 5)];
        c.kappaMm = kappas[static_cast<int>(halton(i, 11) * 3)];
        c.mode = modes[static_cast<int>(halton(i, 13) * 3)];
        c.depthBandMm = band;
        out.push_back(c);
    }
    return out;
}

PipelineParams paramsOf(const PipelineParams& params, const SuggestionCandidate& candidate)
{
    PipelineParams p = params;
    p.cancelled = nullptr;
    p.shape.light = candidate.light;
    p.shape.k = candidate.k;
    p.layers.mode = candidate.mode;
    p.layers.kappaMm = candidate.kappaMm;
    p.shape.searchDepthBands = false;
    p.shape.depthBandMm = candidate.depthBandMm;
    p.layers.searchDepthModes = false;  // each candidate names its quantization
    return p;
}

Placement placementOf(const Placement& placement, const SuggestionCandidate& candidate)
{
    Placement p = placement;
    p.rotationDeg.y += candidate.turnDeg;
    return p;
}

SuggestionSet suggest(const Scene& scene, const PipelineParams& params, const SuggestionSearch& search)
{
    search.validate();
    params.validate();
    if (scene.models.empty()) throw ParameterError("MODEL", "the scene has no model");
    Stopwatch clock;
    SuggestionSet set;
    set.candidates = suggestionCandidates(params, search);
    for (const SuggestionCandidate& c : set.candidates) paramsOf(params, c).validate();
    const int n = static_cast<int>(set.candidates.size());
    const int threads = search.threads > 0 ? search.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int survivorsWanted = std::min(search.fullResolution, n);
    Progress progress(search.progress, n + survivorsWanted);
    const std::stop_token& stop = search.stop;

    // The coarse pass: fewer pixels, the erosion radius kept in millimetres.
    PipelineParams coarse = params;
    coarse.card.pxPerMm = std::max(0.5, params.card.pxPerMm * search.coarseScale);
    const double scale = coarse.card.pxPerMm / params.card.pxPerMm;
    if (params.shape.erodePx > 0) coarse.shape.erodePx = std::max(1, static_cast<int>(std::lround(params.shape.erodePx * scale)));
    coarse.refinement.byModelDepth = false;  // a fifth start for a ranking only: the survivors get it at full resolution

    // One projection per turn, shared by every light, k, mode and κ of that turn.
    const auto projectTurns = [&](const std::vector<int>& which, const CardSpec& card) {
        std::set<double> turnSet;
        for (int i : which) turnSet.insert(set.candidates[static_cast<std::size_t>(i)].turnDeg);
        const std::vector<double> turns(turnSet.begin(), turnSet.end());
        std::vector<ProjectionMaps> maps(turns.size());
        runParallel(static_cast<int>(turns.size()), threads, stop,
                    [&](int t) { maps[static_cast<std::size_t>(t)] = project(turned(scene, turns[static_cast<std::size_t>(t)]), card); });
        std::map<double, ProjectionMaps> byTurn;
        for (std::size_t t = 0; t < turns.size(); ++t) byTurn.emplace(turns[t], std::move(maps[t]));
        return byTurn;
    };

    std::vector<int> all(static_cast<std::size_t>(n));
    std::iota(all.begin(), all.end(), 0);
    {
        const auto maps = projectTurns(all, coarse.card);
        set.coarse.assign(static_cast<std::size_t>(n), SuggestionScore{});
        for (SuggestionScore& s : set.coarse) s.total = -std::numeric_limits<double>::infinity();
        runParallel(n, threads, stop, [&](int i) {
            const SuggestionCandidate& c = set.candidates[static_cast<std::size_t>(i)];
            const CardResult card = runCandidate(maps.at(c.turnDeg), paramsOf(coarse, c), stop);
            set.coarse[static_cast<std::size_t>(i)] = scoreCard(card);
            progress.step();
        });
    }
    if (stop.stop_requested()) {
        set.cancelled = true;
        set.milliseconds = clock.elapsedMs();
        return set;
    }

    // The survivors: diverse first, then the next best, so a near-copy still fills an empty place.
    const std::vector<int> order = ranked(set.coarse);
    std::vector<int> survivors = diverse(order, set.candidates, search.minDistance, static_cast<std::size_t>(survivorsWanted));
    for (int i : order)
        if (survivors.size() < static_cast<std::size_t>(survivorsWanted)
            && std::find(survivors.begin(), survivors.end(), i) == survivors.end())
            survivors.push_back(i);

    std::vector<Suggestion> full(survivors.size());
    std::vector<SuggestionScore> fullScores(survivors.size());
    for (SuggestionScore& s : fullScores) s.total = -std::numeric_limits<double>::infinity();
    {
        const auto maps = projectTurns(survivors, params.card);
        std::mutex foundMutex;
        runParallel(static_cast<int>(survivors.size()), threads, stop, [&](int j) {
            const int i = survivors[static_cast<std::size_t>(j)];
            Suggestion& s = full[static_cast<std::size_t>(j)];
            s.index = i;
            s.candidate = set.candidates[static_cast<std::size_t>(i)];
            s.params = paramsOf(params, s.candidate);
            s.placement = placementOf(scene.models.front().placement, s.candidate);
            s.card = runCandidate(maps.at(s.candidate.turnDeg), s.params, stop);
            s.score = scoreCard(s.card);
            fullScores[static_cast<std::size_t>(j)] = s.score;
            if (std::isfinite(s.score.total) && search.found) {
                std::lock_guard lock(foundMutex);
                search.found(s);
            }
            progress.step();
        });
    }
    set.cancelled = stop.stop_requested();
    std::vector<SuggestionCandidate> fullCandidates;
    for (const Suggestion& s : full) fullCandidates.push_back(s.candidate);
    for (int j : diverse(ranked(fullScores), fullCandidates, search.minDistance, static_cast<std::size_t>(search.count)))
        set.suggestions.push_back(std::move(full[static_cast<std::size_t>(j)]));
    if (!set.cancelled) progress.finish();
    set.milliseconds = clock.elapsedMs();
    return set;
}

} // namespace origamic
