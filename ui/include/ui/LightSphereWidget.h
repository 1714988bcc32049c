#pragma once
// A shaded ball showing where the light comes from, as seen from the current camera: press or
// drag on it to put the light there (Alt: from behind). The mapping is LightSphereMapping's.

#include <QWidget>
#include <glm/glm.hpp>

#include "core/Camera.h"

namespace diaphane::ui {

class LightSphereWidget : public QWidget {
    Q_OBJECT
public:
    explicit LightSphereWidget(QWidget* parent = nullptr);

    void setCamera(const Camera& camera);
    /// World direction toward the light (unit).
    void setDirection(glm::dvec3 worldDirection);
    glm::dvec3 direction() const { return direction_; }
    QSize sizeHint() const override { return {132, 132}; }
    QSize minimumSizeHint() const override { return {90, 90}; }

signals:
    void dragStarted();
    void directionDragged(glm::dvec3 worldDirection);
    void dragFinished();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    QPointF diskFromPixel(QPointF pixel) const;
    QRectF ballRect() const;
    void dragTo(QMouseEvent* event);

    Camera camera_;
    glm::dvec3 direction_{0.0, -1.0, 0.0};
    bool dragging_ = false;
};

}  // namespace diaphane::ui
