#include "locale/PrintTexts.h"

#include <QCoreApplication>

namespace origamic::ui {

namespace {
struct PrintedCard {
    Q_DECLARE_TR_FUNCTIONS(PrintedCard)
};
} // namespace

PrintTexts printTexts()
{
    PrintTexts t;
    t.title = PrintedCard::tr("Origamic architecture card").toStdString();
    t.cut = PrintedCard::tr("Cut").toStdString();
    t.mountain = PrintedCard::tr("Mountain fold").toStdString();
    t.valley = PrintedCard::tr("Valley fold").toStdString();
    t.outline = PrintedCard::tr("Sheet border").toStdString();
    //: The label of the PDF's 50 mm scale bar.
    t.scaleBar = PrintedCard::tr("50 mm").toStdString();
    t.instructions = PrintedCard::tr("Cut the solid lines, score and fold the dashed lines, open to 90°.").toStdString();
    t.assemblyTitle = PrintedCard::tr("How to make the card").toStdString();
    //: Caption of the assembly page's picture of the card opened to a right angle.
    t.openedCaption = PrintedCard::tr("Open at 90°").toStdString();
    t.halfOpenCaption = PrintedCard::tr("Half open (45°)").toStdString();
    t.steps = {
        PrintedCard::tr("Cut the solid black lines with a craft knife on a cutting mat; do not cut the dashed lines.")
            .toStdString(),
        PrintedCard::tr("Score every dashed line along a ruler with a blunt point (an empty ballpoint pen).")
            .toStdString(),
        PrintedCard::tr("Fold the valley folds (blue, dashed) towards you.").toStdString(),
        PrintedCard::tr("Fold the mountain folds (red, dash-dot) away from you.").toStdString(),
        PrintedCard::tr("Open the card to 90° and press each layer into place; close it flat to keep it.").toStdString()};
    //: %1 and %2 are the flat sheet's width and height, %3 the folded card's height, each with its unit ("150 mm").
    t.cardSize = PrintedCard::tr("Sheet %1 × %2; folded card %1 × %3.").toStdString();
    t.paperAdvice = PrintedCard::tr("Paper: card stock of 160–220 g/m² (about 60–80 lb cover). Thinner paper sags, "
                                    "thicker paper cracks along the folds.")
                        .toStdString();
    return t;
}

} // namespace origamic::ui
