#include "render/GpuTransmittanceSweep.h"

#include <epoxy/gl.h>

#include <chrono>
#include <cmath>
#include <string>

#include "render/GpuError.h"
#include "render/ShaderBlocks.h"

namespace diaphane::render {
namespace {

constexpr int kLocalSize = 8;  // transmittance_sweep.comp's local_size_x and _y
constexpr int kGridLocation = 3, kSweepLocation = 4, kToLightLocation = 5, kStepLocation = 6;

glm::ivec3 cellDims(glm::ivec3 volumeDims, int cellVoxels) {
    const int cs = std::max(1, cellVoxels);
    return (volumeDims + cs - 1) / cs;
}

GLuint groups(int n) { return GLuint((n + kLocalSize - 1) / kLocalSize); }

}  // namespace

GpuSweepRequest sweepRequest(const PreparedScene& prepared, const Light& light, int cellVoxels) {
    GpuSweepRequest r;
    r.voxelFromWorld = prepared.voxelFromWorld();
    r.light = light;
    r.cellVoxels = cellVoxels;
    r.referenceStepMm = prepared.referenceStepMm();
    r.labelMap = prepared.sampler().isLabelMap();
    return r;
}

GlTexture GpuTransmittanceSweep::allocate(glm::ivec3 volumeDims, int cellVoxels) {
    GlTexture t = GlTexture::create(GL_TEXTURE_3D, GL_R32F, cellDims(volumeDims, cellVoxels),
                                    "the transmittance texture");
    t.setSampling(GL_LINEAR);
    return t;
}

GpuSweepStats GpuTransmittanceSweep::sweep(GpuPrograms& programs, const GpuVolume& volume,
                                           const GpuClassification& classification,
                                           const GpuSweepRequest& request, const GlTexture& target,
                                           bool timed) {
    const int cs = std::max(1, request.cellVoxels);
    const glm::ivec3 full = volume.dims();
    const glm::ivec3 dims = cellDims(full, cs);
    if (target.size() != dims || target.internalFormat() != GL_R32F) {
        throw GpuError("the transmittance texture is " + std::to_string(target.size().x) + "x" +
                       std::to_string(target.size().y) + "x" + std::to_string(target.size().z) +
                       "; the sweep needs R32F " + std::to_string(dims.x) + "x" +
                       std::to_string(dims.y) + "x" + std::to_string(dims.z));
    }
    const GlProgram& program =
        programs.get("transmittance_sweep", request.labelMap ? GpuPrograms::kLabelMapDefines : "");
    const GLuint id = program.id();
    glUseProgram(id);
    volume.bind();
    classification.bind();
    glBindImageTexture(0, target.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32F);
    glProgramUniform1i(id, binding::kWorkBudgetLocation, 1 << 30);
    glProgramUniform1i(id, binding::kSentinelTripsLocation, 2);
    glProgramUniform4i(id, kGridLocation, dims.x, dims.y, dims.z, cs);
    glProgramUniform1f(id, kStepLocation, float(request.referenceStepMm));
    using Clock = std::chrono::steady_clock;
    Clock::time_point start;
    if (timed) {
        if (!timer_) timer_ = GlQuery::create(GL_TIME_ELAPSED);
        glFinish();
        start = Clock::now();
        glBeginQuery(GL_TIME_ELAPSED, timer_.id());
    }
    GpuSweepStats stats;
    const Light& light = request.light;
    if (light.type == LightType::Point) {
        // transmittanceToLight reads light 0 of the lighting block.
        Lighting one;
        one.lights = {light};
        const LightingBlock block = lightingBlock(one);
        if (!lighting_) lighting_ = GlBuffer::create(sizeof block, nullptr, "the sweep's light");
        lighting_.update(0, sizeof block, &block);
        glBindBufferBase(GL_UNIFORM_BUFFER, binding::kLightingBlock, lighting_.id());
        glProgramUniform4i(id, kSweepLocation, -1, 0, -1, 1);
        glDispatchCompute(groups(dims.x), groups(dims.y), GLuint(dims.z));
        stats.dispatches = 1;
    } else {
        const glm::dvec3 dv = glm::dmat3(request.voxelFromWorld) * light.direction;
        int axis = 0;
        for (int a = 1; a < 3; ++a) {
            if (std::abs(dv[a]) > std::abs(dv[axis])) axis = a;
        }
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        const double stepMm = double(cs) / std::abs(dv[axis]);
        const int half = cs * std::max(1, request.stepsPerHalfVoxel);
        const bool towardPlus = dv[axis] > 0.0;
        glProgramUniform4f(id, kToLightLocation, float(dv.x), float(dv.y), float(dv.z),
                           float(stepMm));
        for (int n = 0; n < dims[axis]; ++n) {
            const int s = towardPlus ? dims[axis] - 1 - n : n;
            const int upstream = n == 0 ? -1 : (towardPlus ? s + 1 : s - 1);
            glProgramUniform4i(id, kSweepLocation, axis, s, upstream, half);
            // The previous slice's stores before this slice's loads.
            if (n > 0) glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
            glDispatchCompute(groups(dims[u]), groups(dims[w]), 1);
        }
        stats.dispatches = dims[axis];
    }
    // The ray caster samples the result as a texture.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    if (timed) {
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        stats.wallMilliseconds =
            std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        GLuint64 ns = 0;
        glGetQueryObjectui64v(timer_.id(), GL_QUERY_RESULT, &ns);
        stats.gpuMilliseconds = double(ns) * 1e-6;
    }
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        throw GpuError("the transmittance sweep failed with GL error " + std::to_string(error));
    }
    return stats;
}

std::vector<float> GpuTransmittanceSweep::read(const GlTexture& texture) {
    const glm::ivec3 d = texture.size();
    std::vector<float> cells(std::size_t(d.x) * d.y * d.z);
    glGetTextureImage(texture.id(), 0, GL_RED, GL_FLOAT, GLsizei(cells.size() * sizeof(float)),
                      cells.data());
    return cells;
}

}  // namespace diaphane::render
