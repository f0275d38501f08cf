#include "render/shadow_map.hpp"

#include <algorithm>
#include <cstddef>

namespace lucerna {

void ShadowMap::ensure(int resolution, int cascades, int atlas_layers) {
    const int layers = std::max(cascades + atlas_layers, 1);
    // The cascades come first: a different count moves the atlas, which the cache notices by the generation.
    if (texture_ && resolution == resolution_ && cascades == cascades_ && layers <= layers_) return;
    resolution_ = resolution;
    cascades_ = cascades;
    layers_ = layers;
    ++generation_;
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &id);
    texture_ = gl::Handle<gl::detail::delete_texture>(id);
    glTextureStorage3D(id, 1, GL_DEPTH_COMPONENT32F, resolution, resolution, layers);
    // Hardware comparison (ref <= stored: lit) with bilinear filtering of the four results; outside the map: lit.
    glTextureParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(id, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTextureParameterfv(id, GL_TEXTURE_BORDER_COLOR, border);
    gl::label(GL_TEXTURE, id, "shadow map");
    if (!framebuffer_) {
        GLuint fb = 0;
        glCreateFramebuffers(1, &fb);
        framebuffer_ = gl::Handle<gl::detail::delete_framebuffer>(fb);
        glNamedFramebufferDrawBuffer(fb, GL_NONE);
        glNamedFramebufferReadBuffer(fb, GL_NONE);
        gl::label(GL_FRAMEBUFFER, fb, "shadow map");
    }
}

void ShadowMap::begin_layer(int layer) const {
    glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, texture_.id(), 0, layer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, resolution_, resolution_);
    const float one = 1.0f;
    glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &one);
}

void ShadowMap::begin_tile(int layer, glm::ivec2 origin, int size) const {
    glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, texture_.id(), 0, cascades_ + layer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(origin.x, origin.y, size, size);
    glEnable(GL_SCISSOR_TEST);
    glScissor(origin.x, origin.y, size, size);
    const float one = 1.0f;
    glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &one);  // the scissor limits it to the tile
}

void ShadowMap::end_tiles() {
    glDisable(GL_SCISSOR_TEST);
}

void ShadowMap::upload(const ShadowUniforms& uniforms, const LocalShadowUniforms& local, int local_faces,
                       int local_lights) {
    if (!uniforms_) uniforms_ = gl::Buffer(sizeof(ShadowUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "shadow uniforms");
    uniforms_.update(0, sizeof uniforms, &uniforms);
    if (!local_uniforms_)
        local_uniforms_ =
            gl::Buffer(sizeof(LocalShadowUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "local shadow uniforms");
    // Only the rows in use: a frame without shadowed lights uploads 32 bytes, not 16 KiB.
    static_assert(offsetof(LocalShadowUniforms, count) == offsetof(LocalShadowUniforms, params) + sizeof(glm::vec4));
    local_uniforms_.update(offsetof(LocalShadowUniforms, params), 2 * sizeof(glm::vec4), &local.params);
    if (local_faces > 0) {
        local_uniforms_.update(0, sizeof(glm::mat4) * std::size_t(local_faces), local.face_view_proj);
        local_uniforms_.update(offsetof(LocalShadowUniforms, face_rect), sizeof(glm::vec4) * std::size_t(local_faces),
                               local.face_rect);
        local_uniforms_.update(offsetof(LocalShadowUniforms, light), sizeof(glm::vec4) * std::size_t(local_lights),
                               local.light);
        local_uniforms_.update(offsetof(LocalShadowUniforms, light_index),
                               sizeof(glm::uvec4) * std::size_t((local_lights + 3) / 4), local.light_index);
    }
}

void ShadowMap::bind_uniforms() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, BINDING_SHADOWS, uniforms_.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, BINDING_LOCAL_SHADOWS, local_uniforms_.id());
}

}  // namespace lucerna
