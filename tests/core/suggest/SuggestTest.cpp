// The suggestion search: it finds the light a synthetic roof needs, keeps its suggestions apart,
// stops when asked and reports progress that only grows.
#include "SyntheticScenes.h"
#include "TestPaths.h"
#include "common/Error.h"
#include "mesh/Mesh.h"
#include "suggest/Suggest.h"

#include <gtest/gtest.h>

#include <mutex>

using namespace origamic;

namespace {

/// A roof whose ridge stands vertical towards the viewer: two faces tilted 45° left and right. Its
/// depth is a smooth ramp (no depth edge), so only a light from one side cuts it into two layers.
Scene roof()
{
    Mesh m;
    m.name = "roof";
    const double s = std::sqrt(0.5);
    // x from -20 to 20 mm, ridge at x = 0 and z = 20, 40 mm tall from the ground.
    test::addQuad(m, {-s, 0, s}, {{-20, 0, 0}, {0, 0, 20}, {0, 40, 20}, {-20, 40, 0}});
    test::addQuad(m, {s, 0, s}, {{0, 0, 20}, {20, 0, 0}, {20, 40, 0}, {0, 40, 20}});
    return test::sceneInCardCoordinates(m);
}

PipelineParams roofCard()
{
    PipelineParams p;
    p.card.widthMm = 100;
    p.card.heightMm = 120;
    p.card.pxPerMm = 2;
    return p;
}

SuggestionCandidate withLight(const Vec3& light)
{
    SuggestionCandidate c;
    c.light = light;
    return c;
}

const Vec3 fromTheFront{0, 0, 1}, fromAbove{0, 0.7, 0.7}, fromTheLeft{-0.7, 0, 0.7};

SuggestionSearch roofSearch(std::vector<SuggestionCandidate> candidates)
{
    SuggestionSearch s;
    s.explicitCandidates = std::move(candidates);
    s.candidates = static_cast<int>(s.explicitCandidates.size());
    s.fullResolution = s.candidates;
    s.count = s.candidates;
    return s;
}

} // namespace

TEST(Suggest, TheSideLightThatSplitsTheRoofRanksFirst)
{
    // Lit from the front or from above both faces get the same n·l, one shade, one layer; from the
    // left one face is lit (n·l = 0.99) and the other dark (0): two layers.
    const SuggestionSet set = suggest(roof(), roofCard(),
                                      roofSearch({withLight(fromTheFront), withLight(fromAbove), withLight(fromTheLeft)}));
    ASSERT_FALSE(set.cancelled);
    ASSERT_FALSE(set.suggestions.empty());
    const Suggestion& best = set.suggestions.front();
    EXPECT_EQ(best.index, 2);
    EXPECT_EQ(best.candidate.light.x, fromTheLeft.x);
    EXPECT_EQ(best.score.layers, 2);
    EXPECT_TRUE(best.card.rigid());
    for (std::size_t i = 1; i < set.suggestions.size(); ++i) {
        EXPECT_LT(set.suggestions[i].score.total, best.score.total);
        EXPECT_EQ(set.suggestions[i].score.layers, 1) << i;
    }
    // Against the first candidate (from the front, one layer): one layer gained, not two, and that is
    // because no candidate's segments offered three layers, not because the refinement merged them.
    EXPECT_EQ(set.coarse[0].layersAtFirst, 1);
    EXPECT_EQ(set.coarse[2].layersAtFirst, 2);
    const LayerGain one = layerGainOf(set, 1);
    EXPECT_EQ(one.own, 1);
    EXPECT_EQ(one.best, 2);
    EXPECT_TRUE(one.gained());
    const LayerGain two = layerGainOf(set, 2);
    EXPECT_FALSE(two.gained());
    EXPECT_EQ(two.mostAtFirst, 2);
    EXPECT_EQ(two.enoughAtFirst, 0);
    EXPECT_FALSE(two.lostInRefinement());
    // The result carries the parameters that made it.
    EXPECT_EQ(best.params.shape.light.x, fromTheLeft.x);
    EXPECT_EQ(best.params.shape.k, 0.5);
    EXPECT_FALSE(best.params.cancelled);
}

TEST(Suggest, NearCopiesOfOneLightAreNotBothSuggested)
{
    // Two lights 2° apart score alike; the diverse set keeps one of them and the light from above.
    SuggestionSearch search = roofSearch({withLight(fromTheLeft), withLight({-0.72, 0, 0.69}), withLight(fromAbove)});
    const SuggestionSet set = suggest(roof(), roofCard(), search);
    ASSERT_EQ(set.suggestions.size(), 2u);
    EXPECT_NE(set.suggestions[0].candidate.light.y, set.suggestions[1].candidate.light.y);
    EXPECT_GE(candidateDistance(set.suggestions[0].candidate, set.suggestions[1].candidate), search.minDistance);
    // With no minimum distance both copies come back.
    search.minDistance = 0;
    EXPECT_EQ(suggest(roof(), roofCard(), search).suggestions.size(), 3u);
}

TEST(Suggest, SuggestionsOfTheBunnyArePairwiseApartAndRigid)
{
    Scene scene;
    scene.models.push_back({loadMesh(test::sampleModel()), {}});
    PipelineParams params;
    params.card.pxPerMm = 2;
    SuggestionSearch search;
    search.candidates = 10;
    search.fullResolution = 4;
    search.count = 4;
    const SuggestionSet set = suggest(scene, params, search);
    ASSERT_GE(set.suggestions.size(), 2u);
    for (std::size_t i = 0; i < set.suggestions.size(); ++i) {
        EXPECT_TRUE(set.suggestions[i].card.rigid()) << i;
        if (i > 0) {
            EXPECT_LE(set.suggestions[i].score.total, set.suggestions[i - 1].score.total);
        }
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GE(candidateDistance(set.suggestions[i].candidate, set.suggestions[j].candidate), search.minDistance);
    }
}

TEST(Suggest, CandidatesStartFromTheGivenParametersAndFaceTheViewer)
{
    PipelineParams params;
    params.shape.light = {0.1, 0.2, 0.9};
    params.shape.k = 0.35;
    params.layers.kappaMm = 5;
    SuggestionSearch search;
    const auto candidates = suggestionCandidates(params, search);
    ASSERT_EQ(candidates.size(), 48u);
    EXPECT_EQ(candidates[0].light.x, 0.1);
    EXPECT_EQ(candidates[0].k, 0.35);
    EXPECT_EQ(candidates[0].turnDeg, 0);
    EXPECT_EQ(candidates[0].kappaMm, 5);
    bool turned = false, otherMode = false;
    for (const SuggestionCandidate& c : candidates) {
        EXPECT_GT(c.light.z, 0);
        EXPECT_LE(std::abs(c.turnDeg), 30);
        turned |= c.turnDeg != 0;
        otherMode |= c.mode != DepthMode::Rank;
    }
    EXPECT_TRUE(turned);
    EXPECT_TRUE(otherMode);
    EXPECT_EQ(suggestionCandidates(params, search).back().light.x, candidates.back().light.x);  // deterministic
}

TEST(Suggest, OneThreadAndTwoFindTheSameCards)
{
    SuggestionSearch search = roofSearch({withLight(fromTheFront), withLight(fromTheLeft), withLight({0.5, 0.5, 0.7})});
    search.threads = 1;
    const SuggestionSet one = suggest(roof(), roofCard(), search);
    search.threads = 2;
    const SuggestionSet two = suggest(roof(), roofCard(), search);
    ASSERT_EQ(one.suggestions.size(), two.suggestions.size());
    for (std::size_t i = 0; i < one.suggestions.size(); ++i) {
        EXPECT_EQ(one.suggestions[i].index, two.suggestions[i].index);
        EXPECT_EQ(one.suggestions[i].score.total, two.suggestions[i].score.total);
        EXPECT_EQ(one.suggestions[i].card.layout.sheet, two.suggestions[i].card.layout.sheet);
    }
}

TEST(Suggest, ProgressOnlyGrowsAndEndsAtTheTotal)
{
    std::mutex mutex;
    std::vector<std::pair<int, int>> calls;
    SuggestionSearch search = roofSearch({withLight(fromTheFront), withLight(fromAbove), withLight(fromTheLeft)});
    search.fullResolution = 2;
    search.count = 2;
    search.progress = [&](int done, int total) {
        std::lock_guard lock(mutex);
        calls.emplace_back(done, total);
    };
    suggest(roof(), roofCard(), search);
    ASSERT_GE(calls.size(), 5u);  // three coarse runs and two at full resolution
    for (std::size_t i = 0; i < calls.size(); ++i) {
        EXPECT_EQ(calls[i].second, 5);
        if (i > 0) {
            EXPECT_GE(calls[i].first, calls[i - 1].first);
        }
    }
    EXPECT_EQ(calls.back().first, 5);
}

TEST(Suggest, AStopRequestEndsTheSearchEarly)
{
    std::stop_source source;
    int calls = 0;
    SuggestionSearch search = roofSearch({withLight(fromTheFront), withLight(fromAbove), withLight(fromTheLeft),
                                          withLight({0.7, 0, 0.7}), withLight({0, -0.5, 0.85})});
    search.threads = 1;
    search.stop = source.get_token();
    search.progress = [&](int, int) {
        if (++calls == 2) source.request_stop();
    };
    const SuggestionSet set = suggest(roof(), roofCard(), search);
    EXPECT_TRUE(set.cancelled);
    EXPECT_TRUE(set.suggestions.empty());
    EXPECT_EQ(calls, 2);  // one worker: it stopped before the third candidate

    std::stop_source before;
    before.request_stop();
    search.stop = before.get_token();
    calls = 0;
    const SuggestionSet none = suggest(roof(), roofCard(), search);
    EXPECT_TRUE(none.cancelled);
    EXPECT_EQ(calls, 0);
}

TEST(Suggest, BadSearchParametersNameTheOption)
{
    SuggestionSearch search;
    search.count = 7;  // more than the six survivors
    try {
        suggest(roof(), roofCard(), search);
        FAIL() << "no ParameterError";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.name(), "-n");
    }
    search = {};
    search.maxTurnDeg = 45;
    EXPECT_THROW(suggest(roof(), roofCard(), search), ParameterError);
}

TEST(Suggest, LayersAtFirstCountEvenWhenTheCardIsNotRigid)
{
    // Three layers at first, one under 1 % of their area; the card failed, so it keeps none.
    CardResult card;
    for (const int pixels : {900, 95, 5}) {
        Layer l;
        l.id = static_cast<int>(card.initialLayers.layers.size()) + 1;
        l.pixelCount = pixels;
        card.initialLayers.layers.push_back(l);
    }
    card.failure = "no fold holds layer 2";
    const SuggestionScore score = scoreCard(card);
    EXPECT_EQ(score.layers, 0);
    EXPECT_EQ(score.layersAtFirst, 2);

    // A search whose candidates had enough layers at first but kept them merged says so.
    SuggestionSet set;
    set.coarse.resize(3);
    set.coarse[0].layers = 2;
    set.coarse[0].layersAtFirst = 3;
    set.coarse[1].layers = 3;
    set.coarse[1].layersAtFirst = 5;
    set.coarse[2].layersAtFirst = 4;  // not rigid: layers stays 0
    const LayerGain gain = layerGainOf(set);
    EXPECT_EQ(gain.own, 2);
    EXPECT_EQ(gain.best, 3);
    EXPECT_EQ(gain.mostAtFirst, 5);
    EXPECT_EQ(gain.enoughAtFirst, 2);
    EXPECT_FALSE(gain.gained());
    EXPECT_TRUE(gain.lostInRefinement());
}
