#pragma once
#include <cstddef>
#include <span>

#include "gl/handle.hpp"

namespace lucerna::gl {

// An immutable-storage buffer (glNamedBufferStorage). Dynamic buffers keep GL_DYNAMIC_STORAGE_BIT so they can be
// updated with update(); growing one means making a new Buffer.
class Buffer {
public:
    Buffer() = default;
    Buffer(std::size_t size, const void* data, GLbitfield flags, const char* debug_name = nullptr);
    template <typename T>
    static Buffer from(std::span<const T> items, GLbitfield flags = 0, const char* debug_name = nullptr) {
        return Buffer(items.size_bytes(), items.data(), flags, debug_name);
    }

    void update(std::size_t offset, std::size_t size, const void* data);
    GLuint id() const { return handle_.id(); }
    std::size_t size() const { return size_; }
    explicit operator bool() const { return bool(handle_); }

private:
    Handle<detail::delete_buffer> handle_;
    std::size_t size_ = 0;
};

}  // namespace lucerna::gl
