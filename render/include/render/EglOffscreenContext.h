#pragma once
// A headless OpenGL context through EGL, no window system needed: Mesa's surfaceless platform
// (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe on a machine without a GPU), else the EGL device
// platform (a GPU driver such as NVIDIA's). Used by the tests, the CLI's --gpu and batch
// screenshots; the GUI uses its QOpenGLWidget's context instead. Frames go to framebuffer
// objects, so the context has no surface at all.

#include <string>

namespace diaphane::render {

class EglOffscreenContext {
public:
    struct Options {
        int major = 4;
        int minor = 5;
        bool debug = true;  ///< a debug context, so KHR_debug reports every error
    };

    /// Creates a core-profile context of at least the requested version and makes it current on
    /// this thread. Throws GpuError saying what each platform answered when none works.
    EglOffscreenContext();
    explicit EglOffscreenContext(const Options& options);
    ~EglOffscreenContext();
    EglOffscreenContext(const EglOffscreenContext&) = delete;
    EglOffscreenContext& operator=(const EglOffscreenContext&) = delete;

    void makeCurrent() const;
    void doneCurrent() const;

    /// "surfaceless", "device 0", ... : where the context came from.
    const std::string& platform() const { return platform_; }
    /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)".
    const std::string& description() const { return description_; }

private:
    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    std::string platform_;
    std::string description_;
};

}  // namespace diaphane::render
