#pragma once
// The printed card's words (PDF legend, scale bar, instructions) in the current language: one place
// for the command line and the studio, so a translator translates them once.

#include "output/Export.h"

namespace origamic::ui {

PrintTexts printTexts();

} // namespace origamic::ui
