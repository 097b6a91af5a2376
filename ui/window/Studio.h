#pragma once
// The running studio: one document, one pipeline runner and the main window over them. A language
// change rebuilds the window, so every text is made again in the new language, while the document,
// its undo history, the last result and the dock arrangement carry over — no restart.

#include "document/PipelineRunner.h"
#include "document/StudioDocument.h"

#include <QObject>
#include <QPointer>

namespace origamic::ui {

class MainWindow;

class Studio : public QObject {
    Q_OBJECT
public:
    explicit Studio(QObject* parent = nullptr);
    ~Studio() override;

    StudioDocument* document() { return &document_; }
    PipelineRunner* runner() { return &runner_; }
    MainWindow* window() const { return window_; }

    /// Applies `code` ("" English, "zh_CN", "zh_TW") and rebuilds the window in it.
    void switchLanguage(const QString& code);

signals:
    /// A new window replaced the old one (after a language change).
    void windowRebuilt(origamic::ui::MainWindow* window);

private:
    void buildWindow();

    StudioDocument document_;
    PipelineRunner runner_;
    QPointer<MainWindow> window_;
};

} // namespace origamic::ui
