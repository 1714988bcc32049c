#include "render/GlDebugLog.h"

#include <cstdio>

namespace diaphane::render {

GlDebugLog::GlDebugLog(bool echoErrors) : echo_(echoErrors) {
    if (!(epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&GlDebugLog::callback, this);
    // Notifications (buffer placement hints and the like) are noise.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                          GL_FALSE);
    active_ = true;
}

GlDebugLog::~GlDebugLog() {
    if (!active_) return;
    glDebugMessageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
}

std::string GlDebugLog::errorText(int n) const {
    return n >= 0 && n < int(errors_.size()) ? errors_[std::size_t(n)].text : std::string();
}

void GLAPIENTRY GlDebugLog::callback(GLenum source, GLenum type, GLuint id, GLenum severity,
                                     GLsizei length, const GLchar* message, const void* user) {
    Message m{source, type, severity, id,
              length >= 0 ? std::string(message, std::size_t(length)) : std::string(message)};
    static_cast<GlDebugLog*>(const_cast<void*>(user))->receive(std::move(m));
}

void GlDebugLog::receive(Message m) {
    if (m.type == GL_DEBUG_TYPE_ERROR) {
        ++errorCount_;
        if (echo_) std::fprintf(stderr, "GL error: %s\n", m.text.c_str());
        if (int(errors_.size()) < kMaxKept) errors_.push_back(std::move(m));
        return;
    }
    if (int(warnings_.size()) < kMaxKept) warnings_.push_back(std::move(m));
}

}  // namespace diaphane::render
