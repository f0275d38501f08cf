#include "gl/texture.hpp"

#include <algorithm>
#include <bit>

#include "core/error.hpp"

namespace lucerna::gl {

int Texture::full_mip_levels(int width, int height) {
    return int(std::bit_width(unsigned(std::max(1, std::max(width, height)))));
}

Texture::Texture(const TextureDesc& desc)
    : width_(desc.width), height_(desc.height), samples_(desc.samples), format_(desc.internal_format) {
    GLuint id = 0;
    if (desc.samples > 1) {
        // Fixed sample locations: every attachment of a target samples the same points (the resolve and the
        // per-sample passes rely on it).
        glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id);
        handle_ = Handle<detail::delete_texture>(id);
        glTextureStorage2DMultisample(id, desc.samples, desc.internal_format, desc.width, desc.height, GL_TRUE);
        if (desc.debug_name) label(GL_TEXTURE, id, desc.debug_name);
        return;
    }
    levels_ = desc.levels > 0 ? desc.levels : full_mip_levels(desc.width, desc.height);
    glCreateTextures(desc.target, 1, &id);
    handle_ = Handle<detail::delete_texture>(id);
    glTextureStorage2D(id, levels_, desc.internal_format, desc.width, desc.height);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GLint(desc.min_filter));
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GLint(desc.mag_filter));
    set_wrap(desc.wrap);
    if (desc.anisotropy > 1.0f) set_anisotropy(desc.anisotropy);
    if (desc.debug_name) label(GL_TEXTURE, id, desc.debug_name);
}

void Texture::set_anisotropy(float anisotropy) {
    if (!epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic")) return;
    float max_aniso = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
    glTextureParameterf(handle_.id(), GL_TEXTURE_MAX_ANISOTROPY, std::clamp(anisotropy, 1.0f, max_aniso));
}

void Texture::set_wrap(GLenum wrap) {
    glTextureParameteri(handle_.id(), GL_TEXTURE_WRAP_S, GLint(wrap));
    glTextureParameteri(handle_.id(), GL_TEXTURE_WRAP_T, GLint(wrap));
}

void Texture::upload(const Image& image) {
    if (image.width != width_ || image.height != height_ || image.channels != 4)
        throw Error("internal: texture upload of a " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + "x" + std::to_string(image.channels) + " image into a " +
                    std::to_string(width_) + "x" + std::to_string(height_) + " RGBA texture");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(handle_.id(), 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    if (levels_ > 1) glGenerateTextureMipmap(handle_.id());
}

}  // namespace lucerna::gl
