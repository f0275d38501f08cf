#include "gl/framebuffer.hpp"

#include "core/error.hpp"

namespace lucerna::gl {

namespace {
// Render targets are sampled texel for texel (texelFetch) or blitted: one level, nearest, clamped.
TextureDesc attachment(int width, int height, GLenum internal_format, const char* debug_name, int samples) {
    return TextureDesc{.width = width,
                       .height = height,
                       .internal_format = internal_format,
                       .levels = 1,
                       .min_filter = GL_NEAREST,
                       .mag_filter = GL_NEAREST,
                       .wrap = GL_CLAMP_TO_EDGE,
                       .debug_name = debug_name,
                       .samples = samples};
}

bool has_stencil(GLenum format) {
    return format == GL_DEPTH32F_STENCIL8 || format == GL_DEPTH24_STENCIL8;
}
}  // namespace

Framebuffer Framebuffer::create(const char* debug_name) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    Framebuffer fb;
    fb.handle_ = Handle<detail::delete_framebuffer>(id);
    if (debug_name) label(GL_FRAMEBUFFER, id, debug_name);
    return fb;
}

const Texture& Framebuffer::add_color(int width, int height, GLenum internal_format, const char* debug_name,
                                      int samples) {
    colors_.emplace_back(attachment(width, height, internal_format, debug_name, samples));
    glNamedFramebufferTexture(handle_.id(), GLenum(GL_COLOR_ATTACHMENT0 + colors_.size() - 1), colors_.back().id(), 0);
    return colors_.back();
}

const Texture& Framebuffer::set_depth(int width, int height, GLenum internal_format, const char* debug_name,
                                      int samples) {
    depth_ = Texture(attachment(width, height, internal_format, debug_name, samples));
    attach_depth(depth_);
    return depth_;
}

void Framebuffer::attach_depth(const Texture& depth) {
    glNamedFramebufferTexture(
        handle_.id(), has_stencil(depth.format()) ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, depth.id(), 0);
}

void Framebuffer::finish() {
    std::vector<GLenum> draw_buffers;
    for (int i = 0; i < int(colors_.size()); ++i) draw_buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    if (draw_buffers.empty())
        glNamedFramebufferDrawBuffer(handle_.id(), GL_NONE);
    else
        glNamedFramebufferDrawBuffers(handle_.id(), GLsizei(draw_buffers.size()), draw_buffers.data());
    GLenum status = glCheckNamedFramebufferStatus(handle_.id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("internal: framebuffer incomplete (status 0x" + std::to_string(status) + ")");
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, handle_.id());
}

Image Framebuffer::read_rgba8(int index, int width, int height) const {
    Image image(width, height, 4);
    glNamedFramebufferReadBuffer(handle_.id(), GLenum(GL_COLOR_ATTACHMENT0 + index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, handle_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return image;
}

}  // namespace lucerna::gl
