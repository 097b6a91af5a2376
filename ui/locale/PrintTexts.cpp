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
    return t;
}

} // namespace origamic::ui
