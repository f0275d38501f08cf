#pragma once
// The frame's output: an sRGB colour target and a 32-bit float depth target. Lighting is linear; the sRGB target
// encodes on write (GL_FRAMEBUFFER_SRGB), and blending happens in linear space. With HDR on (exposure or tone
// mapping) the passes draw into a linear RGBA16F target sharing the depth, and the tone-map pass writes the sRGB one.
#include <vector>

#include "core/image.hpp"
#include "gl/framebuffer.hpp"

namespace lucerna {

class RenderTarget {
public:
    // Re-creates the attachments only when the size changes (no per-frame allocation).
    void resize(int width, int height);
    // Allocates (or frees) the HDR target; nothing happens when it is already so.
    void set_hdr(bool on);
    bool hdr() const { return hdr_.id() != 0; }
    // Where the passes draw: the HDR target when on, else the sRGB target.
    void bind() const;
    void bind_output() const;  // the sRGB target (the tone-map pass)
    const gl::Texture& hdr_color() const { return hdr_.color(0); }
    const gl::Framebuffer& draw_framebuffer() const { return hdr() ? hdr_ : framebuffer_; }
    Image read_color() const;
    // The depth buffer as floats (0 near .. 1 far), bottom row first.
    std::vector<float> read_depth() const;
    int width() const { return width_; }
    int height() const { return height_; }
    const gl::Framebuffer& framebuffer() const { return framebuffer_; }

private:
    void make_hdr();
    gl::Framebuffer framebuffer_;
    gl::Framebuffer hdr_;
    int width_ = 0, height_ = 0;
};

}  // namespace lucerna
