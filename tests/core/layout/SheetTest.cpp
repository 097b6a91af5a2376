// rebuildSheet on hand-built cards: the claims, patches and folds GEOMETRY.md prescribes.
#include "HandLayouts.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace origamic;
using namespace origamic::test;

namespace {

int countFolds(const SheetLayout& l, int vertical, int horizontal, FoldKind kind, double v)
{
    return static_cast<int>(std::count_if(l.folds.begin(), l.folds.end(), [&](const Fold& f) {
        return f.verticalPatch == vertical && f.horizontalPatch == horizontal && f.kind == kind
            && std::abs(f.vMm - v) < 1e-9;
    }));
}

int patchOf(const SheetLayout& l, PatchKind kind, int layerOrConnection)
{
    for (const Patch& p : l.patches)
        if (p.kind == kind && (kind == PatchKind::Layer ? p.layer : p.connection) == layerOrConnection) return p.id;
    return -1;
}

} // namespace

TEST(Sheet, BoxCardHasTheFourClassicFolds)
{
    const SheetLayout l = boxCard();
    const int layer = patchOf(l, PatchKind::Layer, 1);
    const int con = patchOf(l, PatchKind::Connection, 0);
    ASSERT_GE(layer, 2);
    ASSERT_GE(con, 2);
    EXPECT_EQ(l.patches.size(), 4u);  // backdrop, ground, layer, connection
    EXPECT_DOUBLE_EQ(l.patches[static_cast<std::size_t>(con)].heightMm, 30);
    EXPECT_DOUBLE_EQ(l.patches[static_cast<std::size_t>(layer)].distanceMm, 10);
    EXPECT_EQ(countFolds(l, layer, 1, FoldKind::Valley, -10), 1);      // stands on the ground
    EXPECT_EQ(countFolds(l, layer, con, FoldKind::Mountain, 20), 1);   // top of the layer
    EXPECT_EQ(countFolds(l, 0, con, FoldKind::Valley, 30), 1);         // connection meets the backdrop
    EXPECT_EQ(countFolds(l, 0, 1, FoldKind::Valley, 0), 2);            // central fold, either side
    for (const Fold& f : l.folds) {
        if (f.verticalPatch == 0 && f.horizontalPatch == 1) continue;
        EXPECT_DOUBLE_EQ(f.x0Mm, -20);
        EXPECT_DOUBLE_EQ(f.x1Mm, 20);
    }
    // The layer's 40 x 30 mm and the connection's 40 x 10 mm at 2 px/mm.
    EXPECT_EQ(l.patches[static_cast<std::size_t>(layer)].pixelCount, 80 * 60);
    EXPECT_EQ(l.patches[static_cast<std::size_t>(con)].pixelCount, 80 * 20);
}

TEST(Sheet, CentralFoldIsFirst)
{
    const SheetLayout l = boxCard();
    ASSERT_FALSE(l.folds.empty());
    EXPECT_EQ(l.folds.front().verticalPatch, 0);
    EXPECT_EQ(l.folds.front().horizontalPatch, 1);
}

TEST(Sheet, StaircaseConnectionsFoldIntoBothLayers)
{
    const SheetLayout l = staircaseCard();
    const int a = patchOf(l, PatchKind::Layer, 1), b = patchOf(l, PatchKind::Layer, 2);
    const int c0 = patchOf(l, PatchKind::Connection, 0), c1 = patchOf(l, PatchKind::Connection, 1);
    ASSERT_TRUE(a >= 0 && b >= 0 && c0 >= 0 && c1 >= 0);
    EXPECT_EQ(countFolds(l, a, 1, FoldKind::Valley, -20), 1);
    EXPECT_EQ(countFolds(l, a, c0, FoldKind::Mountain, -5), 1);  // h − d = 15 − 20
    EXPECT_EQ(countFolds(l, b, c0, FoldKind::Valley, 5), 1);     // 15 − 10
    EXPECT_EQ(countFolds(l, b, c1, FoldKind::Mountain, 20), 1);
    EXPECT_EQ(countFolds(l, 0, c1, FoldKind::Valley, 30), 1);
    EXPECT_TRUE(l.notes.empty());
}

TEST(Sheet, SupportedStaircaseStripReachesTheBackdrop)
{
    const SheetLayout l = supportedStaircaseCard();
    const int c0 = patchOf(l, PatchKind::Connection, 0);
    ASSERT_GE(c0, 0);
    EXPECT_EQ(countFolds(l, 0, c0, FoldKind::Valley, 15), 2);  // beside B, left and right
    EXPECT_EQ(countFolds(l, patchOf(l, PatchKind::Layer, 2), c0, FoldKind::Valley, 5), 1);
}

TEST(Sheet, SlidingLayerHasNoGroundFold)
{
    const SheetLayout l = slidingCard();
    const int a = patchOf(l, PatchKind::Layer, 1);
    for (const Fold& f : l.folds) EXPECT_FALSE(f.verticalPatch == a && f.horizontalPatch == 1);
}

TEST(Sheet, AFoldTooShortToDrawIsACut)
{
    // A fold must leave the narrowest bridge (0.6 mm) between the fitted cuts at its ends (0.25 mm
    // each): 3 px at 2 px/mm, 6 px at 5 px/mm. A layer resting on the ground by a shorter foot has
    // no ground fold; 0.8 mm at 5 px/mm once held the bunny's banded shelf, which the checker refused.
    struct Case {
        double pxPerMm, footMm;
        int folds;
    };
    for (const Case& c : {Case{2, 0.5, 0}, Case{2, 1.0, 0}, Case{2, 1.5, 1}, Case{5, 0.8, 0}, Case{5, 1.2, 1}}) {
        LayoutBuilder b(CardSpec{100, 100, c.pxPerMm});
        const int a = b.layer(10, -20, 20, 2, 30);
        b.paint(a, 0, c.footMm, 0, 2);
        b.connect(a, 0, 30, -20, 20);
        const SheetLayout l = b.build();
        const int patch = patchOf(l, PatchKind::Layer, a);
        int ground = 0;
        for (const Fold& f : l.folds) ground += f.verticalPatch == patch && f.horizontalPatch == 1 ? 1 : 0;
        EXPECT_EQ(ground, c.folds) << "foot of " << c.footMm << " mm at " << c.pxPerMm << " px/mm";
    }
}

TEST(Sheet, DeeperLayerLosesSheetAreaToTheFrontOne)
{
    LayoutBuilder b(smallCard());
    const int front = b.layer(20, -10, 10, 0, 30);  // sheet v ∈ [−20, 10]
    const int back = b.layer(5, -30, 30, 0, 10);    // sheet v ∈ [−5, 5]: overlaps the front one
    SheetLayout l = b.build();
    int frontPatches = 0, backPatches = 0;
    for (const Patch& p : l.patches) {
        frontPatches += p.layer == front ? 1 : 0;
        backPatches += p.layer == back ? 1 : 0;
    }
    EXPECT_EQ(frontPatches, 1);
    EXPECT_EQ(backPatches, 2);  // split into pieces at the same depth
    for (const Patch& p : l.patches) {
        if (p.layer == back) { EXPECT_DOUBLE_EQ(p.distanceMm, 5); }
    }
}

TEST(Sheet, FarEndFollowsTheLayerVisibleAboveTheConnection)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 20);
    const int behind = b.layer(2, -30, -10, 20, 25);  // deeper, seen just above a's left part
    b.connect(a, 0, 20, -20, 20);
    const SheetLayout l = b.build();
    EXPECT_TRUE(l.notes.empty());
    const int con = patchOf(l, PatchKind::Connection, 0);
    EXPECT_EQ(countFolds(l, patchOf(l, PatchKind::Layer, behind), con, FoldKind::Valley, 18), 1);  // 20 − 2
    EXPECT_EQ(countFolds(l, 0, con, FoldKind::Valley, 20), 1);
}

TEST(Sheet, ConnectionColumnsThatHitALayerAreDropped)
{
    LayoutBuilder b(smallCard());
    const int a = b.layer(10, -20, 20, 0, 20);
    b.layer(30, -10, 10, 40, 50);  // floats in front: its sheet v ∈ [10, 20] is the strip's
    b.connect(a, 0, 20, -20, 20);
    const SheetLayout l = b.build();
    ASSERT_EQ(l.notes.size(), 1u);
    EXPECT_NE(l.notes.front().find("40 of its columns"), std::string::npos) << l.notes.front();
    int pieces = 0, pixels = 0;
    for (const Patch& p : l.patches)
        if (p.kind == PatchKind::Connection) {
            ++pieces;
            pixels += p.pixelCount;
        }
    EXPECT_EQ(pieces, 2);            // x ∈ [−20, −10] and [10, 20], apart
    EXPECT_EQ(pixels, 2 * 20 * 20);
}

TEST(Sheet, LooseBackdropAndGroundPairIsCutAway)
{
    LayoutBuilder b(smallCard());
    const int arch = b.layer(10, -20, -5, 0, 30);  // an arch: two legs and a top, sheet v ∈ [−10, 20]
    b.paint(arch, 5, 20, 0, 30);
    b.paint(arch, -5, 5, 15, 30);                  // the top alone: v ∈ [5, 20]
    b.layer(20, -5, 5, 0, 10);                     // in front under the arch: v ∈ [−20, −10]
    const SheetLayout l = b.build();
    // Between them, x ∈ (−5, 5), v ∈ (−10, 5) is a piece of backdrop over a piece of ground hinged
    // only to each other at v = 0: it would fall out of the card, so it is cut away.
    const int column = 100;  // x = 0 at 2 px/mm on a 100 mm card
    for (double v : {2.5, -5.0}) {
        const int row = static_cast<int>(std::lround((50 - v) * 2));
        EXPECT_EQ(l.sheet.at(column, row), -1) << "v = " << v;
    }
    for (const Fold& f : l.folds) {
        const auto plain = [&](int id) {
            const PatchKind k = l.patches[static_cast<std::size_t>(id)].kind;
            return k == PatchKind::Backdrop || k == PatchKind::Ground;
        };
        if (plain(f.verticalPatch) && plain(f.horizontalPatch)) {
            EXPECT_EQ(f.verticalPatch, 0);
            EXPECT_EQ(f.horizontalPatch, 1);
        }
    }
    // The held halves keep the rest of their area, beside the arch.
    EXPECT_EQ(l.sheet.at(10, 50), 0);
    EXPECT_EQ(l.sheet.at(10, 150), 1);
}

TEST(Sheet, ANeckTooNarrowToCutJoinsNothing)
{
    // Two blocks of one layer joined by a 2 mm tall neck: 0.4 mm wide is severed by any knife (and
    // the SVG's fitted cuts), 1 mm holds.
    for (const auto& [widthMm, pieces] : {std::pair{0.4, 2}, std::pair{1.0, 1}}) {
        LayoutBuilder b(CardSpec{100, 100, 5});
        const int a = b.layer(10, -20, 20, 0, 10);
        b.paint(a, 0, widthMm, 10, 12);
        b.paint(a, -20, 20, 12, 22);
        const SheetLayout l = b.build();
        const auto blocks = std::count_if(l.patches.begin(), l.patches.end(),
                                          [&](const Patch& p) { return p.layer == a && p.pixelCount > 1000; });
        EXPECT_EQ(blocks, pieces) << "neck " << widthMm << " mm wide";
    }
}

TEST(Sheet, AFaceTooThinToDrawBetweenTwoFoldsIsFound)
{
    // B one and two pixels tall between its two folds is shorter than the cut fit's 0.25 mm; three
    // pixels and 2 mm are drawn (a pixel at 4 px/mm, 0.25 mm, the checker finds drawn on the cow).
    for (const double topMm : {15.1, 15.2, 15.3, 17.0}) {
        const SheetLayout l = thinFaceCard(topMm);
        const std::vector<ThinFace> thin = thinFaces(l);
        if (topMm > 15.25) {
            EXPECT_TRUE(thin.empty()) << describeThinFace(l, thin.front());
            continue;
        }
        ASSERT_EQ(thin.size(), 1u) << "B " << topMm - 15 << " mm tall";
        EXPECT_EQ(thin[0].patch, patchOf(l, PatchKind::Layer, 2));
        EXPECT_EQ(thin[0].above, patchOf(l, PatchKind::Connection, 1));
        EXPECT_EQ(thin[0].below, patchOf(l, PatchKind::Connection, 0));
        EXPECT_NEAR(thin[0].heightMm, topMm - 15, 1e-9);
        EXPECT_EQ(describeThinFace(l, thin[0]), std::string("layer 2's face between connections 1 and 0 is ")
                                                    + (topMm < 15.15 ? "0.1" : "0.2") + " mm tall: too thin to fold");
    }
}
