#include "ui/ColorButton.h"

#include <QColorDialog>
#include <QPainter>
#include <QPixmap>

#include "core/Image.h"

namespace diaphane::ui {

ColorButton::ColorButton(QWidget* parent) : QToolButton(parent) {
    setIconSize(QSize(28, 14));
    connect(this, &QToolButton::clicked, this, &ColorButton::pick);
    updateSwatch();
}

QColor ColorButton::toDisplay(glm::vec3 c) {
    return QColor::fromRgbF(srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b));
}

glm::vec3 ColorButton::fromDisplay(const QColor& c) {
    return {srgbDecode(float(c.redF())), srgbDecode(float(c.greenF())),
            srgbDecode(float(c.blueF()))};
}

void ColorButton::setColor(glm::vec3 linearRgb) {
    color_ = linearRgb;
    updateSwatch();
}

void ColorButton::pick() {
    const QColor chosen = QColorDialog::getColor(toDisplay(color_), this, tr("Choose colour"));
    if (!chosen.isValid()) return;
    color_ = fromDisplay(chosen);
    updateSwatch();
    emit colorChanged(color_);
}

void ColorButton::updateSwatch() {
    QPixmap pm(iconSize());
    pm.fill(toDisplay(color_));
    QPainter p(&pm);
    p.setPen(QColor(0, 0, 0, 120));
    p.drawRect(pm.rect().adjusted(0, 0, -1, -1));
    setIcon(QIcon(pm));
    setToolTip(toDisplay(color_).name());
}

}  // namespace diaphane::ui
