#include "locale/HoldTexts.h"

#include <QCoreApplication>

namespace origamic::ui {

namespace {
struct Holds {
    Q_DECLARE_TR_FUNCTIONS(Holds)
};
} // namespace

QString holdText(const LayerHold& h)
{
    QString s;
    switch (h.kind) {
    case HoldKind::Ground: s = Holds::tr("stands on the ground"); break;
    case HoldKind::GroundStrip: s = Holds::tr("stands on the ground by a strip of its own"); break;
    case HoldKind::SupportStrip:
        s = Holds::tr("stands on the ground by a support strip hiding %1 mm² of a deeper layer").arg(h.hiddenMm2, 0, 'f', 1);
        break;
    case HoldKind::Shelf:
        s = h.shoulder ? Holds::tr("stands on the shelf of layer %1").arg(h.onLayer)
                       : Holds::tr("stands on the shelf of layer %1, which has no shoulder").arg(h.onLayer);
        break;
    case HoldKind::Connections: s = Holds::tr("held by its connections to rigid patches"); break;
    case HoldKind::Unheld: s = Holds::tr("nothing holds it"); break;
    case HoldKind::Hidden: s = Holds::tr("has no patch on the sheet: layers in front took all of its area"); break;
    }
    if (h.rank != h.measuredRank)
        s += Holds::tr(", re-ranked from %1 to %2 (depth error %3 mm)").arg(h.measuredRank).arg(h.rank).arg(h.depthErrorMm, 0, 'f', 1);
    return s;
}

} // namespace origamic::ui
