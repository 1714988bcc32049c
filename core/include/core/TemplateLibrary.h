#pragma once
// The templates of a scene's materials (METHOD.md §10): generated only for materials present in
// the volume (non-empty histogram over their interval) and visible (opacity > 0); after an edit
// only materials whose template parameters changed are regenerated. update() may run on a worker
// thread while other threads render with the set they took from current().

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/Histogram.h"
#include "core/Material.h"
#include "core/ScatterTemplate.h"
#include "core/TransferFunction.h"

namespace diaphane {

/// The k templates of one material, in float and packed storage.
struct MaterialTemplates {
    std::uint64_t key = 0;  ///< hash of every generation parameter
    std::vector<ScatterTemplate> templates;
    std::vector<PackedTemplate> packed;
    float largestExtent = 0.0f;  ///< largest |offset| over the templates, mean free paths
    double generationMs = 0.0;

    std::size_t packedBytes() const;
    std::size_t floatBytes() const;
};

/// An immutable snapshot: entry m belongs to material m, null when it needs no templates.
struct TemplateSet {
    std::vector<std::shared_ptr<const MaterialTemplates>> perMaterial;

    const MaterialTemplates* forMaterial(int m) const {
        return m >= 0 && m < int(perMaterial.size()) ? perMaterial[std::size_t(m)].get() : nullptr;
    }
    std::size_t packedBytes() const;
    std::size_t templateCount() const;
};

/// The parameters of template `index` of a material.
TemplateParams templateParams(const Material& m, int index);
/// Whether a material needs templates: present in the histogram and visible.
bool materialNeedsTemplates(const Material& m, const Histogram& histogram,
                            const TransferFunction& tf);

class TemplateLibrary {
public:
    struct UpdateStats {
        std::vector<int> regenerated;  ///< material indices generated anew
        std::vector<int> reused;       ///< unchanged, kept from the previous set
        std::vector<int> skipped;      ///< absent or invisible: no templates
        double milliseconds = 0.0;     ///< generation time of this update
    };

    /// Brings the set up to date with the materials; publishes a new snapshot.
    UpdateStats update(const std::vector<Material>& materials, const Histogram& histogram,
                       const TransferFunction& tf);
    std::shared_ptr<const TemplateSet> current() const;

private:
    mutable std::mutex mutex_;
    std::shared_ptr<const TemplateSet> current_ = std::make_shared<TemplateSet>();
};

}  // namespace diaphane
