#include "render/GpuClassification.h"

#include "render/ShaderBlocks.h"

namespace diaphane::render {
namespace {
constexpr int kSize = Classification::kTableSize;
}

GpuClassification::GpuClassification()
    : optics_(GlTexture::create(GL_TEXTURE_1D, GL_RGBA32F, glm::ivec3(kSize, 1, 1),
                                "the optics table")),
      material_(
          GlTexture::create(GL_TEXTURE_1D, GL_R16I, glm::ivec3(kSize, 1, 1), "the material table")),
      visibleCount_(GlTexture::create(GL_TEXTURE_1D, GL_R32I, glm::ivec3(kSize, 1, 1),
                                      "the visible-entry table")),
      uniforms_(GlBuffer::create(sizeof(ClassificationBlock), nullptr,
                                 "the classification uniform block")) {}

std::size_t GpuClassification::upload(const Classification& c, glm::dvec2 scalarRange) {
    table_ = ClassificationTable::of(c, scalarRange);
    glTextureSubImage1D(optics_.id(), 0, 0, kSize, GL_RGBA, GL_FLOAT, table_.optics.data());
    glTextureSubImage1D(material_.id(), 0, 0, kSize, GL_RED_INTEGER, GL_SHORT,
                        table_.material.data());
    glTextureSubImage1D(visibleCount_.id(), 0, 0, kSize, GL_RED_INTEGER, GL_INT,
                        table_.visibleCount.data());
    ClassificationBlock block;
    block.table = glm::vec4(table_.lower, table_.invStep, 0.0f, 0.0f);
    uniforms_.update(0, sizeof block, &block);
    return optics_.byteCount() + material_.byteCount() + visibleCount_.byteCount() + sizeof block;
}

void GpuClassification::computeBlockVisibility(const GlProgram& program,
                                               const GpuVolume& volume) const {
    glUseProgram(program.id());
    volume.bind();
    bind();
    glBindImageTexture(binding::kBlockRangesImage, volume.blockRanges().id(), 0, GL_TRUE, 0,
                       GL_READ_ONLY, GL_RG32F);
    glBindImageTexture(binding::kBlockVisibleImage, volume.blockVisible().id(), 0, GL_TRUE, 0,
                       GL_WRITE_ONLY, GL_R8UI);
    int local[3];
    program.localSize(local);
    const glm::ivec3 b = volume.blockDims();
    glDispatchCompute(GLuint((b.x + local[0] - 1) / local[0]),
                      GLuint((b.y + local[1] - 1) / local[1]),
                      GLuint((b.z + local[2] - 1) / local[2]));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

void GpuClassification::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kClassificationBlock, uniforms_.id());
    glBindTextureUnit(binding::kOpticsTable, optics_.id());
    glBindTextureUnit(binding::kMaterialTable, material_.id());
    glBindTextureUnit(binding::kVisibleCount, visibleCount_.id());
}

std::size_t GpuClassification::gpuBytes() const {
    return optics_.byteCount() + material_.byteCount() + visibleCount_.byteCount() +
           uniforms_.byteCount();
}

}  // namespace diaphane::render
