#pragma once
// A QOpenGLWidget hosting a VTK render window. Debian's VTK Qt module targets Qt 5, so this bridge
// replaces QVTKOpenGLNativeWidget: VTK draws with the widget's context into its own framebuffer,
// which paintGL blits into the widget's framebuffer. VTK types are only forward-declared here.

#include <QImage>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;

namespace origamic::ui {

class VtkOpenGLWidget : public QOpenGLWidget {
    Q_OBJECT

public:
    explicit VtkOpenGLWidget(QWidget* parent = nullptr);
    ~VtkOpenGLWidget() override;

    /// The format VTK needs (OpenGL 3.2 core, depth, no multisampling). The constructor sets it on
    /// the widget; applications may also pass it to QSurfaceFormat::setDefaultFormat before QApplication.
    static QSurfaceFormat defaultFormat();

    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    /// Receives the forwarded Qt input; set an interactor style on it to change what the mouse does.
    vtkGenericRenderWindowInteractor* interactor() const;

    /// Renders the scene now and returns the widget's framebuffer (device pixels).
    QImage grabScene();

    /// Number of frames VTK has drawn so far (diagnostics and tests).
    int renderCount() const;

public slots:
    /// Schedules a repaint; VTK renders inside the next paintGL. Calling renderWindow()->Render()
    /// directly does nothing outside paintGL, because only there is Qt's framebuffer ready.
    void requestRender();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

    bool event(QEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void keyReleaseEvent(QKeyEvent* e) override;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace origamic::ui
