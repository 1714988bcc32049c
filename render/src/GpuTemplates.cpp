#include "render/GpuTemplates.h"

#include <cmath>

#include "core/TemplateEstimator.h"
#include "core/VolumeSampler.h"

namespace diaphane::render {

GpuTemplates::GpuTemplates()
    : uniforms_(GlBuffer::create(sizeof(TemplateBlock), nullptr, "the template uniform block")) {}

std::size_t GpuTemplates::upload(std::shared_ptr<const TemplateSet> set,
                                 const Classification& classification, double referenceStepMm,
                                 bool* photonsUploaded) {
    std::size_t sent = 0;
    const auto& materials = classification.materials();
    const bool changed = !uploaded_ || set->perMaterial != uploaded_->perMaterial;
    if (photonsUploaded) *photonsUploaded = changed;
    if (!changed) {
        uploaded_ = std::move(set);
    } else {
        templates_.clear();
        firstTemplate_.assign(set->perMaterial.size(), -1);
        std::vector<std::uint32_t> packed;
        std::vector<glm::vec4> floats;
        for (std::size_t m = 0; m < set->perMaterial.size(); ++m) {
            const MaterialTemplates* mt = set->perMaterial[m].get();
            if (!mt || mt->templates.empty()) continue;
            firstTemplate_[m] = int(templates_.size());
            for (std::size_t i = 0; i < mt->templates.size(); ++i) {
                const ScatterTemplate& t = mt->templates[i];
                const PackedTemplate& p = mt->packed[i];
                GpuTemplateEntry e;
                e.firstPhoton = std::uint32_t(packed.size());
                e.photonCount = std::uint32_t(t.photons.size());
                e.positionScale = p.positionScale;
                e.energyScale = p.energyScale;
                templates_.push_back(e);
                packed.insert(packed.end(), p.words.begin(), p.words.end());
                for (const Photon& ph : t.photons) floats.emplace_back(ph.offset, ph.energy);
            }
        }
        photonCount_ = packed.size();
        packedPhotons_ = GlBuffer::create(packed.size() * 4, packed.data(), "the packed photons");
        floatPhotons_ =
            GlBuffer::create(floats.size() * sizeof(glm::vec4), floats.data(), "the float photons");
        templateEntries_ = GlBuffer::create(templates_.size() * sizeof(GpuTemplateEntry),
                                            templates_.data(), "the template table");
        sent += packed.size() * 4 + floats.size() * sizeof(glm::vec4) +
                templates_.size() * sizeof(GpuTemplateEntry);
        uploaded_ = std::move(set);
    }

    // The scale comes from core's estimator, so GPU and CPU place photons at the same mm; it
    // never touches the sampler, which may therefore be empty.
    static const VolumeSampler kNoSampler;
    const TemplateEstimator estimator(kNoSampler, classification, *uploaded_, glm::dmat4(1.0),
                                      referenceStepMm, RenderSettings{});
    std::vector<GpuMaterialEntry> entries(std::max<std::size_t>(materials.size(), 1));
    for (std::size_t m = 0; m < materials.size(); ++m) {
        GpuMaterialEntry& e = entries[m];
        const MaterialTemplates* mt = uploaded_->forMaterial(int(m));
        const bool has = m < firstTemplate_.size() && firstTemplate_[m] >= 0 && mt;
        e.firstTemplate = has ? firstTemplate_[m] : 0;
        e.templateCount = has ? int(mt->templates.size()) : 0;
        e.scaleMm = estimator.templateScaleMm(int(m));
        e.opacity = materials[m].opacity;
        e.refractiveIndex = materials[m].refractiveIndex;
    }
    materials_ = GlBuffer::create(entries.size() * sizeof(GpuMaterialEntry), entries.data(),
                                  "the template materials");
    sent += entries.size() * sizeof(GpuMaterialEntry);
    materialCount_ = int(materials.size());
    return sent;
}

void GpuTemplates::bind(const RenderSettings& s) const {
    TemplateBlock block;
    block.switches =
        glm::ivec4(std::max(1, int(std::lround(s.thinPartMultiple))), s.templatesPerSample,
                   s.packedTemplates ? 1 : 0, s.templateBoundaries ? 1 : 0);
    block.params = glm::vec4(s.earlyPhotonThreshold, s.multipleScattering ? 1.0f : 0.0f,
                             float(materialCount_), 0.0f);
    // The same rotations as TemplateEstimator's constructor, computed the same way.
    for (int k = 0; k < kTemplateRotations; ++k) {
        const double angle = 2.0 * 3.14159265358979323846 * k / kTemplateRotations;
        block.rotations[k] = glm::vec4(float(std::cos(angle)), float(std::sin(angle)), 0.0f, 0.0f);
    }
    uniforms_.update(0, sizeof block, &block);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kTemplateBlock, uniforms_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kTemplateMaterialsBlock, materials_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kTemplatesBlock, templateEntries_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kPackedPhotonsBlock, packedPhotons_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kFloatPhotonsBlock, floatPhotons_.id());
}

std::size_t GpuTemplates::gpuBytes() const {
    return materials_.byteCount() + templateEntries_.byteCount() + packedPhotons_.byteCount() +
           floatPhotons_.byteCount() + uniforms_.byteCount();
}

}  // namespace diaphane::render
