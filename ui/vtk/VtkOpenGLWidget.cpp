#include "vtk/VtkOpenGLWidget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyle.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <cmath>
#include <string>

namespace origamic::ui {

struct VtkOpenGLWidget::Private {
    VtkOpenGLWidget* q;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    // A neutral style from RenderingCore; views install their own (see interactor()).
    vtkNew<vtkInteractorStyle> defaultStyle;
    QMetaObject::Connection contextGone;
    bool glReady = false;      ///< VTK has been initialised on the current Qt context.
    int renders = 0;
    int wheelRemainder = 0;    ///< Qt reports eighths of a degree; VTK wants whole notches.

    explicit Private(VtkOpenGLWidget* owner) : q(owner) {}

    // VTK asks for its context: only switch when needed, since QOpenGLWidget::makeCurrent also
    // rebinds Qt's framebuffer behind VTK's state cache (which froze the picture after one frame).
    void onMakeCurrent(vtkObject*, unsigned long, void*)
    {
        if (q->context() && QOpenGLContext::currentContext() != q->context()) q->makeCurrent();
    }
    void onIsCurrent(vtkObject*, unsigned long, void* callData)
    {
        *static_cast<bool*>(callData) = q->context() && QOpenGLContext::currentContext() == q->context();
    }
    void onSupportsOpenGL(vtkObject*, unsigned long, void* callData)
    {
        *static_cast<int*>(callData) = q->context() ? 1 : 0;
    }
    void onFrame(vtkObject*, unsigned long, void*) { ++renders; }
    // The interactor's style wants a new picture: let Qt schedule it instead of rendering now.
    void onInteractorRender(vtkObject*, unsigned long, void*) { q->update(); }

    int devicePixels(int logical) const
    {
        return static_cast<int>(std::lround(logical * q->devicePixelRatioF()));
    }
    void syncSize()
    {
        const int w = devicePixels(q->width()), h = devicePixels(q->height());
        // UpdateSize resizes the render window too, but only when the interactor's size changed.
        if (interactor->GetSize()[0] != w || interactor->GetSize()[1] != h) interactor->UpdateSize(w, h);
        if (window->GetSize()[0] != w || window->GetSize()[1] != h) window->SetSize(w, h);
    }

    void releaseGL()
    {
        if (!glReady) return;
        q->makeCurrent();
        window->ReleaseGraphicsResources(window);
        window->Finalize();
        q->doneCurrent();
        glReady = false;
    }

    void setPointerInfo(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat)
    {
        const double dpr = q->devicePixelRatioF();
        interactor->SetEventInformationFlipY(static_cast<int>(std::lround(pos.x() * dpr)),
                                             static_cast<int>(std::lround(pos.y() * dpr)),
                                             (mods & Qt::ControlModifier) ? 1 : 0,
                                             (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
        interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
    }
};

namespace {

unsigned long pressEventFor(Qt::MouseButton b)
{
    switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton: return vtkCommand::RightButtonPressEvent;
    default: return vtkCommand::NoEvent;
    }
}

unsigned long releaseEventFor(Qt::MouseButton b)
{
    switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton: return vtkCommand::RightButtonReleaseEvent;
    default: return vtkCommand::NoEvent;
    }
}

// VTK styles match X11 key symbol names; only the keys a style is likely to use are mapped.
std::string keySym(const QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_Return: return "Return";
    case Qt::Key_Enter: return "KP_Enter";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Delete: return "Delete";
    case Qt::Key_Backspace: return "BackSpace";
    case Qt::Key_Tab: return "Tab";
    case Qt::Key_Space: return "space";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    default: break;
    }
    const QString text = e->text();
    return text.isEmpty() ? std::string() : text.toStdString();
}

} // namespace

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent), d(std::make_unique<Private>(this))
{
    setFormat(defaultFormat());
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // VTK styles also react to plain hovering

    d->renderer->SetBackground(1, 1, 1);
    d->renderer->SetBackgroundAlpha(1.0);
    d->window->AddRenderer(d->renderer);
    d->window->SetOwnContext(false);            // Qt creates and destroys the context
    d->window->SetMultiSamples(0);              // the widget's framebuffer is single-sampled
    d->window->SetForceMaximumHardwareLineWidth(1);  // core profiles may report none; avoids a GL query
    d->window->SetReadyForRendering(false);     // only inside paintGL is Qt's framebuffer bound
    d->window->SetFrameBlitModeToNoBlit();      // paintGL blits into Qt's framebuffer itself
    d->window->SetIsCurrent(false);

    d->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, d.get(), &Private::onMakeCurrent);
    d->window->AddObserver(vtkCommand::WindowIsCurrentEvent, d.get(), &Private::onIsCurrent);
    d->window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, d.get(), &Private::onSupportsOpenGL);
    d->window->AddObserver(vtkCommand::WindowFrameEvent, d.get(), &Private::onFrame);

    d->interactor->SetRenderWindow(d->window);
    d->interactor->SetInteractorStyle(d->defaultStyle);
    d->interactor->SetEnableRender(false);  // renders happen in paintGL; see onInteractorRender
    d->interactor->AddObserver(vtkCommand::RenderEvent, d.get(), &Private::onInteractorRender);
    d->interactor->Initialize();
}

VtkOpenGLWidget::~VtkOpenGLWidget()
{
    // The context outlives this subclass (QOpenGLWidget frees it later), so free VTK's GL objects now.
    QObject::disconnect(d->contextGone);
    d->releaseGL();
    d->window->RemoveAllObservers();
    d->interactor->RemoveAllObservers();
}

QSurfaceFormat VtkOpenGLWidget::defaultFormat()
{
    QSurfaceFormat f;
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 2);  // VTK 9's OpenGL2 backend needs 3.2 core
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setRedBufferSize(8);
    f.setGreenBufferSize(8);
    f.setBlueBufferSize(8);
    f.setAlphaBufferSize(8);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    f.setSamples(0);
    f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    return f;
}

vtkRenderer* VtkOpenGLWidget::renderer() const { return d->renderer; }
vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return d->window; }
vtkGenericRenderWindowInteractor* VtkOpenGLWidget::interactor() const { return d->interactor; }
int VtkOpenGLWidget::renderCount() const { return d->renders; }

QImage VtkOpenGLWidget::grabScene() { return grabFramebuffer(); }

void VtkOpenGLWidget::requestRender() { update(); }

void VtkOpenGLWidget::initializeGL()
{
    // A reparented widget gets a new context: drop VTK's objects of the old one first.
    QObject::disconnect(d->contextGone);
    d->contextGone = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { d->releaseGL(); });
    d->syncSize();
    d->window->OpenGLInitContext();  // Qt made its context current before calling initializeGL
    d->glReady = true;
}

void VtkOpenGLWidget::resizeGL(int, int) { d->syncSize(); }

void VtkOpenGLWidget::paintGL()
{
    if (!d->glReady) return;
    d->syncSize();
    const int w = d->window->GetSize()[0], h = d->window->GetSize()[1];
    vtkOpenGLState* state = d->window->GetState();

    // Qt touched GL behind VTK's cache: re-read it, and keep Qt's state to restore afterwards.
    state->Reset();
    state->Push();
    d->window->SetReadyForRendering(true);
    d->window->Render();
    d->window->SetReadyForRendering(false);

    // Copy VTK's resolved picture into the framebuffer Qt composes (it differs from VTK's own).
    state->PushFramebufferBindings();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    state->vtkglViewport(0, 0, w, h);
    state->vtkglScissor(0, 0, w, h);
    state->vtkglDisable(GL_SCISSOR_TEST);
    d->window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->PopFramebufferBindings();
    state->Pop();
}

bool VtkOpenGLWidget::event(QEvent* e)
{
    switch (e->type()) {
    case QEvent::Enter:
        d->interactor->InvokeEvent(vtkCommand::EnterEvent);
        break;
    case QEvent::Leave:
        d->interactor->InvokeEvent(vtkCommand::LeaveEvent);
        break;
    default: break;
    }
    return QOpenGLWidget::event(e);
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* e)
{
    const unsigned long id = pressEventFor(e->button());
    if (id == vtkCommand::NoEvent) return QOpenGLWidget::mousePressEvent(e);
    d->setPointerInfo(e->position(), e->modifiers(), 0);
    d->interactor->InvokeEvent(id);
    e->accept();
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* e)
{
    const unsigned long id = pressEventFor(e->button());
    if (id == vtkCommand::NoEvent) return QOpenGLWidget::mouseDoubleClickEvent(e);
    d->setPointerInfo(e->position(), e->modifiers(), 1);  // VTK marks double clicks by repeat = 1
    d->interactor->InvokeEvent(id);
    e->accept();
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* e)
{
    const unsigned long id = releaseEventFor(e->button());
    if (id == vtkCommand::NoEvent) return QOpenGLWidget::mouseReleaseEvent(e);
    d->setPointerInfo(e->position(), e->modifiers(), 0);
    d->interactor->InvokeEvent(id);
    e->accept();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* e)
{
    d->setPointerInfo(e->position(), e->modifiers(), 0);
    d->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    e->accept();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* e)
{
    d->setPointerInfo(e->position(), e->modifiers(), 0);
    d->wheelRemainder += e->angleDelta().y();
    // Touchpads send small steps; emit one VTK notch per 120 units, like a mouse wheel click.
    while (d->wheelRemainder >= 120) {
        d->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
        d->wheelRemainder -= 120;
    }
    while (d->wheelRemainder <= -120) {
        d->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
        d->wheelRemainder += 120;
    }
    e->accept();
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* e)
{
    const std::string sym = keySym(e);
    const QString text = e->text();
    const char code = text.size() == 1 && text[0].unicode() < 128 ? static_cast<char>(text[0].unicode()) : '\0';
    d->interactor->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, code,
                                          e->isAutoRepeat() ? 1 : 0, sym.empty() ? nullptr : sym.c_str());
    d->interactor->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
    d->interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    d->interactor->InvokeEvent(vtkCommand::CharEvent);
    e->accept();
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* e)
{
    const std::string sym = keySym(e);
    const QString text = e->text();
    const char code = text.size() == 1 && text[0].unicode() < 128 ? static_cast<char>(text[0].unicode()) : '\0';
    d->interactor->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, code,
                                          e->isAutoRepeat() ? 1 : 0, sym.empty() ? nullptr : sym.c_str());
    d->interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
    e->accept();
}

} // namespace origamic::ui
