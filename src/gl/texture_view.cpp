#include "gl/texture_view.hpp"

#include <algorithm>

namespace lucerna::gl {

TextureView make_opaque_rgba8_view(const Texture& texture) {
    const GLenum format = texture.format();
    if (format != GL_SRGB8_ALPHA8 && format != GL_RGBA8) return {};
    GLint levels = 1;
    glGetTextureParameteriv(texture.id(), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    GLuint view = 0;
    glGenTextures(1, &view);  // a view needs a name that was never bound, so not glCreateTextures
    glTextureView(view, GL_TEXTURE_2D, texture.id(), GL_RGBA8, 0, GLuint(std::max(levels, 1)), 0, 1);
    glTextureParameteri(view, GL_TEXTURE_SWIZZLE_A, GL_ONE);
    glTextureParameteri(view, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    return TextureView(view);
}

}  // namespace lucerna::gl
