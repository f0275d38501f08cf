#pragma once
#include "core/image.hpp"
#include "gl/handle.hpp"

namespace lucerna::gl {

struct TextureDesc {
    GLenum target = GL_TEXTURE_2D;
    int width = 1;
    int height = 1;
    GLenum internal_format = GL_RGBA8;
    int levels = 1;  // 0 = full mip chain
    GLenum min_filter = GL_LINEAR;
    GLenum mag_filter = GL_LINEAR;
    GLenum wrap = GL_REPEAT;
    float anisotropy = 1.0f;  // clamped to the driver's maximum
    const char* debug_name = nullptr;
    // > 1: a multisampled render target (GL_TEXTURE_2D_MULTISAMPLE, fixed sample locations; no filtering, no mips).
    int samples = 1;
};

// A 2D texture with immutable storage (glTextureStorage2D).
class Texture {
public:
    Texture() = default;
    explicit Texture(const TextureDesc& desc);
    // RGBA8 image (bottom row first) into level 0; mipmaps generated when the texture has more than one level.
    void upload(const Image& image);
    void set_wrap(GLenum wrap);
    // GL_TEXTURE_MAX_ANISOTROPY, clamped to the driver's maximum (1: off; no-op without the extension).
    void set_anisotropy(float anisotropy);

    GLuint id() const { return handle_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }
    GLenum format() const { return format_; }
    int samples() const { return samples_; }
    explicit operator bool() const { return bool(handle_); }

    static int full_mip_levels(int width, int height);

private:
    Handle<detail::delete_texture> handle_;
    int width_ = 0, height_ = 0, levels_ = 1, samples_ = 1;
    GLenum format_ = GL_RGBA8;
};

}  // namespace lucerna::gl
