#pragma once
// The scatterer templates on the GPU: every material's optics and template list, every
// template's photons in the paper's 32-bit packing (PackedTemplate words, 4 bytes a photon)
// and as floats (what the CPU reads when settings.packedTemplates is off), in storage buffers.
// Rebuilt from a TemplateSet snapshot of core's
// TemplateLibrary; a material edit that leaves every template as it was uploads only the few
// bytes of material optics.

#include <cstddef>
#include <memory>
#include <vector>

#include "core/Classification.h"
#include "core/RenderSettings.h"
#include "core/TemplateLibrary.h"
#include "render/GlBuffer.h"
#include "render/ShaderBlocks.h"

namespace diaphane::render {

class GpuTemplates {
public:
    GpuTemplates();

    /// Uploads the photons of `set` when some material's templates differ from those uploaded
    /// last (TemplateLibrary keeps unchanged materials' templates, so this compares them), and
    /// the per-material optics for `classification` every time; returns the bytes sent and sets
    /// *photonsUploaded. referenceStepMm: ds_ref, which scales the templates to millimetres.
    std::size_t upload(std::shared_ptr<const TemplateSet> set, const Classification& classification,
                       double referenceStepMm, bool* photonsUploaded = nullptr);
    /// Writes the per-frame switches of `settings` and binds buffers, table and uniforms.
    void bind(const RenderSettings& settings) const;

    /// Photons uploaded, and bytes of the packed photons (the paper's memory figure).
    std::size_t photonCount() const { return photonCount_; }
    std::size_t packedBytes() const { return photonCount_ * 4; }
    std::size_t gpuBytes() const;

private:
    std::shared_ptr<const TemplateSet> uploaded_;
    std::vector<GpuTemplateEntry> templates_;
    std::vector<int> firstTemplate_;  // per material, -1 without templates
    std::size_t photonCount_ = 0;
    int materialCount_ = 0;
    GlBuffer materials_;
    GlBuffer templateEntries_;
    GlBuffer packedPhotons_;
    GlBuffer floatPhotons_;
    GlBuffer uniforms_;
};

}  // namespace diaphane::render
