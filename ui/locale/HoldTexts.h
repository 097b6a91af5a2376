#pragma once
// What holds a layer of the card (core/refinement's LayerHold) in the current language: one place
// for the command line and the studio's teaching panel, so a translator translates it once.

#include "refinement/Refinement.h"

#include <QString>

namespace origamic::ui {

/// "stands on the shelf of layer 2, re-ranked from 1 to 2 (depth error 6.0 mm)"
QString holdText(const LayerHold& hold);

} // namespace origamic::ui
