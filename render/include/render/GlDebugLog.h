#pragma once
// The third error channel of STYLE.md: GL errors through a KHR_debug callback. Installed on
// the current context for the lifetime of this object, with synchronous output so a message
// arrives inside the call that caused it. The renderer checks errorCount() after each frame
// and refuses to return an image made while an error occurred.

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace diaphane::render {

class GlDebugLog {
public:
    struct Message {
        GLenum source = 0;
        GLenum type = 0;
        GLenum severity = 0;
        GLuint id = 0;
        std::string text;
    };

    /// Installs the callback when the context offers debug output (GL 4.3+ or KHR_debug).
    /// echoErrors: also print each error to stderr as it happens.
    explicit GlDebugLog(bool echoErrors = true);
    ~GlDebugLog();
    GlDebugLog(const GlDebugLog&) = delete;
    GlDebugLog& operator=(const GlDebugLog&) = delete;

    /// Whether the callback is installed (false on a context without debug output).
    bool active() const { return active_; }
    /// GL_DEBUG_TYPE_ERROR messages so far.
    int errorCount() const { return errorCount_; }
    /// Errors kept (the first kMaxKept), oldest first.
    const std::vector<Message>& errors() const { return errors_; }
    /// Other messages kept (performance, portability, ...), oldest first.
    const std::vector<Message>& warnings() const { return warnings_; }
    /// The text of error number n (0-based), or "" when not kept.
    std::string errorText(int n) const;

    static constexpr int kMaxKept = 64;

private:
    static void GLAPIENTRY callback(GLenum source, GLenum type, GLuint id, GLenum severity,
                                    GLsizei length, const GLchar* message, const void* user);
    void receive(Message m);

    bool active_ = false;
    bool echo_ = true;
    int errorCount_ = 0;
    std::vector<Message> errors_;
    std::vector<Message> warnings_;
};

}  // namespace diaphane::render
