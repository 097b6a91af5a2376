#pragma once
// Runs the pipeline in a worker thread. Each request starts from the first stage whose inputs
// changed (by the document's revisions) and keeps earlier stages. Requests coalesce: while a run is
// going only the newest request waits, and the running one is finished and shown while a drag lasts
// or edits keep coming; once the drag ends or the edits stop (settleMs) it stops at its next stage
// boundary for the newest. Results arrive on the GUI thread, stage by stage, each with the views'
// pictures of it made in the worker (views/CardPictures.h): the GUI thread only swaps them in.

#include "document/StudioDocument.h"
#include "views/CardPictures.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace origamic::ui {

using CardResultPtr = std::shared_ptr<const CardResult>;

class PipelineRunner : public QObject {
    Q_OBJECT
public:
    explicit PipelineRunner(QObject* parent = nullptr);
    ~PipelineRunner() override;

    /// The worker thread's name (Linux), so a debugger or top tells it from VTK's and Qt's threads; the
    /// thread pools it starts inherit it.
    static constexpr char workerThreadName[] = "origamic-run";
    /// The worker's kernel thread id (Linux; 0 until it has started), so a test can see it end with the runner.
    long workerThreadId() const { return workerTid_.load(); }

    /// A stream of edits (a drag's steps) quiet this long has ended: a run of an older value is then
    /// stopped for the newest instead of finished.
    static constexpr int settleMs = 150;

    /// Queues a run; returns its generation. Only the newest queued request runs.
    quint64 request(PipelineInput input);
    /// While a mouse drag lasts the run going on is finished however long it takes (the user sees it);
    /// when the drag ends a run of an older value stops for the newest.
    void setDragging(bool dragging);
    /// While the teaching panel is shown the worker makes its pictures too (CardPictures::teaching).
    void setTeachingShown(bool shown) { teachingShown_ = shown; }
    bool isBusy() const { return busy_; }
    quint64 lastFinished() const { return lastFinished_; }
    /// The newest complete result, null before the first run finishes.
    CardResultPtr latest() const { return latest_; }
    /// Its pictures, made in the worker with it.
    CardPicturesPtr latestPictures() const { return latestPictures_; }

signals:
    void started(quint64 generation, origamic::PipelineStage from);
    /// `stage` and all before it are final in `result`; later stages are still empty. `pictures` are the
    /// views' pictures of it made in the worker: the segments' from the shape stage on, all from the layout
    /// stage on; null for the projection stage.
    void stageReady(quint64 generation, origamic::PipelineStage stage, origamic::ui::CardResultPtr result,
                    origamic::ui::CardPicturesPtr pictures);
    void finished(quint64 generation, origamic::ui::CardResultPtr result, origamic::ui::CardPicturesPtr pictures);
    /// A parameter or input error stopped the run; `message` says which and why.
    void failed(quint64 generation, const QString& message);

private:
    void loop();
    void run(const PipelineInput& input, quint64 generation);
    bool stale(quint64 generation) const { return kept_.load() != generation; }
    /// The edits have settled: a run older than the newest request stops.
    void settle();
    void post(std::function<void()> onGuiThread);
    /// Hands the cache to the GUI thread as the run's result; `layoutChanged` also reports the stage.
    void finish(quint64 generation, bool layoutChanged);

    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<PipelineInput> pending_;
    quint64 pendingGeneration_ = 0;
    bool stop_ = false;
    std::atomic<quint64> requested_{0};  ///< The newest request.
    std::atomic<quint64> kept_{0};       ///< The run the worker goes on with; any other stops.
    std::atomic<long> workerTid_{0};
    std::atomic<bool> teachingShown_{false};
    std::thread worker_;

    // Worker-thread cache: the stages kept between runs and the revisions they were made from.
    CardResult cache_;
    std::optional<quint64> cacheScene_, cacheShape_, cacheLayout_;
    /// The parameters the cached shape stage's cut search judged its cuts' cards by.
    PipelineParams cacheCutChosenUnder_;
    std::shared_ptr<const SegmentPicture> cacheSegments_;  ///< The canvas's picture of the cached shape stage.
    CardPicturesPtr cachePictures_;                         ///< The pictures of the cached layout stage.

    // GUI-thread state.
    QTimer settle_;
    bool dragging_ = false;
    bool busy_ = false;
    quint64 lastFinished_ = 0;
    CardResultPtr latest_;
    CardPicturesPtr latestPictures_;
};

} // namespace origamic::ui
