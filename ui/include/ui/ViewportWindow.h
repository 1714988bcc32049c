#pragma once
// The native OpenGL surface of the viewport: a QOpenGLWindow shown inside ViewportWidget with
// QWidget::createWindowContainer. It only hosts the context and passes everything to its
// ViewportWidget, which does the drawing and the interaction.
//
// Why a window and not a QOpenGLWidget: a QOpenGLWidget makes Qt compose the whole top-level
// window through OpenGL on every repaint of any widget in it. With software OpenGL (Mesa's
// llvmpipe: no GPU, VMs, remote desktops) that composition costs 35 ms per repaint at idle and
// up to 300 ms while the renderer runs, so each move of a transfer-function point stalled the
// event loop. A native child window keeps the rest of the window on the raster backing store
// (under 1 ms per repaint) and presents the 3D view on its own.

#include <QOpenGLWindow>

namespace diaphane::ui {

class ViewportWidget;

class ViewportWindow : public QOpenGLWindow {
    Q_OBJECT
public:
    explicit ViewportWindow(ViewportWidget* owner);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    /// Mouse, wheel and drag-and-drop go to the widget (and drops on to the main window).
    bool event(QEvent* event) override;

private:
    ViewportWidget* owner_;
};

}  // namespace diaphane::ui
