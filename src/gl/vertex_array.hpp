#pragma once
#include "gl/handle.hpp"

namespace lucerna::gl {

class VertexArray {
public:
    VertexArray() = default;
    static VertexArray create(const char* debug_name = nullptr) {
        GLuint id = 0;
        glCreateVertexArrays(1, &id);
        VertexArray vao;
        vao.handle_ = Handle<detail::delete_vertex_array>(id);
        if (debug_name) label(GL_VERTEX_ARRAY, id, debug_name);
        return vao;
    }
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return bool(handle_); }

private:
    Handle<detail::delete_vertex_array> handle_;
};

}  // namespace lucerna::gl
