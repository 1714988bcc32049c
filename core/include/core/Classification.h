#pragma once
// Turns a scalar into optical properties: the transfer function and the materials combined into
// one lookup table, shared by every CPU renderer (METHOD.md §7).
//
//   membership w_m(s), normalized  ŵ_m = w_m / max(1, Σ w)
//   opacity   α(s) = TF.opacity(s) · Σ ŵ_m α_m                 (per reference step)
//   colour    c(s) = TF.colour(s) ⊙ Σ ŵ_m α_m c_m ρ_m / Σ ŵ_m α_m   (scattering albedo, linear RGB)
//   extinction σ_t(s) = -ln(1 - α(s)) / ds_ref,  α clamped below 1
// With no materials an implicit one (everything, opacity 1, white, albedo 1) stands in, so the
// transfer function alone decides. For colour data c is further multiplied by the data colour.

#include <glm/glm.hpp>
#include <vector>

#include "core/Material.h"
#include "core/SharedConstants.h"
#include "core/TransferFunction.h"

namespace diaphane {

struct Optics {
    float sigmaT = 0.0f;    ///< extinction per millimetre
    glm::vec3 color{0.0f};  ///< scattering albedo (linear RGB), before the data colour
    int material = -1;      ///< dominant material, -1 when none
};

/// Optics with the opacity of one step of the tabulated length (Classification::tabulateStep).
struct StepOptics {
    float sigmaT = 0.0f;
    float alpha = 0.0f;  ///< 1 - exp(-σ_t ds) for the tabulated ds, interpolated per entry
    glm::vec3 color{0.0f};
    int material = -1;
};

class Classification {
public:
    static constexpr int kTableSize = shared::kTableSize;
    static constexpr float kMaxOpacity = 1.0f - 1e-6f;

    Classification() = default;
    /// scalarRange: the data's range, which the table spans. referenceStepMm: ds_ref.
    Classification(const TransferFunction& tf, const std::vector<Material>& materials,
                   glm::dvec2 scalarRange, double referenceStepMm);

    /// Exact evaluation (no table): for tests and for building the table.
    Optics evaluate(double scalar) const;
    /// Table lookup with linear interpolation of σ_t and colour; nearest material.
    Optics lookup(float scalar) const {
        const Place q = locate(scalar);
        const Entry& a = table_[q.i];
        const Entry& b = table_[q.j];
        const float f = q.f;
        Optics o;
        o.sigmaT = a.sigmaT + f * (b.sigmaT - a.sigmaT);
        o.color = a.color + f * (b.color - a.color);
        o.material = f < 0.5f ? a.material : b.material;
        return o;
    }
    /// lookup() plus the opacity of one step of tabulatedStepMm(), interpolated between the
    /// entries' exact 1 - exp(-σ_t ds) (no transcendental call per sample). Call only after
    /// tabulateStep().
    StepOptics lookupStep(float scalar) const {
        const Place q = locate(scalar);
        const Entry& a = table_[q.i];
        const Entry& b = table_[q.j];
        const float f = q.f;
        StepOptics o;
        o.sigmaT = a.sigmaT + f * (b.sigmaT - a.sigmaT);
        o.alpha = a.stepAlpha + f * (b.stepAlpha - a.stepAlpha);
        o.color = a.color + f * (b.color - a.color);
        o.material = f < 0.5f ? a.material : b.material;
        return o;
    }
    /// Tabulates each entry's opacity for steps of dsMm (lookupStep()); cheap (one pass over
    /// the table), done by PreparedScene when the classification or the step changes.
    void tabulateStep(double dsMm);
    /// The step lookupStep() answers for, 0 before tabulateStep().
    double tabulatedStepMm() const { return tabulatedStep_; }
    /// Largest σ_t the table takes for scalars in [lo, hi] (conservative: whole entries).
    float maxSigmaT(float lo, float hi) const;
    /// Whether maxSigmaT(lo, hi) > 0, in constant time (a prefix count over the table): block
    /// visibility after an edit no longer walks the table per block.
    bool anyVisible(float lo, float hi) const;

    double referenceStepMm() const { return referenceStep_; }
    const std::vector<Material>& materials() const { return materials_; }
    /// Opacity of a step of ds millimetres: 1 - exp(-σ_t ds).
    static float opacityOfStep(float sigmaT, float dsMm);
    /// σ_t of an opacity per reference step.
    static float sigmaTFromOpacity(float opacity, double referenceStepMm);

private:
    /// Where a scalar falls in the table: entries i and j (i + 1, clamped), fraction f between.
    struct Place {
        int i, j;
        float f;
    };
    Place locate(float scalar) const {
        float x = (scalar - lower_) * invStep_;
        x = x < 0.0f ? 0.0f : (x > float(kTableSize - 1) ? float(kTableSize - 1) : x);
        if (x != x) x = 0.0f;  // NaN voxels classify as the lowest scalar
        const int i = int(x);
        return {i, i + 1 < kTableSize ? i + 1 : i, x - float(i)};
    }
    struct Entry {
        float sigmaT;
        glm::vec3 color;
        int material;
        float stepAlpha;  ///< 1 - exp(-σ_t tabulatedStep_)
    };
    TransferFunction tf_;
    std::vector<Material> materials_;
    double referenceStep_ = 1.0;
    float lower_ = 0.0f;
    float invStep_ = 1.0f;
    double tableStep_ = 1.0;
    double tabulatedStep_ = 0.0;
    std::vector<Entry> table_;
    /// visibleBelow_[i]: entries before i with σ_t > 0 (kTableSize + 1 counts).
    std::vector<int> visibleBelow_;
    /// The whole entries a scalar range [lo, hi] touches.
    void entryRange(float lo, float hi, int& first, int& last) const;
};

}  // namespace diaphane
