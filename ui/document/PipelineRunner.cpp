#include "document/PipelineRunner.h"

#include "common/Error.h"
#include "common/Stopwatch.h"
#include "output/CardOutline.h"

#include <QMetaObject>
#include <QPointer>

#include <exception>
#include <new>
#include <thread>

#ifdef __linux__
#include <pthread.h>
#include <unistd.h>
#endif

namespace origamic::ui {

PipelineRunner::PipelineRunner(QObject* parent) : QObject(parent)
{
    settle_.setSingleShot(true);
    settle_.setInterval(settleMs);
    connect(&settle_, &QTimer::timeout, this, &PipelineRunner::settle);
    worker_ = std::thread([this] { loop(); });
}

PipelineRunner::~PipelineRunner()
{
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        pending_.reset();
    }
    kept_ = 0;  // a running stage sees itself stale and the loop ends after it
    wake_.notify_all();
    worker_.join();
}

quint64 PipelineRunner::request(PipelineInput input)
{
    quint64 generation = 0;
    {
        std::lock_guard lock(mutex_);
        generation = ++requested_;
        pending_ = std::move(input);
        pendingGeneration_ = generation;
    }
    // Idle, the worker takes it at once; busy, the run going on is kept while edits keep coming.
    if (busy_ && !dragging_) settle_.start();
    busy_ = true;
    wake_.notify_all();
    return generation;
}

void PipelineRunner::setDragging(bool dragging)
{
    dragging_ = dragging;
    if (dragging) settle_.stop();
    else settle();
}

void PipelineRunner::settle()
{
    std::lock_guard lock(mutex_);
    if (pending_) kept_ = pendingGeneration_;
}

void PipelineRunner::post(std::function<void()> onGuiThread)
{
    QMetaObject::invokeMethod(this, std::move(onGuiThread), Qt::QueuedConnection);
}

void PipelineRunner::loop()
{
#ifdef __linux__
    pthread_setname_np(pthread_self(), workerThreadName);
    workerTid_ = static_cast<long>(gettid());
#endif
    for (;;) {
        PipelineInput input;
        quint64 generation = 0;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
            if (stop_) return;
            input = std::move(*pending_);
            pending_.reset();
            generation = pendingGeneration_;
            kept_ = generation;
        }
        run(input, generation);
    }
}

void PipelineRunner::run(const PipelineInput& input, quint64 generation)
{
    const Revisions& rev = input.revisions;
    PipelineStage from = PipelineStage::Layout;
    if (cacheScene_ != rev.scene) from = PipelineStage::Projection;
    else if (cacheShape_ != rev.shape) from = PipelineStage::Shape;
    // The cut search chose its segments by each cut's card: under other layout parameters it may
    // choose another, and the card must be the one a fresh run of this document makes.
    else if (input.params.shape.searchDepthBands && !sameCutChoice(cacheCutChosenUnder_, input.params)) from = PipelineStage::Shape;
    else if (cacheLayout_ == rev.layout) {
        finish(generation, false);
        return;
    }
    post([this, generation, from] { emit started(generation, from); });

    auto ready = [this, generation](PipelineStage stage) {
        auto result = std::make_shared<const CardResult>(cache_);
        CardPicturesPtr pictures;
        if (stage == PipelineStage::Shape) {  // the canvas's alone: the layout in the cache is not this shape's yet
            cacheSegments_ = segmentPictureOf(cache_.shape, cache_.projection.card);
            auto shape = std::make_shared<CardPictures>();
            shape->segments = cacheSegments_;
            shape->madeOn = std::this_thread::get_id();
            pictures = shape;
        }
        post([this, generation, stage, result, pictures] { emit stageReady(generation, stage, result, pictures); });
    };
    try {
        if (from == PipelineStage::Projection) {
            cacheScene_.reset();
            cacheShape_.reset();
            cacheLayout_.reset();
            cacheSegments_.reset();
            runProjectionStage(*input.scene, input.params, cache_);
            cacheScene_ = rev.scene;
            ready(PipelineStage::Projection);
            if (stale(generation)) return;
        }
        PipelineParams params = input.params;
        params.cancelled = [this, generation] { return stale(generation); };  // a newer edit stops the refinement
        bool laidOut = false;
        if (from <= PipelineStage::Shape) {
            cacheShape_.reset();
            cacheLayout_.reset();
            cacheSegments_.reset();
            input.params.validate();
            // The search makes each cut's card to choose the segments: shape and layout at once.
            laidOut = params.shape.searchDepthBands || params.layers.searchDepthModes;
            if (laidOut)
                runShapeAndLayoutStages(params, cache_, [&](const CardResult& better) {
                    // The best card so far is shown while finer cuts are tried: the window never waits for all.
                    auto shown = std::make_shared<CardResult>(better);
                    if (!shown->layout.sheet.empty()) shown->outline = std::make_shared<const CardOutline>(outlineOf(shown->layout));
                    const CardPicturesPtr pictures = picturesOf(*shown, &input.params.layout, nullptr, teachingShown_);
                    const std::shared_ptr<const CardResult> result = shown;
                    post([this, generation, result, pictures] {
                        emit stageReady(generation, PipelineStage::Shape, result, pictures);
                        emit stageReady(generation, PipelineStage::Layout, result, pictures);
                    });
                });
            else runShapeStageOf(input.params, cache_);
            if (cache_.cancelled) return;
            cacheShape_ = rev.shape;
            cacheCutChosenUnder_ = input.params;
            ready(PipelineStage::Shape);
            if (stale(generation)) return;
        }
        cacheLayout_.reset();
        input.params.validate();
        if (!laidOut) runLayoutStage(params, cache_);
        if (cache_.cancelled) return;
        // Fitting the cut curves is the largest part of drawing a card: done here, not on the GUI thread.
        if (!cache_.layout.sheet.empty()) {
            Stopwatch clock;
            cache_.outline = std::make_shared<const CardOutline>(outlineOf(cache_.layout));
            clock.lap(cache_.times, "outline");
        }
        // The views' pictures too: the GUI thread only swaps them in.
        cachePictures_ = picturesOf(cache_, &input.params.layout, cacheSegments_, teachingShown_);
        cacheLayout_ = rev.layout;
    } catch (const std::exception& e) {
        // The worker's allocation failing says nothing to a user as "std::bad_alloc"; what to lower does.
        const QString message = dynamic_cast<const std::bad_alloc*>(&e)
            ? tr("not enough memory to make this card: use a simplified model, a lower resolution or a smaller card")
            : QString::fromStdString(e.what());
        post([this, generation, message] {
            if (generation != requested_.load()) return;  // the newer request runs next and answers
            busy_ = false;
            lastFinished_ = generation;
            emit failed(generation, message);
        });
        return;
    }
    finish(generation, true);
}

void PipelineRunner::finish(quint64 generation, bool layoutChanged)
{
    auto result = std::make_shared<const CardResult>(cache_);
    const CardPicturesPtr pictures = cachePictures_;
    post([this, generation, result, pictures, layoutChanged] {
        // A run finished while newer edits waited is shown too: during a drag it is all there is to see.
        busy_ = generation != requested_.load();
        lastFinished_ = generation;
        latest_ = result;
        latestPictures_ = pictures;
        if (layoutChanged) emit stageReady(generation, PipelineStage::Layout, result, pictures);
        emit finished(generation, result, pictures);
    });
}

} // namespace origamic::ui
