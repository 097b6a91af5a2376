#pragma once
// For the GUI tests: a MainWindow prompt that answers every question itself and keeps what was asked.

#include "window/MainWindow.h"

#include <QStringList>

namespace origamic::test {

/// Records each message as "title: text" in `reports` (which must outlive the window) and answers `answer`.
inline ui::MainWindow::Prompt recordReports(QStringList& reports, QMessageBox::StandardButton answer = QMessageBox::Ok)
{
    return [&reports, answer](const QString& title, const QString& text, QMessageBox::StandardButtons) {
        reports << title + QStringLiteral(": ") + text;
        return answer;
    };
}

} // namespace origamic::test
