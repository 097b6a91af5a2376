#pragma once
// A scene turns its new items into repaints of its views later, from a queued call that also paints
// the window at once (QGraphicsView dispatches its pending update requests). A view whose items are
// all replaced (a new card) would so be painted with the new items by the first paint of the window,
// then again by that call, and each scene's call would paint and flush the whole window. So the items
// are replaced while the view is off its scene, the scene's queued bookkeeping is done before the view
// comes back, and the view, back on it, is drawn once, with the rest of the window, in the next paint.

#include <QCoreApplication>
#include <QEvent>
#include <QGraphicsScene>
#include <QGraphicsView>

namespace origamic::ui {

/// Runs `replaceItems` (which may clear the view's scene and fill it anew) with `view` off its scene.
template <typename ReplaceItems> void replaceSceneItems(QGraphicsView* view, ReplaceItems&& replaceItems)
{
    QGraphicsScene* const scene = view->scene();
    view->setScene(nullptr);
    replaceItems();
    // Twice: processing the new items queues one more call (the scene's update signal), for no view.
    QCoreApplication::sendPostedEvents(scene, QEvent::MetaCall);
    QCoreApplication::sendPostedEvents(scene, QEvent::MetaCall);
    view->setScene(scene);
}

} // namespace origamic::ui
