#include "render/GpuLightVolume.h"

#include <epoxy/gl.h>

#include "render/ShaderBlocks.h"

namespace diaphane::render {

std::size_t GpuLightVolume::upload(const LightVolume& lightVolume) {
    const glm::ivec3 dims = lightVolume.dims();
    const int lights = lightVolume.lightCount();
    if (dims != dims_ || int(textures_.size()) != lights) {
        textures_.clear();
        for (int l = 0; l < lights; ++l) {
            textures_.push_back(
                GlTexture::create(GL_TEXTURE_3D, GL_RGBA16F, dims, "the light volume texture"));
            textures_.back().setSampling(GL_LINEAR);
        }
        dims_ = dims;
    }
    downsample_ = lightVolume.options().downsample;
    GLint alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    std::size_t bytes = 0;
    for (int l = 0; l < lights; ++l) {
        const std::vector<glm::vec4> cells = lightVolume.premultipliedFactors(l);
        glTextureSubImage3D(textures_[std::size_t(l)].id(), 0, 0, 0, 0, dims.x, dims.y, dims.z,
                            GL_RGBA, GL_FLOAT, cells.data());
        bytes += textures_[std::size_t(l)].byteCount();
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    return bytes;
}

void GpuLightVolume::bind(unsigned program) const {
    for (std::size_t l = 0; l < textures_.size(); ++l) {
        glBindTextureUnit(GLuint(binding::kLightVolume + int(l)), textures_[l].id());
    }
    glProgramUniform1f(program, binding::kLightVolumeDownsampleLocation, float(downsample_));
}

std::size_t GpuLightVolume::gpuBytes() const {
    std::size_t n = 0;
    for (const GlTexture& t : textures_) n += t.byteCount();
    return n;
}

}  // namespace diaphane::render
