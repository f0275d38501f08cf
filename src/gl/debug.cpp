#include "gl/debug.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "gl/handle.hpp"

namespace lucerna::gl {

namespace {
std::atomic<int> g_errors{0};
std::atomic<bool> g_echo{false};
std::mutex g_mutex;
std::string g_last;

void GLAPIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                           const GLchar* message, const void*) {
    (void)id;
    // Compile and link failures reach the caller as exceptions with the full log (Program::build); the shader
    // compiler's debug messages repeat them and are not errors of the GL usage.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    const bool error = type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
    std::string text(message, length > 0 ? std::size_t(length) : std::char_traits<char>::length(message));
    if (error) {
        ++g_errors;
        std::lock_guard lock(g_mutex);
        g_last = text;
    }
    if (g_echo && (error || severity == GL_DEBUG_SEVERITY_MEDIUM))
        std::fprintf(stderr, "GL %s: %s\n", error ? "error" : "warning", text.c_str());
}
}  // namespace

void label(GLenum identifier, GLuint id, const char* name) {
    if (name && epoxy_gl_version() >= 43) glObjectLabel(identifier, id, -1, name);
}

void install_debug_output(bool echo) {
    g_echo = echo;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_message, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
}

int debug_error_count() {
    return g_errors;
}

const std::string& last_debug_error() {
    std::lock_guard lock(g_mutex);
    return g_last;
}

void reset_debug_errors() {
    g_errors = 0;
    std::lock_guard lock(g_mutex);
    g_last.clear();
}

}  // namespace lucerna::gl
