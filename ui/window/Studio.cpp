#include "window/Studio.h"

#include "locale/Language.h"
#include "window/MainWindow.h"

namespace origamic::ui {

Studio::Studio(QObject* parent) : QObject(parent) { buildWindow(); }

Studio::~Studio() { delete window_; }

void Studio::buildWindow()
{
    window_ = new MainWindow(&document_, &runner_);
    connect(window_, &MainWindow::languageChangeRequested, this, [this](const QString& code) {
        // Not from inside the old window's slot: it is about to be deleted.
        QMetaObject::invokeMethod(this, [this, code] { switchLanguage(code); }, Qt::QueuedConnection);
    });
}

void Studio::switchLanguage(const QString& code)
{
    if (!applyLanguage(code)) return;
    QByteArray geometry, state;
    bool visible = false;
    if (window_) {
        geometry = window_->saveGeometry();
        state = window_->saveState();
        visible = window_->isVisible();
        delete window_;
    }
    buildWindow();
    if (!geometry.isEmpty()) {
        window_->restoreGeometry(geometry);
        window_->restoreState(state);
    }
    if (visible) window_->show();
    emit windowRebuilt(window_);
}

} // namespace origamic::ui
