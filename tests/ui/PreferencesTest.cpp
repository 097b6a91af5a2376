// File › Preferences: the PDF paper offers A5 (and the export uses it), and lengths show in millimetres
// or inches, by the locale's measurement system unless the user chose; inches in the fields still edit
// the document in mm.

#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"
#include "locale/Lengths.h"
#include "views/ParametersPanel.h"
#include "window/MainWindow.h"
#include "window/SettingsKeys.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <functional>

using namespace origamic::ui;

class PreferencesTest : public QObject {
    Q_OBJECT

    StudioDocument* doc = nullptr;
    PipelineRunner* runner = nullptr;
    MainWindow* window = nullptr;

    QDoubleSpinBox* spin(const QString& name) const { return window->findChild<QDoubleSpinBox*>(name); }

    /// Opens Preferences, lets `choose` set the dialog's fields, and presses OK; false when no dialog came.
    bool inPreferences(const std::function<void(QDialog*)>& choose)
    {
        auto* action = window->findChild<QAction*>(QStringLiteral("actionPreferences"));
        if (!action) return false;
        bool seen = false;
        QTimer::singleShot(0, this, [&] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (!dialog) return;
            seen = true;
            choose(dialog);
            dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        });
        action->trigger();
        return seen;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("OrigamicTest"));
        QCoreApplication::setApplicationName(QStringLiteral("Origamic Studio Preferences Test"));
        QSettings().clear();
        QLocale::setDefault(QLocale(QStringLiteral("de_DE")));  // a metric region, whatever the machine's
        doc = new StudioDocument;
        runner = new PipelineRunner;
        window = new MainWindow(doc, runner);
        window->setPrompt([](const QString&, const QString&, QMessageBox::StandardButtons) { return QMessageBox::Ok; });
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
    }

    void theLocaleSetsTheUnitUnlessChosen()
    {
        QCOMPARE(lengthUnitOf(QLocale(QStringLiteral("en_US"))), LengthUnit::Inches);
        QCOMPARE(lengthUnitOf(QLocale(QStringLiteral("de_DE"))), LengthUnit::Millimetres);
        QCOMPARE(lengthUnitOf(QLocale(QStringLiteral("zh_CN"))), LengthUnit::Millimetres);
        QCOMPARE(lengthUnitFor(QStringLiteral("system"), QLocale(QStringLiteral("en_US"))), LengthUnit::Inches);
        QCOMPARE(lengthUnitFor(QStringLiteral("mm"), QLocale(QStringLiteral("en_US"))), LengthUnit::Millimetres);
        QCOMPARE(lengthUnitFor(QStringLiteral("in"), QLocale(QStringLiteral("zh_TW"))), LengthUnit::Inches);
        QCOMPARE(fromMm(25.4, LengthUnit::Inches), 1.0);
        QCOMPARE(toMm(6, LengthUnit::Inches), 152.4);
        // Nothing chosen, a metric default locale: the window opened in millimetres.
        QCOMPARE(window->lengthUnit(), LengthUnit::Millimetres);
        QCOMPARE(spin(QStringLiteral("param-card-width"))->suffix(), QStringLiteral(" mm"));
        QCOMPARE(spin(QStringLiteral("param-card-width"))->value(), 150.0);
    }

    void preferencesOfferA5AndSwitchToInches()
    {
        QStringList papers;
        const bool opened = inPreferences([&](QDialog* dialog) {
            auto* paper = dialog->findChild<QComboBox*>(QStringLiteral("preferencesPaper"));
            auto* unit = dialog->findChild<QComboBox*>(QStringLiteral("preferencesLengthUnit"));
            if (!paper || !unit) return;
            for (int i = 0; i < paper->count(); ++i) papers << paper->itemData(i).toString();
            paper->setCurrentIndex(paper->findData(QStringLiteral("A5")));
            unit->setCurrentIndex(unit->findData(QStringLiteral("in")));
        });
        QVERIFY(opened);
        QCOMPARE(papers, QStringList({QStringLiteral("A4"), QStringLiteral("Letter"), QStringLiteral("A5")}));
        QCOMPARE(QSettings().value(settings::paperSize).toString(), QStringLiteral("A5"));
        QCOMPARE(QSettings().value(settings::lengthUnit).toString(), QStringLiteral("in"));
        QCOMPARE(window->lengthUnit(), LengthUnit::Inches);

        QDoubleSpinBox* width = spin(QStringLiteral("param-card-width"));
        QCOMPARE(width->suffix(), QStringLiteral(" in"));
        QCOMPARE(width->value(), 5.91);  // 150 mm
        QVERIFY(spin(QStringLiteral("param-min-layer-area")));
        QCOMPARE(spin(QStringLiteral("param-min-layer-area"))->suffix(), QStringLiteral(" in²"));
        QCOMPARE(spin(QStringLiteral("offset-x"))->suffix(), QStringLiteral(" in"));
        // Six inches typed in is 152.4 mm in the document.
        QSignalSpy edits(window->parametersPanel(), &ParametersPanel::parameterEdited);
        width->setValue(6);
        QCOMPARE(edits.count(), 1);
        QCOMPARE(edits.front().at(1).toDouble(), 152.4);
        QTRY_COMPARE(doc->params().card.widthMm, 152.4);
    }

    void systemFollowsTheLocaleAgain()
    {
        QLocale::setDefault(QLocale(QStringLiteral("en_US")));
        QString systemItem;
        QVERIFY(inPreferences([&](QDialog* dialog) {
            auto* unit = dialog->findChild<QComboBox*>(QStringLiteral("preferencesLengthUnit"));
            if (!unit) return;
            unit->setCurrentIndex(unit->findData(QStringLiteral("system")));
            systemItem = unit->currentText();
        }));
        QVERIFY2(systemItem.contains(QStringLiteral("(in)")), qPrintable(systemItem));
        QCOMPARE(window->lengthUnit(), LengthUnit::Inches);
        QLocale::setDefault(QLocale(QStringLiteral("de_DE")));
        QVERIFY(inPreferences([](QDialog*) {}));  // OK unchanged: "system" now means mm
        QCOMPARE(window->lengthUnit(), LengthUnit::Millimetres);
        QCOMPARE(spin(QStringLiteral("param-card-width"))->suffix(), QStringLiteral(" mm"));
        QCOMPARE(spin(QStringLiteral("param-card-width"))->value(), 152.0);  // whole mm, as the field has always shown
    }

    void cleanupTestCase()
    {
        doc->undoStack()->setClean();
        window->close();
        delete window;
        delete runner;
        delete doc;
    }
};

QTEST_MAIN(PreferencesTest)
#include "PreferencesTest.moc"
