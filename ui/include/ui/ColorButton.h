#pragma once
// A button showing a colour that opens a colour dialog. Colours are linear RGB (what core
// stores); the swatch and the dialog show them sRGB-encoded, as they appear on screen.

#include <QToolButton>
#include <glm/glm.hpp>

namespace diaphane::ui {

class ColorButton : public QToolButton {
    Q_OBJECT
public:
    explicit ColorButton(QWidget* parent = nullptr);

    glm::vec3 color() const { return color_; }
    /// Sets the swatch without emitting colorChanged.
    void setColor(glm::vec3 linearRgb);

    static QColor toDisplay(glm::vec3 linearRgb);
    static glm::vec3 fromDisplay(const QColor& color);

signals:
    void colorChanged(glm::vec3 linearRgb);

private:
    void pick();
    void updateSwatch();

    glm::vec3 color_{1.0f};
};

}  // namespace diaphane::ui
