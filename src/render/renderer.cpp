#include "render/renderer.hpp"

#include "gl/pipeline_state.hpp"

namespace lucerna {

Renderer::Renderer(const std::filesystem::path& shader_root) : shaders_(shader_root) {}
Renderer::~Renderer() = default;

void Renderer::resize(int width, int height) {
    target_.resize(width, height);
    gbuffer_.resize(width, height, target_.framebuffer().depth());
}

std::array<RenderPass*, 8> Renderer::frame_passes(const RenderSettings& settings) {
    RenderPass* forward = settings.forward_multipass ? static_cast<RenderPass*>(&multipass_forward_pass_)
                                                     : static_cast<RenderPass*>(&forward_pass_);
    // Deferred meshes first: they fill the depth buffer that forward and transparent meshes then test against.
    // The depth pre-pass and light culling (when asked for) follow: tiled culling reads the whole opaque depth.
    // Tone mapping (when asked for) is last.
    return {&gbuffer_pass_, &depth_prepass_, &light_cull_pass_,  &light_volume_pass_,
            &compose_pass_, forward,         &transparent_pass_, &tonemap_pass_};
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

void Renderer::clear(const RenderSettings& settings) {
    target_.bind();
    gl::apply(gl::PipelineState{});  // clears honour the depth and colour write masks
    const glm::vec4 color(settings.clear_color, 1.0f);
    glClearNamedFramebufferfv(target_.draw_framebuffer().id(), GL_COLOR, 0, &color.x);
    const float one = 1.0f;
    glClearNamedFramebufferfv(target_.draw_framebuffer().id(), GL_DEPTH, 0, &one);
}

void Renderer::prepare_frame(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    resources_.sync(scene, settings.toggles);
    upload_lights(scene);
    frame_.upload(frame_uniforms(scene, camera, settings), light_scratch_);
    frame_.bind();
    build_draw_lists(scene, resources_, camera.eye, settings.mode, lists_);
}

const FrameStats& Renderer::stats() const {
    if (stats_.light_culled && !light_stats_read_) {
        light_cull_pass_.fill_stats(stats_);
        light_stats_read_ = true;
    }
    return stats_;
}

void Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    stats_.reset();
    light_stats_read_ = false;
    timer_.begin_frame();
    prepare_frame(scene, camera, settings);
    target_.set_hdr(settings.hdr());
    clear(settings);

    FrameContext frame{.shaders = shaders_,
                       .resources = resources_,
                       .lists = lists_,
                       .settings = settings,
                       .target = target_,
                       .gbuffer = gbuffer_,
                       .stats = stats_,
                       .point_lights = int(light_scratch_.size()),
                       .lights = light_scratch_,
                       .view = camera.view(),
                       .proj = camera.projection(float(target_.width()) / float(std::max(target_.height(), 1))),
                       .near_plane = camera.near_plane,
                       .far_plane = camera.far_plane};
    for (RenderPass* pass : frame_passes(settings)) {
        if (!pass->runs(frame)) continue;
        timer_.begin(pass->name());
        pass->execute(frame);
        timer_.end();
    }
}

}  // namespace lucerna
