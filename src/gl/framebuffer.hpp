#pragma once
#include <vector>

#include "core/image.hpp"
#include "gl/handle.hpp"
#include "gl/texture.hpp"

namespace lucerna::gl {

// A framebuffer object that owns its attachments. Attachments are textures so later passes can sample them.
class Framebuffer {
public:
    Framebuffer() = default;
    static Framebuffer create(const char* debug_name = nullptr);

    // Adds a colour attachment (index = order of calls) or the depth attachment (a depth-stencil format attaches as
    // both); returns the texture. `samples` > 1: multisampled.
    const Texture& add_color(int width, int height, GLenum internal_format, const char* debug_name = nullptr,
                             int samples = 1);
    const Texture& set_depth(int width, int height, GLenum internal_format = GL_DEPTH_COMPONENT32F,
                             const char* debug_name = nullptr, int samples = 1);
    // Shares a depth texture owned elsewhere (e.g. the forward target reusing the G-buffer's depth).
    void attach_depth(const Texture& depth);
    // Enables all colour attachments for drawing and checks completeness (throws on an incomplete framebuffer).
    void finish();

    void bind() const;
    GLuint id() const { return handle_.id(); }
    const Texture& color(int index) const { return colors_[std::size_t(index)]; }
    int color_count() const { return int(colors_.size()); }
    const Texture& depth() const { return depth_; }

    // Reads colour attachment `index` as RGBA8, bottom row first.
    Image read_rgba8(int index, int width, int height) const;

private:
    Handle<detail::delete_framebuffer> handle_;
    std::vector<Texture> colors_;
    Texture depth_;
};

}  // namespace lucerna::gl
