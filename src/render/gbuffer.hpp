#pragma once
// The deferred path's targets: the G-buffer (albedo+shininess hi, specular+shininess lo, octahedral normal; depth is
// the final target's, shared) and a float target where point-light volumes add up their light. Layout and sizes:
// docs/gbuffer.md. Re-created only on resize.
#include "gl/framebuffer.hpp"

namespace lucerna {

class GBuffer {
public:
    static constexpr GLenum kAlbedoFormat = GL_SRGB8_ALPHA8;
    static constexpr GLenum kSpecularFormat = GL_SRGB8_ALPHA8;
    static constexpr GLenum kNormalFormat = GL_RG16;
    static constexpr int kBytesPerPixel = 4 + 4 + 4 + 4;  // three colour targets + the shared DEPTH32F

    // `depth` is the frame's depth texture; must be called again whenever that target is re-created. The targets
    // have as many samples as it has (MSAA).
    // `depth_generation` tells re-created depth textures apart (GL may give a new texture a freed one's name).
    void resize(int width, int height, const gl::Texture& depth, unsigned depth_generation);
    const gl::Framebuffer& geometry() const { return geometry_; }
    const gl::Framebuffer& lights() const { return lights_; }
    // Binds the G-buffer targets and `depth` to their units (UNIT_GBUFFER_* in shaders/common/bindings.h).
    void bind_textures(const gl::Texture& depth) const;
    // Unbinds them again, so passes that then write depth have no feedback loop.
    void unbind_textures() const;
    const gl::Texture& light_accumulation() const { return lights_.color(0); }
    // With MSAA the accumulation's own one-sample depth-stencil (empty without: it shares the frame's).
    const gl::Texture& light_accumulation_depth() const { return lights_.depth(); }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    gl::Framebuffer geometry_;
    gl::Framebuffer lights_;
    int width_ = 0, height_ = 0;
    GLuint depth_id_ = 0;
    unsigned depth_generation_ = ~0u;
};

}  // namespace lucerna
