#include "render/renderer.hpp"

#include "scene/scene.hpp"

namespace lucerna {

Renderer::Renderer(const std::filesystem::path& shader_root) : shaders_(shader_root) {}
Renderer::~Renderer() = default;

void Renderer::resize(int width, int height) {
    target_.resize(width, height);
    deferred_.resize(target_);
}

FrameUniforms Renderer::frame_uniforms(const Scene& scene, const Camera& camera, const RenderSettings& settings) const {
    FrameUniforms f{};
    const float aspect = float(target_.width()) / float(std::max(target_.height(), 1));
    f.view = camera.view();
    f.proj = camera.projection(aspect);
    f.view_proj = f.proj * f.view;
    f.inv_view_proj = glm::inverse(f.view_proj);
    f.camera_pos = glm::vec4(camera.eye, 1.0f);
    f.ambient = glm::vec4(scene.ambient, 0.0f);
    std::uint32_t directional = 0;
    for (const Light& light : scene.lights) {
        if (light.type != Light::Type::Directional || directional >= kMaxDirectionalLights) continue;
        f.dir_direction[directional] = glm::vec4(glm::normalize(light.direction), 0.0f);
        f.dir_color[directional] = glm::vec4(light.color * light.intensity, 0.0f);
        ++directional;
    }
    f.counts = glm::uvec4(std::uint32_t(light_scratch_.size()), directional, std::uint32_t(settings.view), 0u);
    f.viewport = glm::vec4(float(target_.width()), float(target_.height()), 1.0f / float(target_.width()),
                           1.0f / float(target_.height()));
    return f;
}

void Renderer::upload_lights(const Scene& scene) {
    light_scratch_.clear();
    for (const Light& light : scene.lights)
        if (light.type == Light::Type::Point)
            light_scratch_.push_back(
                {glm::vec4(light.position, light.radius), glm::vec4(light.color * light.intensity, 1.0f)});
}

void Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    stats_.reset();
    timer_.begin_frame();
    upload_lights(scene);
    frame_.upload(frame_uniforms(scene, camera, settings), light_scratch_);
    frame_.bind();

    build_draw_lists(scene, camera.eye, settings.mode, lists_);

    target_.bind();
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    const glm::vec4 clear(settings.clear_color, 1.0f);
    glClearNamedFramebufferfv(target_.framebuffer().id(), GL_COLOR, 0, &clear.x);
    const float one = 1.0f;
    glClearNamedFramebufferfv(target_.framebuffer().id(), GL_DEPTH, 0, &one);

    // Deferred meshes first: they fill the depth buffer that forward and transparent meshes then test against.
    deferred_.execute(shaders_, lists_.deferred_opaque, int(light_scratch_.size()), settings, target_, timer_, stats_);

    target_.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // Opaque surfaces leave the cleared alpha (1) alone: the image is opaque whatever the shaders write there.
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    timer_.begin("forward");
    if (settings.forward_multipass)
        forward_.execute_multipass(shaders_, lists_.forward_opaque, int(light_scratch_.size()), settings, stats_);
    else
        forward_.execute(shaders_, lists_.forward_opaque, settings, stats_);
    timer_.end();

    timer_.begin("transparent");
    glEnable(GL_BLEND);
    // Blend colour over what is there; keep the target's alpha at 1 so the PNG is opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    forward_.execute(shaders_, lists_.transparent, settings, stats_);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    timer_.end();
}

}  // namespace lucerna
