#include "render/shadow_map.hpp"

namespace lucerna {

void ShadowMap::ensure(int resolution, int cascades) {
    if (texture_ && resolution == resolution_ && cascades == cascades_) return;
    resolution_ = resolution;
    cascades_ = cascades;
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &id);
    texture_ = gl::Handle<gl::detail::delete_texture>(id);
    glTextureStorage3D(id, 1, GL_DEPTH_COMPONENT32F, resolution, resolution, cascades);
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

void ShadowMap::upload(const ShadowUniforms& uniforms) {
    if (!uniforms_) uniforms_ = gl::Buffer(sizeof(ShadowUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "shadow uniforms");
    uniforms_.update(0, sizeof uniforms, &uniforms);
}

void ShadowMap::bind_uniforms() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, BINDING_SHADOWS, uniforms_.id());
}

}  // namespace lucerna
