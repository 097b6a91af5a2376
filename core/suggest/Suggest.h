#pragma once
// Suggestions (thesis ch. 7, first future work: users "have to change position of light source and
// model carefully"): a search over the shape stage's inputs — the light, the shading threshold k, a
// turn of the model about the vertical axis, the depth mode and κ — that scores every rigid card and
// returns a ranked, diverse set, each with the parameters that made it.
//
//     SuggestionSearch search;                 // 48 candidates, top 6 at full resolution
//     SuggestionSet set = suggest(scene, params, search);
//     for (const Suggestion& s : set.suggestions) use(s.params, s.placement, s.card);

#include "pipeline/Pipeline.h"

#include <functional>
#include <stop_token>
#include <string>
#include <vector>

namespace origamic {

/// The inputs one candidate varies; everything else comes from the caller's PipelineParams.
struct SuggestionCandidate {
    Vec3 light{-0.45, 0.75, 0.5};  ///< Direction towards the light, card space (z > 0: the viewer's hemisphere).
    double k = 0.5;                ///< Shading threshold of eq. 4.1.
    double turnDeg = 0;            ///< Turn of the model about the card's vertical axis, added to rotationDeg.y.
    DepthMode mode = DepthMode::Rank;
    double kappaMm = 6;
    /// One cut of the segments (ShapeParams::depthBandMm): the search makes one card per candidate,
    /// so it does not run the pipeline's depth-band search inside each.
    double depthBandMm = 0;
};

/// What a card is worth. `total` = scoreFormula (printed with the results).
struct SuggestionScore {
    int layers = 0;              ///< L: layers of at least 1 % of the card's layer area that are on the sheet.
    int distances = 0;           ///< D: distinct distances among those layers.
    double agreement = 0;        ///< ρ: Spearman depth agreement (CardResult::depthAgreement).
    double iou = 0;              ///< Silhouette IoU of the pop-up's front view.
    double narrowestMm = 0;      ///< w: the narrowest connection's width, mm.
    double cutMm = 0;            ///< C: total length of the cut lines, mm.
    double total = 0;
    /// Layers of at least 1 % of the layer area before the refinement, rigid card or not: what the
    /// segments offered, against L, what the refinement kept.
    int layersAtFirst = 0;
};

/// The score's formula in words and symbols, as printed by `origamic suggest`.
extern const char* const scoreFormula;
/// Scores a finished card (its `outline` when fitted, else outlineOf); a card that is not rigid scores
/// nothing (total = −infinity).
SuggestionScore scoreCard(const CardResult& card);

struct Suggestion {
    SuggestionCandidate candidate;
    PipelineParams params;       ///< The caller's, with light, k, mode and κ of the candidate (no hook).
    Placement placement;         ///< The caller's, turned by candidate.turnDeg.
    SuggestionScore score;
    CardResult card;             ///< The full-resolution card.
    int index = 0;               ///< Which candidate of the search it was (0 = the caller's own parameters).
};

/// How far apart two candidates are, in "degrees": the angle between their lights, plus the
/// difference of their turns, plus 50° per unit of k, 10° for another depth mode and 2° per mm of κ.
double candidateDistance(const SuggestionCandidate& a, const SuggestionCandidate& b);

struct SuggestionSearch {
    int candidates = 48;          ///< Candidates of the coarse pass; the first is the caller's own parameters.
    int fullResolution = 6;       ///< Survivors of the coarse pass rerun at full resolution.
    int count = 6;                ///< Suggestions returned, at most fullResolution.
    double coarseScale = 0.5;     ///< The coarse pass runs at this share of the caller's px/mm.
    double minDistance = 20;      ///< Suggestions at least this candidateDistance apart (no near-copies).
    double maxTurnDeg = 30;       ///< Turns in [−max, max] in steps of max/2; 0 keeps the model as placed.
    int threads = 0;              ///< Workers; 0 = std::thread::hardware_concurrency().
    /// When not empty, these candidates instead of the generated ones (tests, a user's own list).
    std::vector<SuggestionCandidate> explicitCandidates;
    /// (done, total) after each finished run, from a worker thread, never decreasing; may be empty.
    std::function<void(int, int)> progress;
    /// Each full-resolution rigid card as it is finished (not yet ranked), from a worker thread.
    std::function<void(const Suggestion&)> found;
    std::stop_token stop;         ///< Stops the search between and inside runs.
    void validate() const;        ///< Throws ParameterError ("-n", "--candidates", …).
};

/// Whether the search found more layers than the caller's own parameters (candidate 0), and if not why,
/// from the coarse pass, where every candidate ran at the same resolution.
struct LayerGain {
    int own = 0;            ///< L of candidate 0 (0 when its card is not rigid).
    int best = 0;           ///< The most L of any candidate.
    int mostAtFirst = 0;    ///< The most layers at first of any candidate.
    int enoughAtFirst = 0;  ///< Candidates with at least own + gain layers at first.
    int gain = 2;
    bool gained() const { return best >= own + gain; }
    /// Not gained although some candidate's segments offered enough: the refinement merged them.
    bool lostInRefinement() const { return !gained() && enoughAtFirst > 0; }
};

struct SuggestionSet {
    std::vector<Suggestion> suggestions;   ///< Best first, pairwise at least minDistance apart.
    std::vector<SuggestionScore> coarse;   ///< Coarse score of every candidate, by index.
    std::vector<SuggestionCandidate> candidates;
    bool cancelled = false;
    double milliseconds = 0;
};

LayerGain layerGainOf(const SuggestionSet& set, int gain = 2);

/// The candidates a search of `search.candidates` runs: the caller's own parameters first, then lights
/// spread over the viewer's hemisphere (a Halton sequence), k, turns, depth modes and κ; deterministic.
std::vector<SuggestionCandidate> suggestionCandidates(const PipelineParams& params, const SuggestionSearch& search);

/// The parameters of `candidate` applied to the caller's.
PipelineParams paramsOf(const PipelineParams& params, const SuggestionCandidate& candidate);
Placement placementOf(const Placement& placement, const SuggestionCandidate& candidate);

/// Runs the search on the scene's first model (its placement is turned). Throws ParameterError for bad
/// parameters. A stopped search returns what was finished, with `cancelled`.
SuggestionSet suggest(const Scene& scene, const PipelineParams& params, const SuggestionSearch& search);


} // namespace origamic
