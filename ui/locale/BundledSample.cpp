#include "locale/BundledSample.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace origamic::ui {

QString bundledSamplePath()
{
    const QString installed = QCoreApplication::applicationDirPath()
        + QStringLiteral("/../share/origamic-studio/models/bunny.obj");
    if (QFileInfo::exists(installed)) return QDir::cleanPath(installed);
    return QStringLiteral(ORIGAMIC_SAMPLE_MODEL);
}

} // namespace origamic::ui
