#include "render/GpuRayCaster.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <epoxy/glx.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/Error.h"
#include "core/LightVolume.h"
#include "core/TemplateLibrary.h"
#include "render/GlBuffer.h"
#include "render/GlDebugLog.h"
#include "render/GlErrors.h"
#include "render/GlFramebuffer.h"
#include "render/GlQuery.h"
#include "render/GlVertexArray.h"
#include "render/GpuClassification.h"
#include "render/GpuCutMask.h"
#include "render/GpuError.h"
#include "render/GpuFluence.h"
#include "render/GpuLightVolume.h"
#include "render/GpuPrograms.h"
#include "render/GpuTemplates.h"
#include "render/GpuVolume.h"
#include "render/ShaderBlocks.h"
#include "render/SoftwareRasterizer.h"

namespace diaphane::render {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool someContextIsCurrent() {
    // Ask EGL first: asking GLX loads libGL, which a pure EGL host does not need.
    if (eglGetCurrentContext() != EGL_NO_CONTEXT) return true;
    return glXGetCurrentContext() != nullptr;
}

// work.glsl: llvmpipe's limit is 65535 loop iterations per invocation, shared by the 8 pixels
// of a SIMD batch; 8000 per pixel leaves room for the batch's largest sample on top. Halved
// (down to kMinWork) whenever the sentinel loop reports a cut, and kept for later frames.
constexpr int kDefaultLimitedWork = 8000;
constexpr int kMinWork = 64;
constexpr int kUnlimitedWork = 1 << 30;
constexpr int kMaxPasses = 1 << 16;

bool driverCutsLoops() {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return cutsShaderLoops(r ? r : "");
}

std::string mib(std::size_t bytes) {
    return std::to_string((bytes + (std::size_t(1) << 19)) >> 20) + " MiB";
}

// Refuses early, with numbers, when the driver says the textures cannot fit; drivers without a
// memory query report GL_OUT_OF_MEMORY at allocation instead.
void checkFreeMemory(const Volume& volume) {
    const std::size_t scalarBytes =
        volume.type() == ScalarType::UInt8                                            ? 1
        : (volume.type() == ScalarType::Int16 || volume.type() == ScalarType::UInt16) ? 2
                                                                                      : 4;
    const std::size_t need = volume.voxelCount() * (scalarBytes + (volume.isColor() ? 4 : 0));
    GLint freeKb = -1;
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
        glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &freeKb);
    } else if (epoxy_has_gl_extension("GL_ATI_meminfo")) {
        GLint info[4] = {-1, 0, 0, 0};
        glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, info);
        freeKb = info[0];
    }
    drainGlErrors();
    if (freeKb >= 0 && need > std::size_t(freeKb) * 1024) {
        throw GpuError("the volume needs " + mib(need) + " of GPU memory and " +
                       mib(std::size_t(freeKb) * 1024) + " are free");
    }
}

}  // namespace

double FrameTimings::medianWallMs() const { return median(wallMs); }
double FrameTimings::medianGpuMs() const { return median(gpuMs); }

struct GpuRayCaster::Impl {
    // Declared first so it is destroyed last: errors while freeing still reach the log.
    std::unique_ptr<GlDebugLog> debug;
    GpuRayCasterOptions options;
    GpuUploadCounts uploads;
    // What the GPU copies were made from: the prepared scene's serials at their upload (and the
    // volume itself, so a different PreparedScene with the same serials still uploads).
    const Volume* uploadedVolume = nullptr;
    PreparedScene::Serials uploaded;
    bool haveVolume = false, haveClassification = false, haveLighting = false;
    bool haveTemplates = false, haveLightVolume = false, haveCut = false, haveFluence = false;
    double referenceStep = 1.0;
    GpuPrograms programs;
    std::optional<GpuVolume> gpuVolume;
    std::optional<GpuClassification> gpuClassification;
    std::optional<GpuTemplates> gpuTemplates;
    GpuLightVolume gpuLightVolume;
    // lightingOnGpu: what the GPU-built light volume was built from.
    struct GpuLit {
        PreparedScene::Serials serials;
        LightVolumeOptions options;
        RenderSettings templateSettings;
        bool valid = false;
    } gpuLit;
    GpuLightVolumeBuildStats lastBuild;
    int lightVolumeBuilds = 0;
    bool timedLighting = false;
    GpuCutMask gpuCutMask;
    GpuFluence gpuFluence;
    GlBuffer frameUniforms;
    GlBuffer lightingUniforms;
    GlBuffer statsBuffer;
    GlVertexArray vertexArray;
    // A frame and the ray state a multi-pass frame keeps between its passes.
    struct Target {
        GlFramebuffer frame;
        GlTexture rayColor;   // RGBA32F: C, T
        GlTexture rayCursor;  // RGBA32F: segment start, lattice index, fluence parts state
    };
    Target fullTarget;
    Target previewTarget;
    const GlFramebuffer* lastTarget = nullptr;
    bool checkPasses = false;  // read back after each pass whether rays remain or loops were cut
    int workPerPass = kUnlimitedWork;
    RenderQuality lastQuality = RenderQuality::Full;
    int debugErrorsSeen = 0;

    void uploadVolume(const PreparedScene& p) {
        gpuClassification.reset();
        gpuTemplates.reset();
        gpuVolume.reset();
        gpuLightVolume = GpuLightVolume{};
        gpuLit.valid = false;
        gpuFluence = GpuFluence{};
        haveClassification = haveTemplates = haveLightVolume = haveLighting = haveCut = false;
        haveFluence = false;
        checkFreeMemory(p.volume());
        gpuVolume.emplace(p.volume(), p.blocks().blockSize());
        ++uploads.volumeUploads;
        uploads.volumeBytes += gpuVolume->uploadedBytes();
        gpuClassification.emplace();
        gpuTemplates.emplace();
        referenceStep = p.referenceStepMm();
        uploadedVolume = &p.volume();
        uploaded.volume = p.serials().volume;
        haveVolume = true;
        checkErrors("uploading the volume");
    }

    void uploadClassification(const PreparedScene& p) {
        uploads.tableBytes +=
            gpuClassification->upload(p.classification(), p.volume().valueRange());
        ++uploads.tableUploads;
        gpuVolume->uploadBlockVisibility(p.blockVisibility());
        ++uploads.blockVisibilityUploads;
        uploaded.classification = p.serials().classification;
        haveClassification = true;
        checkErrors("uploading the classification");
    }

    void uploadCut(const PreparedScene& p) {
        gpuCutMask.upload(p.cutMask());
        uploaded.cut = p.serials().cut;
        haveCut = true;
        checkErrors("uploading the cut mask");
    }

    void uploadTemplates(const PreparedScene& p) {
        bool photons = false;
        uploads.templateBytes +=
            gpuTemplates->upload(p.templates(), p.classification(), referenceStep, &photons);
        if (photons) ++uploads.templateUploads;
        uploaded.templates = p.serials().templates;
        haveTemplates = true;
        checkErrors("uploading the templates");
    }

    void uploadLighting(const Lighting& lighting) {
        if (lighting.lights.size() > std::size_t(kMaxLights)) {
            throw Error("the GPU renderer takes at most " + std::to_string(kMaxLights) +
                        " lights; the scene has " + std::to_string(lighting.lights.size()));
        }
        const LightingBlock block = lightingBlock(lighting);
        lightingUniforms.update(0, sizeof block, &block);
        ++uploads.lightingUploads;
        haveLighting = true;
    }

    void uploadLightVolume(const LightVolume& lv, std::uint64_t serial) {
        uploads.lightVolumeBytes += gpuLightVolume.upload(lv);
        ++uploads.lightVolumeUploads;
        uploaded.lightVolume = serial;
        haveLightVolume = true;
        checkErrors("uploading the light volume");
    }

    bool gpuLightVolumeCurrent(const PreparedScene& p, const RenderSettings& settings) const {
        const PreparedScene::Serials& now = p.serials();
        return gpuLit.valid && gpuLit.serials.volume == now.volume &&
               gpuLit.serials.classification == now.classification &&
               gpuLit.serials.templates == now.templates &&
               gpuLit.serials.lighting == now.lighting && gpuLit.options == settings.lightVolume &&
               LightVolume::sameEstimateSettings(gpuLit.templateSettings, settings);
    }

    void buildLightVolume(const PreparedScene& p, const RenderSettings& settings) {
        GpuLightVolumeInputs inputs;
        inputs.voxelFromWorld = p.voxelFromWorld();
        inputs.referenceStepMm = p.referenceStepMm();
        inputs.labelMap = p.volume().labelMap;
        lastBuild = gpuLightVolume.build(programs, *gpuVolume, *gpuClassification, *gpuTemplates,
                                         p.lighting(), settings, inputs, timedLighting);
        ++lightVolumeBuilds;
        gpuLit.serials = p.serials();
        gpuLit.options = settings.lightVolume;
        gpuLit.templateSettings = settings;
        gpuLit.valid = true;
        haveLightVolume = true;
        checkErrors("building the light volume on the GPU");
    }

    void uploadFluence(const FluenceSolver& fluence, std::uint64_t serial) {
        uploads.fluenceBytes += gpuFluence.upload(fluence);
        ++uploads.fluenceUploads;
        uploaded.fluence = serial;
        haveFluence = true;
        checkErrors("uploading the solved fluence");
    }

    // Throws when GL reported an error since the last check: a frame made with an error is
    // never returned (STYLE.md, Errors).
    void checkErrors(const char* during) {
        const GLenum e = drainGlErrors();
        const int debugErrors = debug ? debug->errorCount() : 0;
        if (e == GL_NO_ERROR && debugErrors == debugErrorsSeen) return;
        std::string what = debugErrors > debugErrorsSeen ? debug->errorText(debugErrorsSeen) : "";
        debugErrorsSeen = debugErrors;
        if (what.empty()) what = glErrorName(e);
        throw GpuError("OpenGL error while " + std::string(during) + ": " + what);
    }

    Target& targetFor(RenderQuality q, glm::ivec2 size) {
        Target& t = q == RenderQuality::Full ? fullTarget : previewTarget;
        if (!t.frame || t.frame.width() != size.x || t.frame.height() != size.y) {
            t = Target{};
            t.frame = GlFramebuffer::create(size.x, size.y, GL_RGBA32F, "the frame");
            t.frame.color().setSampling(GL_LINEAR);  // present() stretches previews
            const glm::ivec3 s(size, 1);
            t.rayColor = GlTexture::create(GL_TEXTURE_2D, GL_RGBA32F, s, "the ray colour state");
            t.rayCursor = GlTexture::create(GL_TEXTURE_2D, GL_RGBA32F, s, "the ray cursor state");
        }
        return t;
    }

    struct Passes {
        RayStatsBlock stats;
        int count = 0;
    };

    // The frame's draws: one pass where loops are unlimited; elsewhere passes until every ray
    // is finished, starting over with half the work per pass if the driver cut a loop. Reads
    // the counters back only when it must (checking passes, or statistics asked for), so a
    // desktop GPU renders without a stall.
    Passes drawPasses(const GlProgram& program, bool wantStats) {
        for (;;) {
            Passes out;
            bool cut = false;
            for (int pass = 0;; ++pass) {
                const RayStatsBlock zero;
                statsBuffer.update(0, sizeof zero, &zero);
                glProgramUniform1i(program.id(), binding::kPassLocation, pass);
                glProgramUniform1i(program.id(), binding::kWorkBudgetLocation, workPerPass);
                glProgramUniform1i(program.id(), binding::kSentinelTripsLocation, 2);
                glDrawArrays(GL_TRIANGLES, 0, 3);
                ++out.count;
                if (!checkPasses && !wantStats) break;
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
                RayStatsBlock s;
                glGetNamedBufferSubData(statsBuffer.id(), 0, sizeof s, &s);
                out.stats.samples += s.samples;
                out.stats.skippedBlocks += s.skippedBlocks;
                out.stats.photonsRead += s.photonsRead;
                if (!checkPasses) break;
                if (s.loopsCut) {
                    cut = true;
                    break;
                }
                if (s.unfinishedRays == 0) break;
                if (out.count >= kMaxPasses) {
                    throw GpuError("a frame did not finish in " + std::to_string(kMaxPasses) +
                                   " passes");
                }
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
            }
            if (!cut) return out;
            if (workPerPass <= kMinWork) {
                throw GpuError(
                    "one ray sample needs more shader loop iterations than this OpenGL driver "
                    "runs in a shader invocation (llvmpipe stops at 65535)");
            }
            workPerPass = std::max(kMinWork, workPerPass / 2);
        }
    }
};

bool GpuRayCaster::contextSupported(std::string* why) {
    auto fail = [&](std::string reason) {
        if (why) *why = std::move(reason);
        return false;
    };
    if (!someContextIsCurrent()) return fail("no OpenGL context is current");
    if (!epoxy_is_desktop_gl()) return fail("the current context is OpenGL ES, not desktop GL");
    const int version = epoxy_gl_version();
    if (version < 45) {
        const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        return fail("the GPU renderer needs OpenGL 4.5, the current context is " +
                    std::string(v ? v : "unknown"));
    }
    return true;
}

GpuRayCaster::GpuRayCaster(const GpuRayCasterOptions& options) : impl_(std::make_unique<Impl>()) {
    std::string why;
    if (!contextSupported(&why)) throw GpuError(why);
    Impl& m = *impl_;
    m.options = options;
    if (options.debugOutput) m.debug = std::make_unique<GlDebugLog>();
    drainGlErrors();  // the host's, not ours
    m.frameUniforms = GlBuffer::create(sizeof(FrameBlock), nullptr, "the frame uniform block");
    m.lightingUniforms =
        GlBuffer::create(sizeof(LightingBlock), nullptr, "the lighting uniform block");
    m.statsBuffer = GlBuffer::create(sizeof(RayStatsBlock), nullptr, "the statistics buffer");
    m.vertexArray = GlVertexArray::create();
    if (options.workPerPass > 0) {
        m.checkPasses = true;
        m.workPerPass = options.workPerPass;
    } else if (driverCutsLoops()) {
        m.checkPasses = true;
        m.workPerPass = kDefaultLimitedWork;
    }
    m.checkErrors("creating the renderer");
}

GpuRayCaster::GpuRayCaster(const PreparedScene& prepared, const RenderSettings& settings,
                           const GpuRayCasterOptions& options)
    : GpuRayCaster(options) {
    upload(prepared, settings);
}

GpuRayCaster::~GpuRayCaster() = default;

bool GpuRayCaster::uploaded(const PreparedScene& p, const RenderSettings& settings) const {
    const Impl& m = *impl_;
    if (p.empty()) return true;
    const PreparedScene::Serials& now = p.serials();
    if (!m.haveVolume || m.uploadedVolume != &p.volume() || m.uploaded.volume != now.volume) {
        return false;
    }
    if (!m.haveClassification || m.uploaded.classification != now.classification) return false;
    if (!m.haveLighting || m.uploaded.lighting != now.lighting) return false;
    if (!m.haveCut || m.uploaded.cut != now.cut) return false;
    const MethodInfo& method = methodInfo(settings.method);
    if (method.needsTemplates && (!m.haveTemplates || m.uploaded.templates != now.templates)) {
        return false;
    }
    if (method.needsLightVolume && m.options.lightingOnGpu) {
        if (!m.gpuLightVolumeCurrent(p, settings)) return false;
    } else if (method.needsLightVolume && p.lightVolume(settings) &&
               (!m.haveLightVolume || m.uploaded.lightVolume != now.lightVolume)) {
        return false;
    }
    if (method.needsFluence && p.fluence(settings) &&
        (!m.haveFluence || m.uploaded.fluence != now.fluence)) {
        return false;
    }
    return true;
}

bool GpuRayCaster::canRender(const RenderSettings& settings) const {
    const Impl& m = *impl_;
    const MethodInfo& method = methodInfo(settings.method);
    return method.gpu && m.haveVolume && m.haveClassification && m.haveLighting && m.haveCut &&
           (!method.needsTemplates || m.haveTemplates) &&
           (!method.needsLightVolume || m.haveLightVolume) &&
           (!method.needsFluence || m.haveFluence);
}

void GpuRayCaster::upload(const PreparedScene& p, const RenderSettings& settings) {
    Impl& m = *impl_;
    if (p.empty()) throw Error("the scene has no volume to render");
    const PreparedScene::Serials& now = p.serials();
    if (!m.haveVolume || m.uploadedVolume != &p.volume() || m.uploaded.volume != now.volume) {
        m.uploadVolume(p);
    }
    if (!m.haveClassification || m.uploaded.classification != now.classification) {
        m.uploadClassification(p);
        m.haveTemplates = false;  // the per-material optics go with the table
    }
    if (!m.haveLighting || m.uploaded.lighting != now.lighting) {
        m.uploadLighting(p.lighting());
        m.uploaded.lighting = now.lighting;
    }
    if (!m.haveCut || m.uploaded.cut != now.cut) m.uploadCut(p);
    const MethodInfo& method = methodInfo(settings.method);
    if (method.needsTemplates && (!m.haveTemplates || m.uploaded.templates != now.templates)) {
        m.uploadTemplates(p);
    }
    if (method.needsLightVolume && m.options.lightingOnGpu) {
        if (!m.gpuLightVolumeCurrent(p, settings)) m.buildLightVolume(p, settings);
    } else if (method.needsLightVolume) {
        const LightVolume* lv = p.lightVolume(settings);
        if (lv && (!m.haveLightVolume || m.uploaded.lightVolume != now.lightVolume)) {
            m.uploadLightVolume(*lv, now.lightVolume);
        }
    }
    if (method.needsFluence) {
        const FluenceSolver* fluence = p.fluence(settings);
        if (fluence && (!m.haveFluence || m.uploaded.fluence != now.fluence)) {
            m.uploadFluence(*fluence, now.fluence);
        }
    }
}

void GpuRayCaster::render(const Camera& camera, int width, int height,
                          const RenderSettings& settings, RenderQuality quality,
                          GpuFrameStats* stats) {
    Impl& m = *impl_;
    const MethodInfo& method = methodInfo(settings.method);
    if (!method.gpu) {
        throw Error("the GPU ray caster does not render method '" + std::string(method.name) + "'");
    }
    if (!canRender(settings)) {
        throw Error("the GPU ray caster has nothing uploaded to render method '" +
                    std::string(method.name) + "' with: upload() the prepared scene first");
    }
    if (width < 1 || height < 1) throw Error("the image size must be at least 1x1");
    const bool preview = quality == RenderQuality::Preview;
    const double scale = preview ? double(m.options.previewScale) : 1.0;
    const glm::ivec2 size(std::max(1, int(std::ceil(width * scale))),
                          std::max(1, int(std::ceil(height * scale))));
    const double stepScale = preview ? m.options.previewStepMultiplier : 1.0;
    // A label map has programs of its own (label.glsl): llvmpipe would run the label path, with
    // its lanes masked, for every sample of scalar data too.
    const bool labels = m.uploadedVolume && m.uploadedVolume->labelMap;
    const GlProgram& program = m.programs.get(GpuPrograms::raycastName(settings.method),
                                              labels ? GpuPrograms::kLabelMapDefines : "");
    Impl::Target& target = m.targetFor(quality, size);

    FrameBlock f;
    const bool ortho = camera.projection == Projection::Orthographic;
    f.eye = glm::vec4(glm::vec3(camera.eye()), 1.0f);
    f.forward = glm::vec4(glm::vec3(-camera.backward()), 0.0f);
    f.right = glm::vec4(glm::vec3(camera.right()), 0.0f);
    f.up = glm::vec4(glm::vec3(camera.up()), 0.0f);
    const double t = ortho ? 0.5 * camera.orthoHeight
                           : std::tan(0.5 * camera.fovYDeg * 3.14159265358979323846 / 180.0);
    f.projection =
        glm::vec4(float(t), float(double(size.x) / double(size.y)), ortho ? 1.0f : 0.0f, 0.0f);
    f.image = glm::ivec4(size, settings.jitter ? 1 : 0, 0);
    f.step = glm::vec4(float(settings.stepFactor * m.referenceStep * stepScale),
                       float(settings.shadowStepFactor * m.referenceStep * stepScale),
                       float(m.referenceStep), 0.0f);
    f.switches =
        glm::ivec4(settings.emptySpaceSkipping ? 1 : 0, settings.earlyRayTermination ? 1 : 0,
                   stats ? 1 : 0, m.gpuCutMask.active() ? 1 : 0);
    const Clipping& clip = settings.clipping;
    // Infinite crop extents (the defaults) as large finite ones: the shader divides by them.
    auto finite = [](glm::dvec3 v) { return glm::vec3(glm::clamp(v, -1e30, 1e30)); };
    f.cropMin = glm::vec4(finite(clip.cropMin), clip.cropEnabled ? 1.0f : 0.0f);
    f.cropMax = glm::vec4(finite(clip.cropMax), 0.0f);
    f.planePoint = glm::vec4(glm::vec3(clip.planePoint), clip.planeEnabled ? 1.0f : 0.0f);
    f.planeNormal = glm::vec4(glm::vec3(clip.planeNormal), 0.0f);
    m.frameUniforms.update(0, sizeof f, &f);

    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kFrameBlock, m.frameUniforms.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kLightingBlock, m.lightingUniforms.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::kRayStatsBlock, m.statsBuffer.id());
    m.gpuVolume->bind();
    m.gpuClassification->bind();
    m.gpuCutMask.bind();
    if (method.needsTemplates) m.gpuTemplates->bind(settings);
    if (method.needsLightVolume) m.gpuLightVolume.bind(program.id());
    if (method.needsFluence) m.gpuFluence.bind(program.id());
    glBindImageTexture(binding::kRayColorImage, target.rayColor.id(), 0, GL_FALSE, 0, GL_READ_WRITE,
                       GL_RGBA32F);
    glBindImageTexture(binding::kRayCursorImage, target.rayCursor.id(), 0, GL_FALSE, 0,
                       GL_READ_WRITE, GL_RGBA32F);
    glBindFramebuffer(GL_FRAMEBUFFER, target.frame.id());
    glViewport(0, 0, size.x, size.y);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(program.id());
    glBindVertexArray(m.vertexArray.id());
    const Impl::Passes passes = m.drawPasses(program, stats != nullptr);
    m.lastTarget = &target.frame;
    m.lastQuality = quality;
    if (stats) {
        stats->samples = passes.stats.samples;
        stats->skippedBlocks = passes.stats.skippedBlocks;
        stats->photonsRead = passes.stats.photonsRead;
        stats->passes = passes.count;
        stats->workPerPass = m.checkPasses ? m.workPerPass : 0;
    }
    m.checkErrors("rendering a frame");
}

Image GpuRayCaster::readImage() const {
    const Impl& m = *impl_;
    if (!m.lastTarget) throw Error("no frame has been rendered yet");
    Image image(m.lastTarget->width(), m.lastTarget->height());
    glGetTextureImage(m.lastTarget->color().id(), 0, GL_RGBA, GL_FLOAT,
                      GLsizei(image.pixels().size() * sizeof(glm::vec4)), image.pixels().data());
    impl_->checkErrors("reading the frame back");
    return image;
}

Image GpuRayCaster::renderImage(const Camera& camera, int width, int height,
                                const RenderSettings& settings, RenderQuality quality,
                                GpuFrameStats* stats) {
    render(camera, width, height, settings, quality, stats);
    return readImage();
}

void GpuRayCaster::present(unsigned framebuffer, int x, int y, int width, int height,
                           const ToneMapping& tone) {
    Impl& m = *impl_;
    if (!m.lastTarget) throw Error("no frame has been rendered yet");
    const GlProgram& program = m.programs.get("present");
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(x, y, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the shader encodes sRGB itself
    glUseProgram(program.id());
    glProgramUniform1f(program.id(), 0, tone.exposure);
    glProgramUniform3f(program.id(), 1, tone.background.r, tone.background.g, tone.background.b);
    glProgramUniform1i(program.id(), 2, tone.transparentBackground ? 1 : 0);
    glProgramUniform4i(program.id(), 3, x, y, width, height);
    glProgramUniform1i(program.id(), 4, int(tone.curve));
    glBindTextureUnit(0, m.lastTarget->color().id());
    glBindVertexArray(m.vertexArray.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    m.checkErrors("presenting a frame");
}

int GpuRayCaster::frameWidth() const { return impl_->lastTarget ? impl_->lastTarget->width() : 0; }

int GpuRayCaster::frameHeight() const {
    return impl_->lastTarget ? impl_->lastTarget->height() : 0;
}

RenderQuality GpuRayCaster::frameQuality() const { return impl_->lastQuality; }

unsigned GpuRayCaster::frameTexture() const {
    return impl_->lastTarget ? impl_->lastTarget->color().id() : 0;
}

void GpuRayCaster::finish() {
    glFinish();
    impl_->checkErrors("finishing");
}

FrameTimings GpuRayCaster::timeFrames(const Camera& camera, int width, int height,
                                      const RenderSettings& settings, int frames,
                                      RenderQuality quality) {
    using Clock = std::chrono::steady_clock;
    FrameTimings out;
    GlQuery query = GlQuery::create(GL_TIME_ELAPSED);
    render(camera, width, height, settings, quality);  // warm-up: compiles, allocates
    glFinish();
    for (int i = 0; i < frames; ++i) {
        const auto start = Clock::now();
        glBeginQuery(GL_TIME_ELAPSED, query.id());
        render(camera, width, height, settings, quality);
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        const auto end = Clock::now();
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &ns);
        out.wallMs.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        out.gpuMs.push_back(double(ns) * 1e-6);
    }
    impl_->checkErrors("timing frames");
    return out;
}

const GpuLightVolumeBuildStats& GpuRayCaster::lastLightVolumeBuild() const {
    return impl_->lastBuild;
}

int GpuRayCaster::lightVolumeBuilds() const { return impl_->lightVolumeBuilds; }

void GpuRayCaster::setTimedLighting(bool timed) { impl_->timedLighting = timed; }

const GpuRayCasterOptions& GpuRayCaster::options() const { return impl_->options; }

const GpuUploadCounts& GpuRayCaster::uploads() const { return impl_->uploads; }

std::size_t GpuRayCaster::templatePackedBytes() const {
    return impl_->gpuTemplates ? impl_->gpuTemplates->packedBytes() : 0;
}

std::size_t GpuRayCaster::gpuBytes() const {
    const Impl& m = *impl_;
    std::size_t n = (m.gpuVolume ? m.gpuVolume->gpuBytes() : 0) +
                    (m.gpuClassification ? m.gpuClassification->gpuBytes() : 0) +
                    (m.gpuTemplates ? m.gpuTemplates->gpuBytes() : 0) +
                    m.gpuLightVolume.gpuBytes() + m.gpuCutMask.gpuBytes() +
                    m.gpuFluence.gpuBytes() + m.frameUniforms.byteCount() +
                    m.lightingUniforms.byteCount() + m.statsBuffer.byteCount();
    for (const Impl::Target* t : {&m.fullTarget, &m.previewTarget}) {
        if (!t->frame) continue;
        n += t->frame.color().byteCount() + t->rayColor.byteCount() + t->rayCursor.byteCount();
    }
    return n;
}

std::string GpuRayCaster::contextDescription() const {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + ", " + (v ? v : "?");
}

}  // namespace diaphane::render
