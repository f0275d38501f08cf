#include "render/render_target.hpp"

namespace lucerna {

void RenderTarget::resize(int width, int height) {
    if (width == width_ && height == height_ && framebuffer_.id()) return;
    width_ = width;
    height_ = height;
    framebuffer_ = gl::Framebuffer::create("final target");
    framebuffer_.add_color(width, height, GL_SRGB8_ALPHA8, "final color");
    framebuffer_.set_depth(width, height, GL_DEPTH_COMPONENT32F, "final depth");
    ++depth_generation_;
    framebuffer_.finish();
    if (hdr_.id()) make_hdr();
    if (picture_.id()) make_picture();
    if (msaa_.id()) make_msaa();
}

void RenderTarget::make_msaa() {
    msaa_ = gl::Framebuffer::create("multisampled target");
    msaa_.add_color(width_, height_, msaa_hdr_ ? GL_RGBA16F : GL_SRGB8_ALPHA8, "multisampled color", samples_);
    msaa_.set_depth(width_, height_, GL_DEPTH32F_STENCIL8, "multisampled depth-stencil", samples_);
    ++depth_generation_;
    msaa_.finish();
}

void RenderTarget::set_msaa(int samples, bool hdr) {
    if (samples <= 1) hdr = false;
    if (samples == samples_ && hdr == msaa_hdr_ && (samples <= 1 || msaa_.id())) return;
    samples_ = samples;
    msaa_hdr_ = hdr;
    if (samples > 1) {
        make_msaa();
    } else {
        msaa_ = gl::Framebuffer{};
        ++depth_generation_;  // scene_depth() is the output's again
    }
}

void RenderTarget::make_picture() {
    picture_ = sharing_depth("picture target", GL_SRGB8_ALPHA8, "picture color");
    // Anti-aliasing reads it between pixels: bilinear (in linear light, after the sRGB decode), clamped at the border.
    const GLuint id = picture_.color(0).id();
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void RenderTarget::set_post_aa(bool on) {
    if (on == post_aa()) return;
    if (on)
        make_picture();
    else
        picture_ = gl::Framebuffer{};
}

// A colour target of the output's size drawing with the output's depth (the HDR and the picture targets).
gl::Framebuffer RenderTarget::sharing_depth(const char* name, GLenum format, const char* color_name) const {
    gl::Framebuffer fb = gl::Framebuffer::create(name);
    fb.add_color(width_, height_, format, color_name);
    fb.attach_depth(framebuffer_.depth());
    fb.finish();
    return fb;
}

void RenderTarget::make_hdr() {
    hdr_ = sharing_depth("hdr target", GL_RGBA16F, "hdr color");
}

void RenderTarget::set_hdr(bool on) {
    if (on == hdr()) return;
    if (on)
        make_hdr();
    else
        hdr_ = gl::Framebuffer{};
}

void RenderTarget::bind() const {
    draw_framebuffer().bind();
    glViewport(0, 0, width_, height_);
}

void RenderTarget::bind_output() const {
    framebuffer_.bind();
    glViewport(0, 0, width_, height_);
}

std::vector<float> RenderTarget::read_depth() const {
    std::vector<float> depth(std::size_t(width_) * std::size_t(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl::Framebuffer resolved;
    const gl::Texture* source = &framebuffer_.depth();
    if (msaa()) {
        // A depth blit needs the same format on both sides and takes one sample per pixel (depth is not averaged).
        resolved = gl::Framebuffer::create("resolved depth");
        resolved.set_depth(width_, height_, GL_DEPTH32F_STENCIL8, "resolved depth");
        resolved.finish();
        glBlitNamedFramebuffer(msaa_.id(), resolved.id(), 0, 0, width_, height_, 0, 0, width_, height_,
                               GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        source = &resolved.depth();
    }
    glGetTextureImage(source->id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(depth.size() * sizeof(float)),
                      depth.data());
    return depth;
}

Image RenderTarget::read_color() const {
    return framebuffer_.read_rgba8(0, width_, height_);
}

}  // namespace lucerna
