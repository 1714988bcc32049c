#include "ui/ViewportWindow.h"

#include <QCoreApplication>
#include <QDropEvent>

#include "ui/ViewportWidget.h"

namespace diaphane::ui {

ViewportWindow::ViewportWindow(ViewportWidget* owner) : owner_(owner) {
    // Keyboard focus stays with the main window, so its shortcuts keep working over the view.
    setFlag(Qt::WindowDoesNotAcceptFocus);
}

void ViewportWindow::initializeGL() { owner_->initializeGl(); }
void ViewportWindow::paintGL() { owner_->paintGl(); }
void ViewportWindow::resizeGL(int w, int h) { owner_->resizeGl(w, h); }

bool ViewportWindow::event(QEvent* event) {
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
            // The container covers the widget exactly: window and widget coordinates agree.
            return QCoreApplication::sendEvent(owner_, event);
        case QEvent::DragEnter:
        case QEvent::DragMove:
        case QEvent::DragLeave:
        case QEvent::Drop:
            return QCoreApplication::sendEvent(owner_->window(), event);
        default:
            return QOpenGLWindow::event(event);
    }
}

}  // namespace diaphane::ui
