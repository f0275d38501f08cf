#pragma once
// The frame's output: an sRGB colour target and a 32-bit float depth target. Lighting is linear; the sRGB target
// encodes on write (GL_FRAMEBUFFER_SRGB), and blending happens in linear space. With HDR on (exposure or tone
// mapping) the passes draw into a linear RGBA16F target sharing the depth, and the tone-map pass writes the sRGB one.
// With a post-process anti-aliasing step, the picture is made in a second sRGB target (sharing the depth too) that
// the step reads and filters into the output.
// With MSAA (samples > 1) the passes draw into a multisampled target instead (colour RGBA16F with HDR, else sRGB8;
// depth 32F with an 8-bit stencil, which the deferred steps use to mark the pixels they shade per sample), and a
// resolve step writes the output (or the picture) from it.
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
    // Allocates (or frees) the picture target read by the anti-aliasing step.
    void set_post_aa(bool on);
    bool post_aa() const { return picture_.id() != 0; }
    // Allocates (or frees) the multisampled target: `samples` 1 frees it; `hdr` picks its colour format.
    void set_msaa(int samples, bool hdr);
    int samples() const { return samples_; }
    bool msaa() const { return samples_ > 1; }
    // Where the passes draw: the multisampled target, else the HDR target when on, else the picture target
    // (anti-aliasing), else the output.
    void bind() const;
    void bind_output() const;  // the sRGB target (the tone-map pass)
    // What the tone-map or resolve step reads: the multisampled colour, else the HDR colour.
    const gl::Texture& hdr_color() const { return hdr_.color(0); }  // with hdr()
    const gl::Texture& scene_color() const { return msaa() ? msaa_.color(0) : hdr_.color(0); }
    // The depth every drawing pass tests against (multisampled with MSAA).
    const gl::Texture& scene_depth() const { return msaa() ? msaa_.depth() : framebuffer_.depth(); }
    // Counts the depth textures made: targets sharing scene_depth() re-attach when it changes.
    unsigned depth_generation() const { return depth_generation_; }
    const gl::Framebuffer& draw_framebuffer() const { return msaa() ? msaa_ : hdr() ? hdr_ : picture_framebuffer(); }

    // The sRGB picture before anti-aliasing (the output itself without it): where the tone-map step writes.
    const gl::Framebuffer& picture_framebuffer() const { return post_aa() ? picture_ : framebuffer_; }
    const gl::Texture& picture_color() const { return picture_.color(0); }
    Image read_color() const;
    // The depth buffer as floats (0 near .. 1 far), bottom row first (with MSAA one sample of each pixel, as a
    // depth blit resolves it).
    std::vector<float> read_depth() const;
    int width() const { return width_; }
    int height() const { return height_; }
    const gl::Framebuffer& framebuffer() const { return framebuffer_; }

private:
    gl::Framebuffer sharing_depth(const char* name, GLenum format, const char* color_name) const;
    void make_hdr();
    void make_picture();
    void make_msaa();
    gl::Framebuffer framebuffer_;
    gl::Framebuffer msaa_;
    int samples_ = 1;
    unsigned depth_generation_ = 0;
    bool msaa_hdr_ = false;
    gl::Framebuffer hdr_;
    gl::Framebuffer picture_;
    int width_ = 0, height_ = 0;
};

}  // namespace lucerna
