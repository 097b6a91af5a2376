#pragma once
// Where the bundled sample model is: next to an installed binary (bin/../share/origamic-studio) first,
// then in the source tree the binary was built from.

#include <QString>

namespace origamic::ui {

QString bundledSamplePath();

} // namespace origamic::ui
