// The teaching panel's account of what holds the selected layer (issue 12), on the bundled
// bunny's real cards at 5 px/mm (shelves with shoulders, a support strip, a ground strip) and at
// 2 px/mm (a shelf): the paragraph names the hold, the side-view diagram puts its hinges at the
// layout's folds (d, h), and the motion before the repair moves while the finished card is still.

#include "SampleScene.h"
#include "graph/LayerGraphModel.h"
#include "mesh/Mesh.h"
#include "pipeline/Pipeline.h"
#include "views/LinkageDiagram.h"
#include "views/TeachingPanel.h"

#include "ImageChecks.h"
#include "TestPaths.h"

#include <QGroupBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QTreeWidget>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>

using origamic::CardResult;
using origamic::HoldKind;
using origamic::LayerHold;
using origamic::PatchKind;
using origamic::ui::LinkageDiagram;
using origamic::ui::SideView;
using origamic::ui::TeachingPanel;

namespace {

CardResult bunnyCard(double pxPerMm)
{
    const origamic::Scene scene = origamic::test::bunnySideScene();
    origamic::PipelineParams params = origamic::test::oneCutParams();
    params.maxRefinements = 20;
    params.card.pxPerMm = pxPerMm;
    return origamic::generateCard(scene, params);
}

const LayerHold* holdOf(const CardResult& card, int cardLayer)
{
    const auto h = std::find_if(card.holds.begin(), card.holds.end(), [&](const LayerHold& x) { return x.layer == cardLayer; });
    return h == card.holds.end() ? nullptr : &*h;
}

bool repaired(const LayerHold& h)
{
    return h.kind == HoldKind::GroundStrip || h.kind == HoldKind::SupportStrip || h.kind == HoldKind::Shelf;
}

} // namespace

class TeachingHoldTest : public QObject {
    Q_OBJECT

    CardResult fine;   // 5 px/mm, the default
    CardResult coarse; // 2 px/mm

    // Checks every layer of `card` in the panel; counts the hold kinds met in `seen`.
    void checkCard(const CardResult& card, std::map<HoldKind, int>& seen)
    {
        TeachingPanel panel;
        panel.resize(560, 1400);
        panel.setCard(card);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const auto& model = *panel.model();
        int motions = 0;
        for (int id = 1; id <= model.layerCount(); ++id) {
            const int L = model.node(id)->cardLayer;
            const LayerHold* h = holdOf(card, L);
            if (!h) continue;
            panel.selectLayer(id);
            const QString text = panel.holdParagraph();
            const QString why = QString("layer %1 (card layer %2, %3): %4")
                                    .arg(id)
                                    .arg(L)
                                    .arg(origamic::holdKindName(h->kind))
                                    .arg(text);
            // The paragraph names the hold.
            switch (h->kind) {
            case HoldKind::Ground: QVERIFY2(text.contains("stands on the ground"), qPrintable(why)); break;
            case HoldKind::GroundStrip: QVERIFY2(text.contains("a strip of its own"), qPrintable(why)); break;
            case HoldKind::SupportStrip:
                QVERIFY2(text.contains("support strip") && text.contains("hiding"), qPrintable(why));
                break;
            case HoldKind::Shelf:
                QVERIFY2(text.contains(QString("stands on the shelf of layer %1").arg(h->onLayer)), qPrintable(why));
                QVERIFY2(text.contains(h->shoulder ? "the shoulder" : "no shoulder"), qPrintable(why));
                if (h->shoulder) QVERIFY2(text.contains("two rigid verticals"), qPrintable(why));
                break;
            case HoldKind::Connections: QVERIFY2(text.contains("only its connections"), qPrintable(why)); break;
            case HoldKind::Unheld: QVERIFY2(text.contains("Nothing holds"), qPrintable(why)); break;
            case HoldKind::Hidden: QVERIFY2(text.contains("no patch on the sheet"), qPrintable(why)); break;
            }
            QCOMPARE(text.contains("re-ranked from"), h->rank != h->measuredRank);
            QCOMPARE(text.contains("You chose this."), h->chosen);
            ++seen[h->kind];

            // The diagram: every fold of the card layer is a hinge at (d, h), and every hinge is a fold.
            const SideView& v = panel.linkageDiagram()->view();
            QCOMPARE(v.layer, L);
            const auto& patches = card.layout.patches;
            int folds = 0;
            for (const origamic::Fold& f : card.layout.folds) {
                const auto& vp = patches[std::size_t(f.verticalPatch)];
                if (vp.kind != PatchKind::Layer || vp.layer != L) continue;
                ++folds;
                const double d = vp.distanceMm, hh = patches[std::size_t(f.horizontalPatch)].heightMm;
                const bool drawn = std::any_of(v.pins.begin(), v.pins.end(), [&](const SideView::Pin& p) {
                    return p.a == f.verticalPatch && p.b == f.horizontalPatch && std::abs(p.z - d) < 1e-9 &&
                           std::abs(p.y - hh) < 1e-9;
                });
                QVERIFY2(drawn, qPrintable(why + QString(" / fold at d %1 h %2 not drawn").arg(d).arg(hh)));
            }
            for (const SideView::Pin& p : v.pins) {
                const bool isFold = std::any_of(card.layout.folds.begin(), card.layout.folds.end(), [&](const origamic::Fold& f) {
                    return f.verticalPatch == p.a && f.horizontalPatch == p.b &&
                           std::abs(patches[std::size_t(p.a)].distanceMm - p.z) < 1e-9 &&
                           std::abs(patches[std::size_t(p.b)].heightMm - p.y) < 1e-9;
                });
                QVERIFY2(isFold, qPrintable(why + QString(" / hinge at %1, %2 is no fold").arg(p.z).arg(p.y)));
            }
            double deepest = 0;
            for (const SideView::Bar& b : v.bars) {
                const auto& p = patches[std::size_t(b.patch)];
                if (b.role == SideView::Role::Layer) QCOMPARE(p.layer, L);
                if (b.vertical) {
                    QCOMPARE(b.z0, p.distanceMm);
                    QCOMPARE(b.z1, p.distanceMm);
                    QVERIFY(b.y0 <= b.y1);
                    deepest = std::max(deepest, p.distanceMm);
                } else {
                    QCOMPARE(b.y0, p.heightMm);
                    QVERIFY(b.z0 <= b.z1);
                }
            }
            for (const SideView::Bar& b : v.bars) // a connection runs between two distances
                if (!b.vertical) QVERIFY2(b.z0 >= -1e-9 && b.z1 <= deepest + 1.0, qPrintable(why));
            if (h->kind != HoldKind::Hidden) QVERIFY2(folds > 0 && !v.bars.empty(), qPrintable(why));

            // A layer that stands and is rigid is held by a two-bar chain: its bar and a connection.
            const bool stands = h->kind == HoldKind::Ground || h->kind == HoldKind::GroundStrip ||
                                h->kind == HoldKind::SupportStrip || (h->kind == HoldKind::Shelf && h->shoulder);
            if (stands && h->rigid) {
                QVERIFY2(v.chainFound, qPrintable(why));
                QCOMPARE(patches[std::size_t(v.chainBar)].layer, L);
                QCOMPARE(patches[std::size_t(v.chainConnection)].kind, PatchKind::Connection);
                QCOMPARE(int(std::count_if(v.bars.begin(), v.bars.end(), [](const SideView::Bar& b) { return b.chain; })), 2);
                QVERIFY2(text.contains("form a triangle"), qPrintable(why));
                if (h->kind == HoldKind::Shelf) {
                    QVERIFY(v.standsOn != 1);
                    QVERIFY(v.shoulderDistanceMm >= 0 && std::abs(v.shoulderDistanceMm - v.shelfDistanceMm) > 1e-9);
                } else {
                    QCOMPARE(v.standsOn, 1);
                }
            }

            // Motion after the repair: still when rigid. Before it: the repaired layer moves.
            panel.playMotionAfter();
            QCOMPARE(panel.linkageDiagram()->playing(), LinkageDiagram::Playing::After);
            if (h->rigid) {
                QCOMPARE(panel.motionCaption(), QString("Rigid: nothing moves."));
                QVERIFY(panel.linkageDiagram()->movingPatches().empty());
                QCOMPARE(panel.linkageDiagram()->displacementMm(), 0.0);
            }
            panel.playMotionBefore();
            QCOMPARE(panel.linkageDiagram()->playing(), LinkageDiagram::Playing::Before);
            if (repaired(*h) && h->rigid && !v.before.empty()) {
                const auto moving = panel.linkageDiagram()->movingPatches();
                QVERIFY2(std::find(moving.begin(), moving.end(), v.chainBar) != moving.end(), qPrintable(why));
                QVERIFY2(panel.motionCaption().contains("Without its repair it moves"), qPrintable(panel.motionCaption()));
                QTRY_VERIFY_WITH_TIMEOUT(panel.linkageDiagram()->displacementMm() > 0.1, 5000);
                ++motions;
            }
        }
        // Taking a shelf's fold or a strip's foot away leaves a layer held by horizontal connections: it slides.
        const int repairedRigid = int(std::count_if(card.holds.begin(), card.holds.end(),
                                                    [](const LayerHold& h) { return repaired(h) && h.rigid; }));
        if (repairedRigid > 0) QVERIFY2(motions > 0, "no repaired layer moves without its repair");
    }

private slots:
    void initTestCase()
    {
        fine = bunnyCard(5);
        coarse = bunnyCard(2);
        QVERIFY(fine.layout.patches.size() > 2);
        QVERIFY(coarse.layout.patches.size() > 2);
    }

    void namesTheHoldDrawsTheLinkageAndPlaysTheMotion_data()
    {
        QTest::addColumn<int>("pxPerMm");
        QTest::newRow("5 px/mm") << 5;
        QTest::newRow("2 px/mm") << 2;
    }

    void namesTheHoldDrawsTheLinkageAndPlaysTheMotion()
    {
        QFETCH(int, pxPerMm);
        const CardResult& card = pxPerMm == 5 ? fine : coarse;
        std::map<HoldKind, int> seen;
        checkCard(card, seen);
        if (QTest::currentTestFailed()) return;
        QVERIFY2(seen.count(HoldKind::Shelf), "no layer on a shelf");
        if (pxPerMm == 5) {
            QVERIFY2(seen.count(HoldKind::SupportStrip), "no layer on a support strip");
            QVERIFY2(seen.count(HoldKind::GroundStrip), "no layer on a ground strip");
        }
    }

    // A horizontal connection beyond ε (eq. 5.5) is pointed out: in the hold paragraph, with its Δ and
    // ε, and in the connection table; within ε, or under a larger ε, it is not.
    void aConnectionBeyondEpsilonIsPointedOut()
    {
        const double epsilon = origamic::LayoutParams{}.epsilon;
        CardResult card = fine;
        TeachingPanel panel;
        panel.setCard(card);
        const auto& model = *panel.model();
        int node = 0, connection = -1;
        for (int id = 1; id <= model.layerCount() && connection < 0; ++id) {
            const int L = model.node(id)->cardLayer;
            if (!holdOf(card, L)) continue;
            bool within = true;
            int first = -1;
            for (std::size_t i = 0; i < card.layout.connections.size(); ++i) {
                const origamic::Connection& c = card.layout.connections[i];
                if (c.source != L && c.target != L) continue;
                within = within && (c.kind != origamic::ConnectionKind::Horizontal || c.erosion <= epsilon);
                if (first < 0 && c.kind == origamic::ConnectionKind::Horizontal) first = static_cast<int>(i);
            }
            if (within && first >= 0) {
                node = id;
                connection = first;
            }
        }
        QVERIFY2(connection >= 0, "no held layer of the bunny's card with horizontal connections all within ε");
        panel.selectLayer(node);
        QVERIFY2(!panel.holdParagraph().contains("beyond the thesis' limit"), qPrintable(panel.holdParagraph()));

        card.layout.connections[static_cast<std::size_t>(connection)].erosion = epsilon + 0.35;  // as a strip laid beyond ε
        panel.setCard(card);
        panel.selectLayer(node);
        const QString text = panel.holdParagraph();
        QVERIFY2(text.contains(QString("Its connection %1, with ").arg(connection)) && text.contains("erodes Δ = 0.95")
                     && text.contains("beyond the thesis' limit ε = 0.60 (eq. 5.5)"),
                 qPrintable(text));
        const auto* table = panel.findChild<QTreeWidget*>();
        QVERIFY(table);
        bool marked = false;
        for (int r = 0; r < table->topLevelItemCount(); ++r)
            marked = marked || (table->topLevelItem(r)->text(0) == QString::number(connection) && table->topLevelItem(r)->text(4) == "0.95 > ε");
        QVERIFY2(marked, "the connection table marks its Δ beyond ε");

        panel.setEpsilon(1.0);  // a larger ε takes it in
        QVERIFY2(!panel.holdParagraph().contains("beyond the thesis' limit"), qPrintable(panel.holdParagraph()));
    }

    void eachRefusedCandidateIsListedWithItsReason()
    {
        using Reason = origamic::Refusal::Reason;
        TeachingPanel panel;
        panel.setCard(fine);
        const auto& model = *panel.model();
        int listed = 0;
        for (int id = 1; id <= model.layerCount(); ++id) {
            const int L = model.node(id)->cardLayer;
            std::vector<origamic::RefusedConnection> own;
            for (const auto& r : fine.layout.refused)
                if (r.source == L) own.push_back(r);
            // Listed with the candidates abandoned when placed first.
            std::stable_partition(own.begin(), own.end(), [](const origamic::RefusedConnection& r) { return r.generated; });
            panel.selectLayer(id);
            const QString text = panel.refusedList();
            if (own.empty()) {
                QVERIFY2(text.isEmpty(), qPrintable(text));
                continue;
            }
            ++listed;
            QVERIFY2(text.contains("Connections tried from it and not placed:"), qPrintable(text));
            const int shown = std::min<int>(static_cast<int>(own.size()), 6);
            QCOMPARE(text.count("<li>"), shown + (static_cast<int>(own.size()) > shown ? 1 : 0));
            for (int i = 0; i < shown; ++i) {
                const origamic::Refusal& why = own[static_cast<std::size_t>(i)].why;
                QString expected;
                switch (why.reason) {
                case Reason::ErosionEverywhere:
                case Reason::ErosionAfterNarrowing:
                    expected = QString("Δ = %1, more than ε = %2").arg(why.a, 0, 'f', 2).arg(why.b, 0, 'f', 2);
                    break;
                case Reason::TooShort: expected = "the ensuring, connecting and eroding parts need"; break;
                case Reason::SheetTaken: expected = "(rule 1, §5.2)"; break;
                case Reason::BreaksLayer: expected = QString("cut layer %1 into pieces").arg(why.layer); break;
                case Reason::TooNarrow: expected = "narrower than the narrowest connection"; break;
                case Reason::NotStraightened: expected = "cannot be made straight"; break;
                default: expected = QString(); break;
                }
                QVERIFY2(text.contains(expected.toHtmlEscaped()), qPrintable(expected + " in " + text));
            }
        }
        QVERIFY2(listed > 0, "no layer of the bunny's card had a refused candidate");
    }

    void lengthsFollowTheUnit()
    {
        TeachingPanel panel;
        panel.setCard(fine);
        const auto& model = *panel.model();
        for (int id = 1; id <= model.layerCount(); ++id) {
            const LayerHold* h = holdOf(fine, model.node(id)->cardLayer);
            if (!h || h->kind != HoldKind::Shelf || !h->shoulder) continue;
            panel.selectLayer(id);
            QVERIFY(panel.holdParagraph().contains(" mm"));
            panel.setLengthUnit(origamic::ui::LengthUnit::Inches);
            QVERIFY2(panel.holdParagraph().contains(QRegularExpression("\\d in\\b")) && !panel.holdParagraph().contains(" mm"),
                     qPrintable(panel.holdParagraph()));
            return;
        }
        QFAIL("no layer on a shelf with a shoulder");
    }

    void screenshot()
    {
        TeachingPanel panel;
        panel.resize(560, 1240);
        panel.setCard(fine);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const auto& model = *panel.model();
        // A layer on a shelf with a shoulder, the one with the most bars to draw.
        int pick = 0;
        std::size_t bars = 0;
        for (int id = 1; id <= model.layerCount(); ++id) {
            const LayerHold* h = holdOf(fine, model.node(id)->cardLayer);
            if (!h || h->kind != HoldKind::Shelf || !h->shoulder) continue;
            panel.selectLayer(id);
            if (panel.linkageDiagram()->view().bars.size() > bars) {
                bars = panel.linkageDiagram()->view().bars.size();
                pick = id;
            }
        }
        QVERIFY(pick > 0);
        panel.selectLayer(pick);
        panel.playMotionBefore();
        QTest::qWait(40);
        QGroupBox* box = nullptr;
        for (auto* g : panel.findChildren<QGroupBox*>())
            if (g->title() == TeachingPanel::tr("Why this layer stands")) box = g;
        QVERIFY(box);
        origamic::test::saveShot(box->grab().toImage(), QStringLiteral("teaching-hold.png"), QStringLiteral(ORIGAMIC_DOCS_IMAGES));
    }
};

QTEST_MAIN(TeachingHoldTest)
#include "TeachingHoldTest.moc"
