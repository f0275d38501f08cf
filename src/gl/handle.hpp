#pragma once
// A move-only owner of one GL object name. Each wrapper (Buffer, Texture, ...) holds one, so a GL object is deleted
// exactly once, when its owner goes away.
#include <epoxy/gl.h>

#include <utility>

namespace lucerna::gl {

template <void (*Delete)(GLuint)>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }
    GLuint release() { return std::exchange(id_, 0); }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
inline void delete_texture(GLuint id) {
    glDeleteTextures(1, &id);
}
inline void delete_framebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
inline void delete_vertex_array(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
inline void delete_program(GLuint id) {
    glDeleteProgram(id);
}
inline void delete_shader(GLuint id) {
    glDeleteShader(id);
}
inline void delete_query(GLuint id) {
    glDeleteQueries(1, &id);
}
inline void delete_sampler(GLuint id) {
    glDeleteSamplers(1, &id);
}
}  // namespace detail

// Labels an object for debuggers and GL debug messages (no-op where KHR_debug is missing).
void label(GLenum identifier, GLuint id, const char* name);

}  // namespace lucerna::gl
