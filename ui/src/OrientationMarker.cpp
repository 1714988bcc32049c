#include "ui/OrientationMarker.h"

#include <QFont>
#include <QPen>
#include <algorithm>

namespace diaphane::ui {

std::vector<OrientationMarker::Axis> OrientationMarker::axes(const Camera& camera) {
    const glm::dvec3 right = camera.right(), up = camera.up(), back = camera.backward();
    // LPS: +x is the patient's left, +y posterior, +z superior.
    const struct {
        char letter;
        glm::dvec3 direction;
    } dirs[] = {{'L', {1, 0, 0}},  {'R', {-1, 0, 0}}, {'P', {0, 1, 0}},
                {'A', {0, -1, 0}}, {'S', {0, 0, 1}},  {'I', {0, 0, -1}}};
    std::vector<Axis> out;
    for (const auto& d : dirs) {
        Axis a;
        a.letter = QChar(d.letter);
        a.screen = QPointF(glm::dot(d.direction, right), -glm::dot(d.direction, up));
        a.depth = glm::dot(d.direction, back);
        out.push_back(a);
    }
    return out;
}

QChar OrientationMarker::letterToward(const Camera& camera, QPointF dir) {
    QChar best;
    double bestDot = -2.0;
    for (const Axis& a : axes(camera)) {
        const double d = a.screen.x() * dir.x() + a.screen.y() * dir.y();
        if (d > bestDot) {
            bestDot = d;
            best = a.letter;
        }
    }
    return best;
}

void OrientationMarker::paint(QPainter& p, const QRectF& area, const Camera& camera) {
    std::vector<Axis> list = axes(camera);
    // Far axes first so near ones are drawn over them.
    std::sort(list.begin(), list.end(),
              [](const Axis& a, const Axis& b) { return a.depth < b.depth; });
    const QPointF c = area.center();
    const double r = 0.36 * std::min(area.width(), area.height());
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 110));
    p.drawEllipse(c, 0.5 * area.width(), 0.5 * area.height());
    QFont font = p.font();
    font.setBold(true);
    font.setPixelSize(std::max(9, int(0.16 * area.height())));
    p.setFont(font);
    for (const Axis& a : list) {
        // Colours of the usual triad: L/R red, A/P green, S/I blue; the negative ends dimmer.
        QColor color = (a.letter == 'L' || a.letter == 'R')   ? QColor(235, 90, 80)
                       : (a.letter == 'A' || a.letter == 'P') ? QColor(100, 210, 110)
                                                              : QColor(110, 150, 255);
        if (a.letter == 'R' || a.letter == 'A' || a.letter == 'I') color = color.darker(135);
        const QPointF tip = c + r * a.screen;
        p.setPen(QPen(color, 2.0));
        p.drawLine(c, tip);
        const QPointF label = c + 1.28 * r * a.screen;
        const QRectF box(label.x() - 8, label.y() - 8, 16, 16);
        p.setPen(a.depth < -0.2 ? color.darker(160) : color.lighter(120));
        p.drawText(box, Qt::AlignCenter, QString(a.letter));
    }
    p.restore();
}

}  // namespace diaphane::ui
