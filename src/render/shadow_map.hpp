#pragma once
// The shadow maps' GL side: one DEPTH32F 2D-array texture (compared in hardware: sampler2DArrayShadow with linear
// filtering gives 2x2 PCF per lookup) whose first layers are the sun's cascades and the next ones the atlas of point
// and spot light faces (one allocation, one texture unit), a framebuffer to draw a layer or a tile of it, and the
// uniform blocks the shaders read (ShadowUniforms, LocalShadowUniforms). Re-created when the resolution changes or
// more layers are needed (it keeps extra layers rather than re-create for fewer: the caches' content survives).
#include "gl/buffer.hpp"
#include "gl/handle.hpp"
#include "render/gpu_layouts.hpp"
#include "render/shadow_cascades.hpp"

namespace lucerna {

class ShadowMap {
public:
    // Makes the texture `resolution` x `resolution` with `cascades` + `atlas_layers` layers at least.
    void ensure(int resolution, int cascades, int atlas_layers);
    // Draws into cascade `layer`: attaches it, binds the framebuffer, sets the viewport, clears depth.
    void begin_layer(int layer) const;
    // Draws into a size x size tile at `origin` of atlas layer `layer` (after the cascades): viewport and scissor
    // on it, its depth cleared. end_tiles() turns the scissor off.
    void begin_tile(int layer, glm::ivec2 origin, int size) const;
    static void end_tiles();
    // The uniforms for this frame (info.x = 0 turns the sun's shadows off in the shaders; a light without a shadow
    // slot reads no LocalShadows entry), bound at BINDING_SHADOWS and BINDING_LOCAL_SHADOWS.
    void upload(const ShadowUniforms& uniforms, const LocalShadowUniforms& local, int local_faces, int local_lights);
    void bind_uniforms() const;
    GLuint texture() const { return texture_.id(); }
    int resolution() const { return resolution_; }
    int cascades() const { return cascades_; }
    int layers() const { return layers_; }
    // Counts re-creations: a layer's content is gone when it changes (the shadow cache compares it).
    std::uint64_t generation() const { return generation_; }
    std::size_t bytes() const { return std::size_t(resolution_) * std::size_t(resolution_) * std::size_t(layers_) * 4; }

private:
    gl::Handle<gl::detail::delete_texture> texture_;
    gl::Handle<gl::detail::delete_framebuffer> framebuffer_;
    gl::Buffer uniforms_, local_uniforms_;
    int resolution_ = 0, cascades_ = 0, layers_ = 0;
    std::uint64_t generation_ = 0;
};

}  // namespace lucerna
