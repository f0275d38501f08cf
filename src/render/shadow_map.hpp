#pragma once
// The cascaded shadow map's GL side: one DEPTH32F 2D-array texture (a layer per cascade, compared in hardware:
// sampler2DArrayShadow with linear filtering gives 2x2 PCF per lookup), a framebuffer to draw a layer, and the
// uniform block the shaders read (ShadowUniforms). Re-created only when the resolution or the cascade count changes.
#include "gl/buffer.hpp"
#include "gl/handle.hpp"
#include "render/gpu_layouts.hpp"
#include "render/shadow_cascades.hpp"

namespace lucerna {

class ShadowMap {
public:
    // Makes the texture `resolution` x `resolution` x `cascades` (kept when unchanged).
    void ensure(int resolution, int cascades);
    // Draws into cascade `layer`: attaches it, binds the framebuffer, sets the viewport, clears depth.
    void begin_layer(int layer) const;
    // The uniforms for this frame (info.x = 0 turns shadows off in the shaders), bound at BINDING_SHADOWS.
    void upload(const ShadowUniforms& uniforms);
    void bind_uniforms() const;
    GLuint texture() const { return texture_.id(); }
    int resolution() const { return resolution_; }
    int cascades() const { return cascades_; }
    std::size_t bytes() const {
        return std::size_t(resolution_) * std::size_t(resolution_) * std::size_t(cascades_) * 4;
    }

private:
    gl::Handle<gl::detail::delete_texture> texture_;
    gl::Handle<gl::detail::delete_framebuffer> framebuffer_;
    gl::Buffer uniforms_;
    int resolution_ = 0, cascades_ = 0;
};

}  // namespace lucerna
