#include "core/Classification.h"

#include <algorithm>
#include <cmath>

namespace diaphane {

float Classification::opacityOfStep(float sigmaT, float dsMm) {
    return float(-std::expm1(-double(sigmaT) * dsMm));
}

float Classification::sigmaTFromOpacity(float opacity, double referenceStepMm) {
    const double a = std::clamp(double(opacity), 0.0, double(kMaxOpacity));
    return float(-std::log1p(-a) / referenceStepMm);
}

Classification::Classification(const TransferFunction& tf, const std::vector<Material>& materials,
                               glm::dvec2 scalarRange, double referenceStepMm)
    : tf_(tf), materials_(materials), referenceStep_(referenceStepMm) {
    double lo = scalarRange.x, hi = scalarRange.y;
    if (!(hi > lo)) hi = lo + 1.0;
    lower_ = float(lo);
    tableStep_ = (hi - lo) / double(kTableSize - 1);
    invStep_ = float(1.0 / tableStep_);
    table_.resize(kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
        const Optics o = evaluate(lo + tableStep_ * i);
        table_[i] = {o.sigmaT, o.color, o.material, 0.0f};
    }
    visibleBelow_.assign(kTableSize + 1, 0);
    for (int i = 0; i < kTableSize; ++i) {
        visibleBelow_[i + 1] = visibleBelow_[i] + (table_[i].sigmaT > 0.0f ? 1 : 0);
    }
}

void Classification::tabulateStep(double dsMm) {
    tabulatedStep_ = dsMm;
    for (Entry& e : table_) e.stepAlpha = float(-std::expm1(-double(e.sigmaT) * dsMm));
}

Optics Classification::evaluate(double s) const {
    Optics o;
    const float tfOpacity = tf_.opacityAt(s);
    const glm::vec3 tfColor = tf_.colorAt(s);
    if (materials_.empty()) {
        o.sigmaT = sigmaTFromOpacity(tfOpacity, referenceStep_);
        o.color = tfColor;
        return o;
    }
    float wsum = 0.0f, best = 0.0f;
    for (std::size_t m = 0; m < materials_.size(); ++m) {
        if (!materials_[m].visible) continue;
        const float w = materials_[m].membership(s);
        wsum += w;
        if (w > best) {
            best = w;
            o.material = int(m);
        }
    }
    if (wsum <= 0.0f) return o;
    const float norm = 1.0f / std::max(1.0f, wsum);
    float alpha = 0.0f;
    glm::vec3 color(0.0f);
    for (const Material& mat : materials_) {
        if (!mat.visible) continue;
        const float w = mat.membership(s) * norm;
        alpha += w * mat.opacity;
        color += w * mat.opacity * mat.albedo * mat.color;
    }
    if (alpha > 0.0f) color /= alpha;
    o.sigmaT = sigmaTFromOpacity(tfOpacity * alpha, referenceStep_);
    o.color = tfColor * color;
    if (o.sigmaT <= 0.0f) o.material = -1;
    return o;
}

void Classification::entryRange(float lo, float hi, int& first, int& last) const {
    auto toIndex = [&](float s) {
        float x = (s - lower_) * invStep_;
        if (x != x) x = 0.0f;
        return std::clamp(x, 0.0f, float(kTableSize - 1));
    };
    first = int(std::floor(toIndex(lo)));
    last = int(std::ceil(toIndex(hi)));
}

bool Classification::anyVisible(float lo, float hi) const {
    if (table_.empty()) return false;
    int a, b;
    entryRange(lo, hi, a, b);
    return b >= a && visibleBelow_[std::size_t(b) + 1] > visibleBelow_[std::size_t(a)];
}

float Classification::maxSigmaT(float lo, float hi) const {
    if (table_.empty()) return 0.0f;
    int a, b;
    entryRange(lo, hi, a, b);
    float m = 0.0f;
    for (int i = a; i <= b; ++i) m = std::max(m, table_[i].sigmaT);
    return m;
}

}  // namespace diaphane
