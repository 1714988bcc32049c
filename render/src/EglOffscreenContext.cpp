#include "render/EglOffscreenContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "render/GpuError.h"

namespace diaphane::render {
namespace {

std::string eglErrorName(EGLint e) {
    switch (e) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        default: {
            char buf[32];
            std::snprintf(buf, sizeof buf, "EGL error 0x%04x", unsigned(e));
            return buf;
        }
    }
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

// eglInitialize and eglTerminate are not reference counted, and the surfaceless display is one
// per process: two contexts alive at once must not terminate each other's display.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayUsers;

bool initializeDisplay(EGLDisplay d) {
    std::lock_guard lock(gDisplayMutex);
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return false;
    ++gDisplayUsers[d];
    return true;
}

void releaseDisplay(EGLDisplay d) {
    std::lock_guard lock(gDisplayMutex);
    if (--gDisplayUsers[d] > 0) return;
    gDisplayUsers.erase(d);
    eglTerminate(d);
}

struct Candidate {
    std::string name;
    EGLDisplay display;
};

std::vector<Candidate> candidateDisplays(std::string& why) {
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_EXT_platform_base")) {
        why += "EGL lacks EGL_EXT_platform_base; ";
        return out;
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({"surfaceless", d});
    } else {
        why += "no EGL_MESA_platform_surfaceless; ";
    }
    if (hasExtension(client, "EGL_EXT_platform_device") &&
        hasExtension(client, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (eglQueryDevicesEXT(8, devices, &n)) {
            for (EGLint i = 0; i < n; ++i) {
                EGLDisplay d =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY) out.push_back({"device " + std::to_string(i), d});
            }
        }
    }
    return out;
}

}  // namespace

EglOffscreenContext::EglOffscreenContext() : EglOffscreenContext(Options{}) {}

EglOffscreenContext::EglOffscreenContext(const Options& o) {
    std::string why;
    for (const Candidate& c : candidateDisplays(why)) {
        if (!initializeDisplay(c.display)) {
            why += c.name + ": eglInitialize failed (" + eglErrorName(eglGetError()) + "); ";
            continue;
        }
        const char* ext = eglQueryString(c.display, EGL_EXTENSIONS);
        if (!hasExtension(ext, "EGL_KHR_surfaceless_context") ||
            !hasExtension(ext, "EGL_KHR_create_context")) {
            why += c.name + ": no surfaceless or versioned contexts; ";
            releaseDisplay(c.display);
            continue;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            why += c.name + ": no desktop OpenGL API; ";
            releaseDisplay(c.display);
            continue;
        }
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
            const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLint n = 0;
            if (!eglChooseConfig(c.display, want, &config, 1, &n) || n < 1) {
                why += c.name + ": no OpenGL config; ";
                releaseDisplay(c.display);
                continue;
            }
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     o.major,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     o.minor,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     o.debug ? EGL_TRUE : EGL_FALSE,
                                     EGL_NONE};
        EGLContext ctx = eglCreateContext(c.display, config, EGL_NO_CONTEXT, attributes);
        if (ctx == EGL_NO_CONTEXT) {
            why += c.name + ": eglCreateContext failed with " + eglErrorName(eglGetError()) + "; ";
            releaseDisplay(c.display);
            continue;
        }
        if (!eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
            why += c.name + ": eglMakeCurrent failed (" + eglErrorName(eglGetError()) + "); ";
            eglDestroyContext(c.display, ctx);
            releaseDisplay(c.display);
            continue;
        }
        display_ = c.display;
        context_ = ctx;
        platform_ = c.name;
        const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        description_ = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
        return;
    }
    if (why.size() >= 2) why.resize(why.size() - 2);
    throw GpuError("no headless OpenGL " + std::to_string(o.major) + "." + std::to_string(o.minor) +
                   " core context through EGL" +
                   (why.empty() ? std::string(" (no EGL display)") : " (" + why + ")"));
}

EglOffscreenContext::~EglOffscreenContext() {
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    releaseDisplay(display_);
}

void EglOffscreenContext::makeCurrent() const {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
        throw GpuError("cannot make the EGL context current (" + eglErrorName(eglGetError()) + ")");
    }
}

void EglOffscreenContext::doneCurrent() const {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace diaphane::render
