#pragma once
// A model or project file read on a worker thread, so the window keeps painting while a big mesh
// loads: the reader's progress, Cancel, and the result handed back on the GUI thread. Nothing here
// touches the document; the window applies the result (an import as one undo step).

#include "document/ProjectFile.h"

#include <QFuture>
#include <QFutureWatcher>
#include <QObject>
#include <QString>

namespace origamic::ui {

/// How a load ended.
struct LoadOutcome {
    enum class Status { Loaded, Failed, OutOfMemory, Cancelled };
    Status status = Status::Cancelled;
    ProjectContents contents;  ///< Loaded: a project's, or a model's (one model, no parameters).
    QString error;             ///< Failed: what the reader said; it names the file.
};

class FileLoad : public QObject {
    Q_OBJECT
public:
    /// Starts reading `path` on the thread pool at once: as a project when `projects` allows and the
    /// name ends in .oaproj, else as a model.
    FileLoad(const QString& path, bool projects, QObject* parent = nullptr);
    /// Cancels a load still running.
    ~FileLoad() override;

    const QString& path() const { return path_; }
    bool isFinished() const { return done_; }
    /// Abandons the load at once: finished() follows with a Cancelled outcome. The worker stops at the
    /// reader's next progress report and its result is dropped.
    void cancel();
    /// After finished(): how it ended (once; the contents are moved out).
    LoadOutcome takeOutcome();

signals:
    /// How far the reader has come, 0 to 1 (never emitted by readers that do not report).
    void progress(double done);
    /// On the GUI thread, once: loaded, failed or cancelled.
    void finished();

private:
    void finish(LoadOutcome outcome);

    QString path_;
    QFuture<LoadOutcome> future_;
    QFutureWatcher<LoadOutcome> watcher_;
    LoadOutcome outcome_;
    bool done_ = false;
};

} // namespace origamic::ui
