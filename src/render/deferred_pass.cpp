#include "render/deferred_pass.hpp"

#include "render/forward_pass.hpp"

namespace lucerna {

namespace {
constexpr unsigned kGBufferFirstUnit = 4;  // albedo 4, specular 5, normal 6, depth 7 (common/gbuffer.glsl)
constexpr unsigned kLightAccumulationUnit = 8;

// Draws a full-screen triangle (vertices made in the shader; a VAO must still be bound in core profile).
void draw_fullscreen(const gl::VertexArray& vao) {
    glBindVertexArray(vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}
}  // namespace

void DeferredPass::resize(const RenderTarget& target) {
    gbuffer_.resize(target.width(), target.height(), target.framebuffer().depth());
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
}

void DeferredPass::execute(ShaderLibrary& shaders, const std::vector<DrawItem>& items, int point_lights,
                           const RenderSettings& settings, const RenderTarget& target, GpuTimer& timer,
                           FrameStats& stats) {
    if (items.empty()) return;
    resize(target);
    const gl::Texture& depth = target.framebuffer().depth();

    // 1. Geometry: materials into the G-buffer, depth into the shared depth buffer.
    timer.begin("gbuffer");
    gbuffer_.geometry().bind();
    glViewport(0, 0, target.width(), target.height());
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < gbuffer_.geometry().color_count(); ++i)
        glClearNamedFramebufferfv(gbuffer_.geometry().id(), GL_COLOR, i, zero);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    const gl::Program& geometry = shaders.get({"mesh.vert", "gbuffer.frag", {}});
    geometry.use();
    ++stats.program_changes;
    draw_items(geometry, items, settings.toggles, stats);
    timer.end();

    // The depth buffer is read-only from here on (it is both sampled and attached).
    glDepthMask(GL_FALSE);
    gbuffer_.bind_textures(kGBufferFirstUnit, depth);

    // 2. Point lights: back faces of each light's volume where the scene lies in front of the far side.
    timer.begin("lights");
    gbuffer_.lights().bind();
    glClearNamedFramebufferfv(gbuffer_.lights().id(), GL_COLOR, 0, zero);
    if (point_lights > 0) {
        const gl::Program& lights = shaders.get({"deferred_lights.vert", "deferred_lights.frag", {}});
        lights.use();
        lights.set("u_volume_scale", volume_.enclosing_scale());
        ++stats.program_changes;
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glDepthFunc(GL_GEQUAL);
        glEnable(GL_DEPTH_CLAMP);  // far sides beyond the far plane still count
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        volume_.draw_instances(point_lights);
        ++stats.draw_calls;
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_CLAMP);
        glDepthFunc(GL_LESS);
        glCullFace(GL_BACK);
        glDisable(GL_CULL_FACE);
    }
    timer.end();

    // 3. Compose into the final target.
    timer.begin("compose");
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glBindTextureUnit(kLightAccumulationUnit, gbuffer_.light_accumulation().id());
    const gl::Program& compose = shaders.get({"fullscreen.vert", "deferred_compose.frag", {}});
    compose.use();
    ++stats.program_changes;
    draw_fullscreen(empty_vao_);
    ++stats.draw_calls;
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    // Unbind the depth texture from the sampling units so later passes that write depth have no feedback loop.
    glBindTextureUnit(kGBufferFirstUnit + 3, 0);
    timer.end();
}

}  // namespace lucerna
