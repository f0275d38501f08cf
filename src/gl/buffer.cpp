#include "gl/buffer.hpp"

namespace lucerna::gl {

Buffer::Buffer(std::size_t size, const void* data, GLbitfield flags, const char* debug_name) : size_(size) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    handle_ = Handle<detail::delete_buffer>(id);
    // A zero-sized store is legal but some drivers warn; keep at least 16 bytes so binding ranges stay valid.
    glNamedBufferStorage(id, GLsizeiptr(size ? size : 16), size ? data : nullptr, flags);
    if (debug_name) label(GL_BUFFER, id, debug_name);
}

void Buffer::update(std::size_t offset, std::size_t size, const void* data) {
    if (size) glNamedBufferSubData(handle_.id(), GLintptr(offset), GLsizeiptr(size), data);
}

}  // namespace lucerna::gl
