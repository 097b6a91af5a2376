#include "pipeline/Stages.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace origamic {

PipelineStage stageOfTime(const std::string& name)
{
    if (name == "project") return PipelineStage::Projection;
    return name.rfind("shape.", 0) == 0 ? PipelineStage::Shape : PipelineStage::Layout;
}

namespace {

/// Drops the times of `stage` and of every later stage, so a rerun reports fresh figures only.
void dropTimesFrom(StageTimes& times, PipelineStage stage)
{
    auto later = [stage](const StageTime& t) { return stageOfTime(t.stage) >= stage; };
    times.erase(std::remove_if(times.begin(), times.end(), later), times.end());
}

void clearLayout(CardResult& result)
{
    result.initialLayers = {};
    result.layout = {};
    result.stability = {};
    result.initialStability = {};
    result.refinementLog.clear();
    result.failure.clear();
    result.cancelled = false;
    result.silhouetteIoU = 0;
    result.depthAgreement = 0;
    result.holds.clear();
    result.outline.reset();
    result.choice.reset();
}

/// How the refinement log names a cut of the segments.
std::string cutName(double bandMm)
{
    if (bandMm == 0) return "the thesis' segments";
    char text[48];
    std::snprintf(text, sizeof text, "%g mm depth bands", bandMm);
    return text;
}

/// `params` with the segments cut once, at `bandMm`.
PipelineParams oneCut(PipelineParams params, double bandMm)
{
    params.shape.searchDepthBands = false;
    params.shape.depthBandMm = bandMm;
    return params;
}

/// The label rasters of a search's best card so far, as runs while the other tries run (at 2048²
/// its layout's front view, sheet and labels and its first layers' labels are 84 MB as pixels).
class WaitingRasters {
public:
    void wait(CardResult& card)
    {
        runs_.park(rasters(card));
        waiting_ = true;
    }
    /// The pixels back into `card`, if they wait.
    void resume(CardResult& card)
    {
        if (!waiting_) return;
        runs_.unpack(rasters(card));
        runs_ = {};
        waiting_ = false;
    }

private:
    static std::array<LabelMap*, 4> rasters(CardResult& c)
    {
        return {&c.layout.front, &c.layout.sheet, &c.layout.layers.labels, &c.initialLayers.labels};
    }
    PackedMaps<4> runs_;
    bool waiting_ = false;
};

/// `params` with the layers quantized once, in `mode`.
PipelineParams oneMode(PipelineParams params, DepthMode mode)
{
    params.layers.searchDepthModes = false;
    params.layers.mode = mode;
    return params;
}

std::string fmtAgreement(double rho)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", rho);
    return text;
}

/// A finished card's merit, its depth agreement filled.
CardMerit meritOfCard(const CardResult& card, const Mask& coverage)
{
    CardMerit merit = meritOf(card.layout, card.stability, card.failure, card.holds, coverage);
    merit.agreement = card.depthAgreement;
    return merit;
}

/// After one try of a search the projection it borrowed goes back to `result`. A cancelled try
/// becomes the result (true: the search stops); otherwise `merit` is the try's.
bool takeBack(CardResult& card, CardResult& result, CardMerit& merit)
{
    result.projection = std::move(card.projection);
    if (card.cancelled) {
        card.projection = std::move(result.projection);
        result = std::move(card);
        return true;
    }
    merit = meritOfCard(card, result.projection.coverage);
    return false;
}

/// What one try of a search gave, for the refinement log.
std::string whatItGave(const CardMerit& merit, const std::string& failure)
{
    // An abandoned try lost on its layers before its card was finished, drawable or not.
    if (!merit.undrawable.empty() && failure != kAbandonedFailure)
        return "no card the drawing keeps (" + merit.undrawable + ")";
    if (merit.rigid)
        return std::to_string(merit.layers) + " layers of at least 1 % at " + std::to_string(merit.distances)
            + " distances, depth agreement " + fmtAgreement(merit.agreement);
    return failure == kAbandonedFailure ? "fewer layers than a card before it" : "no rigid card that reads as the model";
}

/// runLayoutStage in params.layers.mode alone.
void layOutOnce(const PipelineParams& params, CardResult& result, std::atomic<int>* layersToBeat)
{
    dropTimesFrom(result.times, PipelineStage::Layout);
    clearLayout(result);
    Stopwatch clock;
    result.initialLayers = buildLayers(result.shape, params.card, params.layers, params.edits);
    clock.lap(result.times, "layers");
    if (result.initialLayers.layers.empty()) {
        result.failure = "the model is not visible on the card; check its orientation, rotation and scale";
        return;
    }
    if (stopIfCancelled(params, result)) return;
    {
        // The refinement reads the layers, not the shape stage: its label maps wait as runs meanwhile (64 MB at 2048²).
        ShapeResult& s = result.shape;
        const ParkedMaps<4> waiting({&s.pieces, &s.grownSegments, &s.unmergedSegments, &s.segments});
        refineUntilRigid(result.initialLayers, params, result, layersToBeat);
    }
    clock.lap(result.times, "layout+refinement");
    if (result.cancelled) return;
    result.silhouetteIoU = silhouetteIoU(result.layout, result.projection.coverage);
    result.depthAgreement = depthAgreement(result.layout, result.projection);
}

} // namespace

void runProjectionStage(const Scene& scene, const PipelineParams& params, CardResult& result)
{
    params.validate();
    dropTimesFrom(result.times, PipelineStage::Projection);
    result.shape = {};
    clearLayout(result);
    Stopwatch clock;
    result.projection = project(scene, params.card);
    clock.lap(result.times, "project");
}

void runShapeStageOf(const PipelineParams& params, CardResult& result)
{
    dropTimesFrom(result.times, PipelineStage::Shape);
    clearLayout(result);
    result.shape = runShapeStage(result.projection, params.shape, params.merges);
    for (const StageTime& t : result.shape.times) result.times.push_back({"shape." + t.stage, t.milliseconds});
}

/// What a search chose, to be kept with its card (the caller's cancel hook is not kept).
std::shared_ptr<const SearchChoice> choiceOf(PipelineParams unedited, DepthMode mode, std::vector<std::string> editedLog,
                                             std::vector<std::string> uneditedLog)
{
    unedited.cancelled = nullptr;
    return std::make_shared<const SearchChoice>(
        SearchChoice{std::move(unedited), mode, std::move(editedLog), std::move(uneditedLog)});
}

void runLayoutStage(const PipelineParams& params, CardResult& result, std::atomic<int>* layersToBeat)
{
    // A graph edit under the parameters the search chose by keeps its choice: only the card in the kept
    // mode is laid out, as a fresh run makes it after its search, not the search's tries again.
    const bool searches = params.shape.searchDepthBands || params.layers.searchDepthModes;
    if (searches && result.choice && sameCutChoice(result.choice->chosenUnder, params)) {
        const std::shared_ptr<const SearchChoice> choice = result.choice;
        layOutOnce(oneMode(params, choice->mode), result, layersToBeat);
        result.choice = choice;
        if (result.cancelled) return;
        const std::vector<std::string>& before = params.edits.empty() ? choice->uneditedLog : choice->editedLog;
        result.refinementLog.insert(result.refinementLog.begin(), before.begin(), before.end());
        return;
    }
    if (!params.layers.searchDepthModes) {
        layOutOnce(params, result, layersToBeat);
        return;
    }
    // Layer edits name layers of the card made without them: the mode is chosen first, then edited.
    PipelineParams unedited = params;
    unedited.edits.clear();
    std::optional<CardResult> best;
    CardMerit bestMerit;
    std::vector<std::string> tried;
    WaitingRasters bestWaits;
    std::atomic<int> ownBound{0};  // a mode that merges below the other's layers cannot win
    std::atomic<int>* toBeat = layersToBeat ? layersToBeat : &ownBound;
    for (DepthMode mode : autoDepthModes()) {
        CardResult card;
        // Each mode only reads the projection and the shape (at 2048² the shape alone is 110 MB): they
        // go back below.
        card.projection = std::move(result.projection);
        card.shape = std::move(result.shape);
        card.times = result.times;
        layOutOnce(oneMode(unedited, mode), card, toBeat);
        CardMerit merit;
        if (takeBack(card, result, merit)) return;
        result.shape = std::move(card.shape);
        tried.push_back(std::string("  ") + depthModeName(mode) + ": " + whatItGave(merit, card.failure));
        if (!best || bestMerit < merit) {
            best = std::move(card);
            bestMerit = merit;
            bestWaits = WaitingRasters{};
            if (mode != autoDepthModes().back()) bestWaits.wait(*best);
        }
    }
    bestWaits.resume(*best);
    best->projection = std::move(result.projection);
    best->shape = std::move(result.shape);
    result = std::move(*best);
    const DepthMode mode = result.initialLayers.mode;
    if (!params.edits.empty()) {
        layOutOnce(oneMode(params, mode), result, nullptr);
        if (result.cancelled) return;
    }
    tried.insert(tried.begin(), "layers quantized " + std::to_string(autoDepthModes().size()) + " ways, the best card kept ("
                                    + depthModeName(mode) + "):");
    result.refinementLog.insert(result.refinementLog.begin(), tried.begin(), tried.end());
    result.choice = choiceOf(unedited, mode, tried, tried);
}

bool sameCutChoice(const PipelineParams& chosenUnder, const PipelineParams& now)
{
    return chosenUnder.layers == now.layers && chosenUnder.layout == now.layout && chosenUnder.refinement == now.refinement
        && chosenUnder.maxRefinements == now.maxRefinements;
}

const std::vector<DepthMode>& autoDepthModes()
{
    // The thesis' ranks first; the paper's longest path can leave on one plane layers the ranks pull
    // apart, and hold more. Measured depth is the user's choice: a re-rank can turn its order over.
    static const std::vector<DepthMode> modes{DepthMode::Rank, DepthMode::LongestPath};
    return modes;
}

const std::vector<double>& autoDepthBandsMm()
{
    // Thesis segments first (the cheapest, and the bound the others must beat), then bands from
    // coarse to fine: which cut keeps most layers rigid depends on the model, not on one band.
    static const std::vector<double> bands{0, 6, 4, 2, 1};
    return bands;
}

void runShapeAndLayoutStages(const PipelineParams& params, CardResult& result,
                             const std::function<void(const CardResult&)>& improved)
{
    if (!params.shape.searchDepthBands) {
        runShapeStageOf(params, result);
        if (stopIfCancelled(params, result)) return;
        runLayoutStage(params, result);
        return;
    }
    Stopwatch clock;
    // Layer edits name layers of the card made without them: the cut is chosen first, then edited.
    PipelineParams unedited = params;
    unedited.edits.clear();
    std::atomic<int> toBeat{0};
    std::optional<CardResult> best;
    CardMerit bestMerit;
    std::vector<std::string> tried;
    std::vector<std::pair<std::string, LabelRuns>> cuts;  // each cut made so far, by name
    std::optional<double> bestBand;                        // set while the kept card's shape waits
    WaitingRasters bestWaits;
    std::vector<StageTime> bestShapeTimes;
    for (double band : autoDepthBandsMm()) {
        const PipelineParams p = oneCut(unedited, band);
        CardResult card;
        card.projection = std::move(result.projection);  // each band only reads it; it goes back below
        card.times = result.times;
        runShapeStageOf(p, card);
        const std::string cut = cutName(band);
        // A model no band cuts further (one flat part) gives the same card again: not worth making.
        LabelRuns segments = packRuns(card.shape.segments);  // the cuts compared at a part of their memory
        const auto same = std::find_if(cuts.begin(), cuts.end(), [&](const auto& c) { return c.second == segments; });
        if (same != cuts.end()) {
            result.projection = std::move(card.projection);
            tried.push_back(cut + ": the same segments as " + same->first);
            continue;
        }
        cuts.emplace_back(cut, std::move(segments));
        if (!stopIfCancelled(p, card)) runLayoutStage(p, card, &toBeat);
        CardMerit merit;
        if (takeBack(card, result, merit)) return;
        tried.push_back(cut + (params.layers.searchDepthModes ? ", " + std::string(depthModeName(card.initialLayers.mode)) : "")
                        + ": " + whatItGave(merit, card.failure));
        if (!best || bestMerit < merit) {
            best = std::move(card);
            bestMerit = merit;
            if (improved && params.edits.empty() && band != autoDepthBandsMm().back()) {  // not a card without the user's edits
                CardResult shown = *best;
                shown.projection = result.projection;
                improved(shown);
            }
            // While the other cuts run, the kept card's shape waits as its cut alone (its rasters are
            // 110 MB at 2048²): made again from the cut at the end, the same.
            bestWaits = WaitingRasters{};
            if (band != autoDepthBandsMm().back()) {
                bestShapeTimes = std::move(best->shape.times);
                best->shape = {};
                bestBand = band;
                bestWaits.wait(*best);
            }
        }
    }
    bestWaits.resume(*best);
    best->projection = std::move(result.projection);
    result = std::move(*best);
    if (bestBand && result.shape.segments.empty()) {
        result.shape = runShapeStage(result.projection, oneCut(unedited, *bestBand).shape, unedited.merges);
        result.shape.times = std::move(bestShapeTimes);
    }
    const double band = result.shape.depthBandMm;
    // The unedited card's log begins with its quantizations' lines, when they were searched.
    std::vector<std::string> modesLog;
    if (result.choice) modesLog = result.choice->uneditedLog;
    if (!params.edits.empty()) {
        runLayoutStage(oneMode(oneCut(params, band), result.initialLayers.mode), result);
        if (result.cancelled) return;
    }
    std::vector<std::string> log{"segments cut " + std::to_string(cuts.size()) + " ways, the best card kept ("
                                 + cutName(band)
                                 + (params.layers.searchDepthModes ? ", " + std::string(depthModeName(result.initialLayers.mode)) : "")
                                 + "):"};
    for (const std::string& t : tried) log.push_back("  " + t);
    result.refinementLog.insert(result.refinementLog.begin(), log.begin(), log.end());
    std::vector<std::string> uneditedLog = log;
    uneditedLog.insert(uneditedLog.end(), modesLog.begin(), modesLog.end());
    result.choice = choiceOf(unedited, result.initialLayers.mode, log, std::move(uneditedLog));
    clock.lap(result.times, "shape.band-search");
}

} // namespace origamic
