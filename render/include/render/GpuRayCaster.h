#pragma once
// The OpenGL 4.5 ray caster: the GPU twin of core's CpuRayCaster (same methods, constants,
// jitter hash, lattice of segments, opacity correction, early termination and empty-space
// skipping; METHOD.md §7), rendering into its own offscreen framebuffer.
//
// It computes nothing that core's PreparedScene holds: upload() sends what changed there since
// the last upload (by its serials: the volume once, the classification table and block
// visibility after an edit, photons when templates changed, the light volume when its cells
// did), and render() draws from those copies. Whoever prepares the scene (the render worker in
// the GUI) may do so on another thread; upload() only has to run while no prepare() does.
//
// Context: every call, the destructor included, needs the same OpenGL 4.5 context current that
// was current at construction: an EglOffscreenContext for headless work (tests, CLI,
// screenshots), or a QOpenGLWidget's context inside initializeGL/paintGL/resizeGL (and, for the
// destructor, between makeCurrent() and doneCurrent() on QOpenGLContext::aboutToBeDestroyed).
// This header includes no GL header, so GUI code can include it next to Qt's.
//
// Errors: construction throws GpuError when the context is missing or older than 4.5, upload()
// when the volume does not fit; render() throws GpuError when a GL error occurred during the
// frame. The caller falls back to CpuRayCaster.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Camera.h"
#include "core/Image.h"
#include "core/PreparedScene.h"
#include "core/RenderSettings.h"
#include "render/GpuLightVolumeBuild.h"
#include "render/ProgressiveRefinement.h"

namespace diaphane::render {

struct GpuRayCasterOptions {
    /// Preview frames: fraction of the width and height rendered.
    float previewScale = 0.5f;
    /// Preview frames: the ray step times this.
    double previewStepMultiplier = 2.0;
    /// Installs a KHR_debug callback (GlDebugLog) for the renderer's lifetime. Turn it off when
    /// the host already runs its own logger (QOpenGLDebugLogger); glGetError still runs.
    bool debugOutput = true;
    /// Loop iterations per pixel and pass (work.glsl). 0: automatic, which splits frames into
    /// passes only on llvmpipe and softpipe (they cut a shader's loops after 65535 iterations
    /// in all) and renders one pass elsewhere. A value > 0 forces passes of that size, with the
    /// check that no loop was cut (for a desktop GPU whose watchdog kills long draws).
    int workPerPass = 0;
    /// templates-cached: build the light volume on the GPU (GpuLightVolume::build, from the
    /// uploaded volume, tables and templates) whenever the lighting, the classification, the
    /// templates or the light-volume settings changed, instead of uploading PreparedScene's; the
    /// caller then prepares for method templates (templates, no light volume on the CPU).
    bool lightingOnGpu = false;
};

/// What the renderer has sent to the GPU since construction: a transfer-function or material
/// edit adds table uploads (and template uploads), never volume uploads.
struct GpuUploadCounts {
    int volumeUploads = 0;  ///< volume textures written (scalar and colour count once)
    std::size_t volumeBytes = 0;
    int tableUploads = 0;  ///< classification lookup tables written
    std::size_t tableBytes = 0;
    int blockVisibilityUploads = 0;  ///< block visibility grids written (one per classification)
    int lightingUploads = 0;         ///< light uniform blocks written (one per light change)
    int templateUploads = 0;         ///< template photon buffers written
    std::size_t templateBytes = 0;
    /// templates-cached: light-volume textures written (all lights count once). A camera move
    /// adds none; a light change, or an edit that changes cells of the light volume, adds one.
    int lightVolumeUploads = 0;
    std::size_t lightVolumeBytes = 0;
    /// fluence: uploads of the solved fluence's grids (all lights count once), as above.
    int fluenceUploads = 0;
    std::size_t fluenceBytes = 0;
};

/// Counts of one frame, as RayCastStats on the CPU (costly atomics: for tests).
struct GpuFrameStats {
    std::uint64_t samples = 0;
    std::uint64_t skippedBlocks = 0;
    std::uint64_t photonsRead = 0;  ///< template photons read (method templates)
    int passes = 0;                 ///< draws the frame took (work.glsl)
    int workPerPass = 0;            ///< the budget they ran with, 0 = unlimited
};

/// Benchmark timings of N frames, each finished with glFinish.
struct FrameTimings {
    std::vector<double> wallMs;  ///< CPU wall time from the draw call to glFinish returning
    std::vector<double> gpuMs;   ///< GL_TIME_ELAPSED of the same frame
    double medianWallMs() const;
    double medianGpuMs() const;
};

class GpuRayCaster {
public:
    /// Makes the GL objects the renderer keeps; nothing is uploaded yet. Throws GpuError when the
    /// context is missing or older than 4.5.
    explicit GpuRayCaster(const GpuRayCasterOptions& options = {});
    /// The constructor, then upload(prepared, settings): for one-shot rendering.
    GpuRayCaster(const PreparedScene& prepared, const RenderSettings& settings,
                 const GpuRayCasterOptions& options = {});
    ~GpuRayCaster();
    GpuRayCaster(const GpuRayCaster&) = delete;
    GpuRayCaster& operator=(const GpuRayCaster&) = delete;

    /// Whether the current context can run the renderer; *why (when given) says what is missing.
    static bool contextSupported(std::string* why = nullptr);

    /// Sends what changed in `prepared` since the last upload, by its serials: the volume
    /// textures (a new volume), the classification table and block visibility (an edit), the
    /// template photons (when some material's templates changed), the lights, and for a method
    /// with a light volume the light volume that prepared.lightVolume(settings) returns. Reads
    /// `prepared` only during the call. Throws GpuError when the volume does not fit, Error for
    /// more lights than the GPU takes.
    void upload(const PreparedScene& prepared, const RenderSettings& settings);
    /// Whether upload() would send nothing for these: the copies on the GPU are current.
    bool uploaded(const PreparedScene& prepared, const RenderSettings& settings) const;
    /// Whether what was uploaded lets render() draw a method with these settings.
    bool canRender(const RenderSettings& settings) const;

    /// Renders a frame of what was uploaded into the offscreen target: width x height for Full,
    /// the preview size (previewScale, at least 1 pixel) with a longer step for Preview. Changes
    /// the bound framebuffer, program, VAO and viewport. stats, when given, receives the frame's
    /// counts. Throws Error for a method the GPU does not render or nothing uploaded for it,
    /// GpuError for a GL error.
    void render(const Camera& camera, int width, int height, const RenderSettings& settings,
                RenderQuality quality = RenderQuality::Full, GpuFrameStats* stats = nullptr);
    /// The last frame: linear premultiplied RGBA, alpha = 1 - transmittance, rows from the top,
    /// as CpuRayCaster::render returns it.
    Image readImage() const;
    /// render() then readImage().
    Image renderImage(const Camera& camera, int width, int height, const RenderSettings& settings,
                      RenderQuality quality = RenderQuality::Full, GpuFrameStats* stats = nullptr);
    /// Draws the last frame, tone-mapped as Image::toSrgb8 (sRGB encoded in the shader), into
    /// `framebuffer` (0, or QOpenGLWidget::defaultFramebufferObject()) over the viewport
    /// (x, y, width, height) in GL window coordinates; a preview frame is stretched.
    void present(unsigned framebuffer, int x, int y, int width, int height,
                 const ToneMapping& tone = {});

    /// Size and quality of the last frame.
    int frameWidth() const;
    int frameHeight() const;
    RenderQuality frameQuality() const;
    /// GL name of the last frame's RGBA32F texture (rows top-down), for hosts that draw it.
    unsigned frameTexture() const;

    /// Benchmark hook: waits until the GPU has finished all work sent so far (glFinish).
    void finish();
    /// Benchmark hook: renders `frames` frames after one warm-up frame, each followed by
    /// glFinish, and returns wall and GPU times per frame.
    FrameTimings timeFrames(const Camera& camera, int width, int height,
                            const RenderSettings& settings, int frames,
                            RenderQuality quality = RenderQuality::Full);

    const GpuUploadCounts& uploads() const;
    const GpuRayCasterOptions& options() const;
    /// The last light volume built on the GPU (lightingOnGpu), its stages timed when
    /// setTimedLighting(true); builds counts them.
    const GpuLightVolumeBuildStats& lastLightVolumeBuild() const;
    int lightVolumeBuilds() const;
    void setTimedLighting(bool timed);
    /// Bytes of the packed photons on the GPU (4 per photon, METHOD.md §2).
    std::size_t templatePackedBytes() const;
    /// GPU memory the renderer holds (textures and buffers), bytes.
    std::size_t gpuBytes() const;
    /// GL_RENDERER and GL_VERSION of the context.
    std::string contextDescription() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace diaphane::render
