#pragma once
// The frame's output: an sRGB colour target and a 32-bit float depth target. Lighting is linear; the sRGB target
// encodes on write (GL_FRAMEBUFFER_SRGB), and blending happens in linear space.
#include <vector>

#include "core/image.hpp"
#include "gl/framebuffer.hpp"

namespace lucerna {

class RenderTarget {
public:
    // Re-creates the attachments only when the size changes (no per-frame allocation).
    void resize(int width, int height);
    void bind() const;
    Image read_color() const;
    // The depth buffer as floats (0 near .. 1 far), bottom row first.
    std::vector<float> read_depth() const;
    int width() const { return width_; }
    int height() const { return height_; }
    const gl::Framebuffer& framebuffer() const { return framebuffer_; }

private:
    gl::Framebuffer framebuffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace lucerna
