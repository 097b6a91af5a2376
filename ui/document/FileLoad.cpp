#include "document/FileLoad.h"

#include <QPromise>
#include <QThreadPool>

#include <memory>
#include <new>

namespace origamic::ui {

namespace {

constexpr int progressSteps = 1000;

/// On the worker thread: reads the file, turning every way it can end into an outcome.
LoadOutcome read(const QString& path, bool project, QPromise<LoadOutcome>& promise)
{
    const LoadProgress progress = [&promise](double done) {
        promise.setProgressValue(static_cast<int>(done * progressSteps));
        return !promise.isCanceled();
    };
    LoadOutcome outcome;
    try {
        if (project) outcome.contents = readProject(path);  // the project reader does not report progress
        else outcome.contents.models.push_back(loadModelFile(path, progress));
        outcome.status = LoadOutcome::Status::Loaded;
    } catch (const LoadCancelled&) {
        outcome.status = LoadOutcome::Status::Cancelled;
    } catch (const std::bad_alloc&) {
        outcome.status = LoadOutcome::Status::OutOfMemory;  // loadMesh names its own; this is anything around it
    } catch (const std::exception& e) {
        outcome.status = LoadOutcome::Status::Failed;
        outcome.error = QString::fromStdString(e.what());
    }
    return outcome;
}

} // namespace

FileLoad::FileLoad(const QString& path, bool projects, QObject* parent) : QObject(parent), path_(path)
{
    const bool project = projects && path.endsWith(QLatin1String(".oaproj"), Qt::CaseInsensitive);
    auto promise = std::make_shared<QPromise<LoadOutcome>>();
    future_ = promise->future();
    connect(&watcher_, &QFutureWatcherBase::progressValueChanged, this,
            [this](int value) {
                if (!done_) emit progress(static_cast<double>(value) / progressSteps);
            });
    connect(&watcher_, &QFutureWatcherBase::finished, this, [this] {
        if (done_) return;  // cancelled already
        finish(future_.resultCount() > 0 ? future_.takeResult() : LoadOutcome{});
    });
    watcher_.setFuture(future_);
    // The worker holds the promise, not this object: a cancelled load may outlive its FileLoad.
    QThreadPool::globalInstance()->start([promise, path, project] {
        promise->start();
        promise->setProgressRange(0, progressSteps);
        promise->addResult(read(path, project, *promise));
        promise->finish();
    });
}

FileLoad::~FileLoad()
{
    if (!done_) future_.cancel();
}

void FileLoad::cancel()
{
    if (done_) return;
    future_.cancel();
    finish(LoadOutcome{});
}

LoadOutcome FileLoad::takeOutcome() { return std::move(outcome_); }

void FileLoad::finish(LoadOutcome outcome)
{
    done_ = true;
    outcome_ = std::move(outcome);
    emit finished();
}

} // namespace origamic::ui
