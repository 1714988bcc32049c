#include "render/GpuLightVolume.h"

#include <epoxy/gl.h>

#include <chrono>

#include "render/GpuError.h"
#include "render/ShaderBlocks.h"

namespace diaphane::render {
namespace {

constexpr int kLocalSize = 4;  // light_volume_build.comp's local size along each axis
constexpr int kCellsLocation = 3, kBuildLocation = 4;

using Clock = std::chrono::steady_clock;

double finishedMs(Clock::time_point start) {
    glFinish();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

void GpuLightVolume::allocate(glm::ivec3 dims, int lights) {
    if (dims == dims_ && int(textures_.size()) == lights) return;
    textures_.clear();
    for (int l = 0; l < lights; ++l) {
        textures_.push_back(
            GlTexture::create(GL_TEXTURE_3D, GL_RGBA16F, dims, "the light volume texture"));
        textures_.back().setSampling(GL_LINEAR);
    }
    dims_ = dims;
}

std::size_t GpuLightVolume::upload(const LightVolume& lightVolume) {
    const glm::ivec3 dims = lightVolume.dims();
    const int lights = lightVolume.lightCount();
    allocate(dims, lights);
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

GpuLightVolumeBuildStats GpuLightVolume::build(GpuPrograms& programs, const GpuVolume& volume,
                                               const GpuClassification& classification,
                                               const GpuTemplates& templates,
                                               const Lighting& lighting,
                                               const RenderSettings& settings,
                                               const GpuLightVolumeInputs& inputs, bool timed) {
    const LightVolumeOptions& lv = settings.lightVolume;
    const int ds = std::max(1, lv.downsample);
    const glm::ivec3 dims = (volume.dims() + ds - 1) / ds;
    const int lights = int(lighting.lights.size());
    if (lights > kMaxLights) {
        throw GpuError("the GPU light volume takes at most " + std::to_string(kMaxLights) +
                       " lights; the scene has " + std::to_string(lights));
    }
    allocate(dims, lights);
    downsample_ = ds;
    GpuLightVolumeBuildStats stats;
    stats.cells = dims;
    // The global shadow: one transmittance grid per light, at the light volume's cells.
    Clock::time_point start = Clock::now();
    if (lv.globalShadow) {
        if (shadow_.size() != std::size_t(lights) || (lights > 0 && shadow_[0].size() != dims)) {
            shadow_.clear();
            for (int l = 0; l < lights; ++l) {
                shadow_.push_back(GpuTransmittanceSweep::allocate(volume.dims(), ds));
            }
        }
        for (int l = 0; l < lights; ++l) {
            GpuSweepRequest request;
            request.voxelFromWorld = inputs.voxelFromWorld;
            request.light = lighting.lights[std::size_t(l)];
            request.cellVoxels = ds;
            request.referenceStepMm = inputs.referenceStepMm;
            request.labelMap = inputs.labelMap;
            sweep_.sweep(programs, volume, classification, request, shadow_[std::size_t(l)]);
        }
        if (timed) stats.sweepMilliseconds = finishedMs(start);
    } else {
        shadow_.clear();
    }
    // The template estimate per cell, reading every photon (the cache serves every camera).
    start = Clock::now();
    std::string defines = inputs.labelMap ? GpuPrograms::kLabelMapDefines : "";
    if (lv.globalShadow) defines += GpuPrograms::kShadowGridDefines;
    const GlProgram& program = programs.get("light_volume_build", defines);
    const GLuint id = program.id();
    glUseProgram(id);
    volume.bind();
    classification.bind();
    RenderSettings rs = settings;
    rs.templatesPerSample = lv.templatesPerCell;
    rs.earlyPhotonThreshold = 0.0f;
    templates.bind(rs);
    const LightingBlock block = lightingBlock(lighting);
    if (!lighting_) lighting_ = GlBuffer::create(sizeof block, nullptr, "the lighting block");
    lighting_.update(0, sizeof block, &block);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kLightingBlock, lighting_.id());
    // No statistics are counted (switches.z = 0), but the blocks the includes declare are bound.
    const FrameBlock frame;
    if (!frame_) frame_ = GlBuffer::create(sizeof frame, &frame, "the light volume's frame block");
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kFrameBlock, frame_.id());
    const RayStatsBlock counts;
    if (!stats_) stats_ = GlBuffer::create(sizeof counts, &counts, "the light volume's counts");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kRayStatsBlock, stats_.id());
    glProgramUniform1i(id, binding::kWorkBudgetLocation, 1 << 30);
    glProgramUniform1i(id, binding::kSentinelTripsLocation, 2);
    glProgramUniform4i(id, kCellsLocation, dims.x, dims.y, dims.z, ds);
    for (int l = 0; l < lights; ++l) {
        if (lv.globalShadow) {
            glBindTextureUnit(GLuint(binding::kShadowGrid), shadow_[std::size_t(l)].id());
        }
        glProgramUniform4i(id, kBuildLocation, l, 0, ds, 0);
        glBindImageTexture(0, textures_[std::size_t(l)].id(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        glDispatchCompute(GLuint((dims.x + kLocalSize - 1) / kLocalSize),
                          GLuint((dims.y + kLocalSize - 1) / kLocalSize),
                          GLuint((dims.z + kLocalSize - 1) / kLocalSize));
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    if (timed) stats.estimateMilliseconds = finishedMs(start);
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        throw GpuError("building the light volume on the GPU failed with GL error " +
                       std::to_string(error));
    }
    return stats;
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
