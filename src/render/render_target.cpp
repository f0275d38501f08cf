#include "render/render_target.hpp"

namespace lucerna {

void RenderTarget::resize(int width, int height) {
    if (width == width_ && height == height_ && framebuffer_.id()) return;
    width_ = width;
    height_ = height;
    framebuffer_ = gl::Framebuffer::create("final target");
    framebuffer_.add_color(width, height, GL_SRGB8_ALPHA8, "final color");
    framebuffer_.set_depth(width, height, GL_DEPTH_COMPONENT32F, "final depth");
    framebuffer_.finish();
}

void RenderTarget::bind() const {
    framebuffer_.bind();
    glViewport(0, 0, width_, height_);
}

std::vector<float> RenderTarget::read_depth() const {
    std::vector<float> depth(std::size_t(width_) * std::size_t(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(framebuffer_.depth().id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(depth.size() * sizeof(float)),
                      depth.data());
    return depth;
}

Image RenderTarget::read_color() const {
    return framebuffer_.read_rgba8(0, width_, height_);
}

}  // namespace lucerna
