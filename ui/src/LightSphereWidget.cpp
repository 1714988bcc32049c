#include "ui/LightSphereWidget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QRadialGradient>
#include <algorithm>

#include "ui/LightSphereMapping.h"

namespace diaphane::ui {

LightSphereWidget::LightSphereWidget(QWidget* parent) : QWidget(parent) {
    setCursor(Qt::CrossCursor);
    setToolTip(tr("Drag to move the light (as seen from the camera); hold Alt for back light"));
}

void LightSphereWidget::setCamera(const Camera& camera) {
    camera_ = camera;
    update();
}

void LightSphereWidget::setDirection(glm::dvec3 worldDirection) {
    direction_ = worldDirection;
    update();
}

QRectF LightSphereWidget::ballRect() const {
    const double side = std::min(width(), height()) - 8.0;
    return QRectF((width() - side) / 2.0, (height() - side) / 2.0, side, side);
}

QPointF LightSphereWidget::diskFromPixel(QPointF pixel) const {
    const QRectF r = ballRect();
    return QPointF((pixel.x() - r.center().x()) / (0.5 * r.width()),
                   -(pixel.y() - r.center().y()) / (0.5 * r.height()));
}

void LightSphereWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = ballRect();
    bool back = false;
    const QPointF d = LightSphereMapping::diskPoint(camera_, direction_, &back);
    const QPointF spot(r.center().x() + d.x() * 0.5 * r.width(),
                       r.center().y() - d.y() * 0.5 * r.height());
    // The ball lit from the light: a highlight where the light is (dim when it is behind).
    QRadialGradient g(back ? r.center() : spot, 0.9 * r.width());
    g.setColorAt(0.0, back ? QColor(90, 90, 100) : QColor(250, 245, 230));
    g.setColorAt(1.0, QColor(25, 25, 30));
    p.setPen(QPen(QColor(120, 120, 130), 1.0));
    p.setBrush(g);
    p.drawEllipse(r);
    p.setPen(QPen(back ? QColor(255, 190, 60) : Qt::black, 2.0));
    p.setBrush(back ? Qt::NoBrush : QBrush(QColor(255, 200, 60)));
    p.drawEllipse(spot, 5.0, 5.0);
    p.setPen(palette().color(QPalette::WindowText));
    if (back)
        p.drawText(rect().adjusted(2, 2, -2, -2), Qt::AlignBottom | Qt::AlignHCenter, tr("behind"));
}

void LightSphereWidget::dragTo(QMouseEvent* event) {
    const bool back = event->modifiers() & Qt::AltModifier;
    direction_ =
        LightSphereMapping::worldDirection(camera_, diskFromPixel(event->position()), back);
    update();
    emit directionDragged(direction_);
}

void LightSphereWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    dragging_ = true;
    emit dragStarted();
    dragTo(event);
}

void LightSphereWidget::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_) dragTo(event);
}

void LightSphereWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (!dragging_ || event->button() != Qt::LeftButton) return;
    dragging_ = false;
    emit dragFinished();
}

}  // namespace diaphane::ui
