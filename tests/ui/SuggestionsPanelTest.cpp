// The Suggestions dock: Suggest fills it with scored cards and a full progress bar, Cancel stops the
// search, and clicking a suggestion applies its parameters as one undo step that undo takes back.
#include "TestPaths.h"
#include "document/StudioDocument.h"
#include "views/SuggestionsPanel.h"

#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace origamic;
using namespace origamic::ui;

class SuggestionsPanelTest : public QObject {
    Q_OBJECT

    StudioDocument* bunnyDocument()
    {
        auto* doc = new StudioDocument(this);
        PipelineParams params;
        params.card.pxPerMm = 2;  // quick, still several layers
        std::vector<ModelEntry> models;
        models.push_back(loadModelFile(QString::fromStdString(test::sampleModel().string())));
        doc->reset(std::move(models), params, QString());
        return doc;
    }

private slots:
    void suggestFillsTheListAndApplyingIsOneUndoStep()
    {
        StudioDocument* doc = bunnyDocument();
        SuggestionsPanel panel(doc);
        panel.setSearch(6, 2, 2);
        panel.show();
        QSignalSpy finished(&panel, &SuggestionsPanel::searchFinished);
        panel.findChild<QPushButton*>(QStringLiteral("suggestButton"))->click();
        QVERIFY(panel.searching());
        QVERIFY(!panel.findChild<QPushButton*>(QStringLiteral("suggestButton"))->isEnabled());
        QVERIFY(finished.wait(300000));
        QCOMPARE(finished.first().first().toBool(), false);
        QVERIFY(panel.suggestionCount() >= 1);
        const auto* list = panel.findChild<QListWidget*>(QStringLiteral("suggestionList"));
        QCOMPARE(list->count(), panel.suggestionCount());
        QVERIFY(list->item(0)->text().contains(QStringLiteral("score")));
        QVERIFY(!list->item(0)->icon().isNull());
        // Each picture: the layout on the left, the card popped up at 90° on the right (core's
        // pose drawn by cairo), so the right part holds the card's panels, not white paper alone.
        const QImage picture = panel.picture(0);
        QCOMPARE(picture.height(), SuggestionsPanel::kPictureHeight);
        const int poseLeft = picture.width() - SuggestionsPanel::kPictureHeight * 4 / 3;
        QVERIFY(poseLeft > 20);
        int inked = 0;
        for (int y = 0; y < picture.height(); ++y)
            for (int x = poseLeft; x < picture.width(); ++x) inked += (picture.pixel(x, y) & 0xFFFFFFu) != 0xFFFFFFu;
        QVERIFY2(inked > picture.height() * 10, qPrintable(QString::number(inked)));
        if (const QString dir = qEnvironmentVariable("ORIGAMIC_UI_SCREENSHOT_DIR"); !dir.isEmpty())
            picture.save(dir + QStringLiteral("/suggestion-picture.png"));
        const auto* bar = panel.findChild<QProgressBar*>(QStringLiteral("suggestProgress"));
        QCOMPARE(bar->value(), bar->maximum());

        // The current card beside them: the first candidate is the document's own parameters.
        const CardResult current = generateCard(*doc->input().scene, doc->params());
        panel.setCurrentCard(current);
        const auto* currentText = panel.findChild<QLabel*>(QStringLiteral("currentCardText"));
        QVERIFY2(currentText->text().contains(QString::number(scoreCard(current).total, 'f', 2)), qPrintable(currentText->text()));
        QVERIFY(!panel.findChild<QLabel*>(QStringLiteral("currentCardPicture"))->pixmap().isNull());

        // Pick the suggestion whose parameters differ most visibly from the document's: its light.
        const Suggestion& s = panel.suggestion(0);
        const Vec3 before = doc->params().shape.light;
        const Placement placementBefore = doc->models().front().placement;
        const int steps = doc->undoStack()->count();
        panel.applySuggestion(0);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QCOMPARE(doc->params().shape.light.x, s.candidate.light.x);
        QCOMPARE(doc->params().shape.k, s.candidate.k);
        QCOMPARE(doc->params().layers.kappaMm, s.candidate.kappaMm);
        QVERIFY(doc->params().layers.mode == s.candidate.mode);
        QCOMPARE(doc->models().front().placement.rotationDeg.y, placementBefore.rotationDeg.y + s.candidate.turnDeg);
        doc->undoStack()->undo();
        QCOMPARE(doc->params().shape.light.x, before.x);
        QCOMPARE(doc->params().shape.light.z, before.z);
        QCOMPARE(doc->models().front().placement.rotationDeg.y, placementBefore.rotationDeg.y);
    }

    void cancelStopsTheSearch()
    {
        StudioDocument* doc = bunnyDocument();
        SuggestionsPanel panel(doc);
        panel.setSearch(48, 6, 6);
        QSignalSpy finished(&panel, &SuggestionsPanel::searchFinished);
        panel.startSearch();
        panel.findChild<QPushButton*>(QStringLiteral("cancelSuggestButton"))->click();
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.first().first().toBool(), true);
        QVERIFY(!panel.searching());
        QVERIFY(panel.findChild<QPushButton*>(QStringLiteral("suggestButton"))->isEnabled());
        QCOMPARE(panel.suggestionCount(), 0);
    }

    void closingDuringASearchJoinsTheWorker()
    {
        StudioDocument* doc = bunnyDocument();
        auto* panel = new SuggestionsPanel(doc);
        panel->startSearch();
        delete panel;  // must neither hang nor crash: the worker stops and its events die with the panel
        QCoreApplication::processEvents();
        QVERIFY(true);
    }
};

QTEST_MAIN(SuggestionsPanelTest)
#include "SuggestionsPanelTest.moc"
