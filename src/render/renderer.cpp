#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "gl/pipeline_state.hpp"
#include "render/draw_items.hpp"
#include "render/light_shape.hpp"

namespace lucerna {

namespace {
// The scene's environment lights this frame (its default rig, Light::default_rig, then stays dark).
bool image_lighting(const Scene& scene, const RenderSettings& settings) {
    return scene.environment.on() && settings.environment_lighting;
}
}  // namespace

Renderer::Renderer(const std::filesystem::path& shader_root) : shaders_(shader_root) {
    // Cube lookups filter across face edges (GL's default clamps each face: seams in the low mips and the small
    // irradiance cube). Every engine turns it on; WebGL 2 and Vulkan always filter so.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}
Renderer::~Renderer() = default;

void Renderer::resize(int width, int height) {
    target_.resize(width, height);
    gbuffer_.resize(width, height, target_.scene_depth(), target_.depth_generation());
}

FrameUniforms Renderer::frame_uniforms(const Scene& scene, const Camera& camera, const RenderSettings& settings) const {
    FrameUniforms f{};
    const float aspect = float(target_.width()) / float(std::max(target_.height(), 1));
    f.view = camera.view();
    f.proj = camera.projection(aspect);
    f.view_proj = f.proj * f.view;
    f.inv_view_proj = glm::inverse(f.view_proj);
    // Homogeneous: an orthographic camera's eye is at infinity, in the direction towards the camera.
    f.camera_pos = camera.orthographic ? glm::vec4(-camera.forward(), 0.0f) : glm::vec4(camera.eye, 1.0f);
    f.ambient = glm::vec4(scene.ambient, 0.0f);
    std::uint32_t directional = 0;
    for (const Light& light : scene.lights) {
        if (light.type != Light::Type::Directional || directional >= kMaxDirectionalLights) continue;
        if (light.default_rig && image_lighting(scene, settings)) continue;
        f.dir_direction[directional] = glm::vec4(glm::normalize(light.direction), 0.0f);
        f.dir_color[directional] = glm::vec4(light.color * light.intensity, 0.0f);
        ++directional;
    }
    std::uint32_t environment = 0;
    if (image_lighting(scene, settings))
        environment = ENV_ON | (settings.energy_compensation ? ENV_ENERGY_COMPENSATION : 0u);
    f.counts = glm::uvec4(std::uint32_t(light_scratch_.size()), directional, std::uint32_t(settings.view), environment);
    const float turn = glm::radians(scene.environment.rotation_degrees);
    f.environment = glm::vec4(scene.environment.intensity, std::cos(turn), std::sin(turn),
                              float(std::max(environment_.prefiltered_mips() - 1, 0)));
    f.viewport = glm::vec4(float(target_.width()), float(target_.height()), 1.0f / float(target_.width()),
                           1.0f / float(target_.height()));
    return f;
}

void Renderer::upload_lights(const Scene& scene, const RenderSettings& settings) {
    light_scratch_.clear();
    shadow_candidates_.clear();
    shadow_candidate_index_.clear();
    for (const Light& light : scene.lights) {
        if (!light.local() || (light.default_rig && image_lighting(scene, settings))) continue;
        const bool inverse_square = light.falloff == Light::Falloff::InverseSquare;
        const glm::vec4 spot = light.type == Light::Type::Spot
                                   ? spot_record(light.spot_axis, light.inner_cone, light.outer_cone)
                                   : ls_point_spot();
        const int falloff = inverse_square ? LIGHT_FALLOFF_INVERSE_SQUARE : LIGHT_FALLOFF_WINDOW;
        // No shadow slot yet (prepare_shadows gives the chosen lights theirs).
        light_scratch_.push_back({glm::vec4(light.position, light.radius),
                                  glm::vec4(light.color * light.intensity, ls_pack_falloff(falloff, -1)), spot});
        if (light.casts_shadows && light.intensity > 0.0f) {
            shadow_candidates_.push_back(
                {.position = light.position,
                 .radius = light.radius,
                 .spot = spot,
                 .brightness = local_shadow_brightness(light.color * light.intensity, inverse_square, light.radius)});
            shadow_candidate_index_.push_back(int(light_scratch_.size()) - 1);
        }
    }
}

void Renderer::prepare_shadows(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    shadows_.prepare({.scene = scene,
                      .camera = camera,
                      .settings = settings,
                      .aspect = float(target_.width()) / float(std::max(target_.height(), 1)),
                      .screen_pixels = target_.width() * target_.height(),
                      .lists = lists_,
                      .image_lighting = image_lighting(scene, settings),
                      .casters_version = resources_.version() + shaders_.reloads(),
                      .posed = resources_.deformer().pending() > 0,
                      .local = shadow_candidates_,
                      .local_index = shadow_candidate_index_},
                     light_scratch_);
}

void Renderer::clear(const RenderSettings& settings) {
    target_.bind();
    gl::apply(gl::PipelineState{});  // clears honour the depth and colour write masks
    const glm::vec4 color =
        settings.background == Background::Transparent ? glm::vec4(0.0f) : glm::vec4(settings.clear_color, 1.0f);
    glClearNamedFramebufferfv(target_.draw_framebuffer().id(), GL_COLOR, 0, &color.x);
    if (target_.msaa())
        glClearNamedFramebufferfi(target_.draw_framebuffer().id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
    else {
        const float one = 1.0f;
        glClearNamedFramebufferfv(target_.draw_framebuffer().id(), GL_DEPTH, 0, &one);
    }
}

void Renderer::prepare_frame(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    resources_.sync(scene, settings.toggles, settings.anisotropy);
    environment_.sync(shaders_, scene.environment.on() ? scene.environment.map : nullptr);
    upload_lights(scene, settings);
    build_draw_lists(scene, resources_, camera.eye, settings.mode, lists_);
    // After the lists (without opaque casters there is no shadow step), before the lights go up (their shadow slots).
    prepare_shadows(scene, camera, settings);
    frame_.upload(frame_uniforms(scene, camera, settings), light_scratch_);
    frame_.bind();
    environment_.bind(true);
}

const FrameStats& Renderer::stats() const {
    if (stats_.light_culled && !light_stats_read_) {
        if (oracle_lists())
            passes_.oracle_lists.fill_stats(stats_);
        else
            passes_.light_cull.fill_stats(stats_);
        light_stats_read_ = true;
    }
    if (stats_.msaa_edges_counted && !edge_stats_read_) {
        stats_.msaa_edge_pixels = passes_.msaa_edges.marked_pixels();
        edge_stats_read_ = true;
    }
    return stats_;
}

FrameFacts Renderer::frame_facts(const RenderSettings& settings) const {
    return {.settings = settings,
            .forward_opaque = !lists_.forward_opaque.empty(),
            .deferred_opaque = !lists_.deferred_opaque.empty(),
            .transparent = !lists_.transparent.empty(),
            .alpha_tested = !alpha_tested_items(lists_.forward_opaque).empty() ||
                            !alpha_tested_items(lists_.deferred_opaque).empty(),
            .point_lights = int(light_scratch_.size()),
            .deform = int(resources_.deformer().pending()),
            .environment = environment_.on(),
            .shading_model = resources_.shading_model_define(),
            .clearcoat = resources_.any_clearcoat(),
            .shadow_cascades = shadows_.cascades(),
            .shadow_redraw = shadows_.cascade_redraw(),
            .shadowed_local_lights = int(shadows_.local().lights.size()),
            .shadow_faces_to_draw = shadows_.faces_to_draw(),
            .width = target_.width(),
            .height = target_.height()};
}

FrameContext Renderer::frame_context(const Camera& camera, const RenderSettings& settings, FrameStats& stats) {
    return {.shaders = shaders_,
            .resources = resources_,
            .deformer = resources_.deformer(),
            .lists = lists_,
            .settings = settings,
            .target = target_,
            .gbuffer = gbuffer_,
            .stats = stats,
            .point_lights = int(light_scratch_.size()),
            .lights = light_scratch_,
            .view = camera.view(),
            .proj = camera.projection(float(target_.width()) / float(std::max(target_.height(), 1))),
            .near_plane = camera.near_plane,
            .far_plane = camera.far_plane,
            .environment_mips = environment_.prefiltered_mips(),
            .shadows = shadows_};
}

void Renderer::bind_target(PassTarget target, bool clear) {
    const gl::Framebuffer* fb = nullptr;
    switch (target) {
        case PassTarget::None:
            return;
        case PassTarget::Color:
            fb = &target_.draw_framebuffer();
            break;
        case PassTarget::GBuffer:
            gbuffer_.resize(target_.width(), target_.height(), target_.scene_depth(), target_.depth_generation());
            fb = &gbuffer_.geometry();
            break;
        case PassTarget::LightAccumulation:
            fb = &gbuffer_.lights();
            break;
        case PassTarget::Picture:
            fb = &target_.picture_framebuffer();
            break;
        case PassTarget::Output:
            fb = &target_.framebuffer();
            break;
    }
    fb->bind();
    glViewport(0, 0, target_.width(), target_.height());
    if (!clear) return;
    const float zero[4] = {0, 0, 0, 0};
    // Clears honour the colour write mask, which is still the previous step's (the MSAA classification writes none).
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    for (int i = 0; i < fb->color_count(); ++i) glClearNamedFramebufferfv(fb->id(), GL_COLOR, i, zero);
}

// Binds (or unbinds) what a step samples or reads. Textures are unbound after the step so that a later pass that
// writes them (depth above all) has no feedback loop; the light grid's buffers are bound by whoever reads them.
void Renderer::bind_resource(FrameResource resource, bool bind) {
    auto unit = [bind](GLuint index, const gl::Texture& texture) { glBindTextureUnit(index, bind ? texture.id() : 0); };
    switch (resource) {
        case FrameResource::Color:
            unit(UNIT_HDR_COLOR, target_.scene_color());
            break;
        case FrameResource::Depth:
            unit(UNIT_GBUFFER_DEPTH, target_.scene_depth());
            break;
        case FrameResource::GBufferAlbedo:
            unit(UNIT_GBUFFER_ALBEDO, gbuffer_.geometry().color(0));
            break;
        case FrameResource::GBufferSpecular:
            unit(UNIT_GBUFFER_SPECULAR, gbuffer_.geometry().color(1));
            break;
        case FrameResource::GBufferNormal:
            unit(UNIT_GBUFFER_NORMAL, gbuffer_.geometry().color(2));
            break;
        case FrameResource::LightAccumulation:
            unit(UNIT_LIGHT_ACCUMULATION, gbuffer_.light_accumulation());
            break;
        case FrameResource::LightGrid:
            if (bind && oracle_lists())
                passes_.oracle_lists.bind_lists();
            else if (bind)
                passes_.light_cull.bind_lists();
            break;
        case FrameResource::Environment:
            break;  // bound for the whole frame (prepare_frame)
        case FrameResource::Picture:
            unit(UNIT_PICTURE, target_.picture_color());
            break;
        case FrameResource::Output:
            break;  // read back after the frame, never sampled
        case FrameResource::EdgeMask:
            if (bind) passes_.msaa_edges.bind_list();  // the stencil is tested; the list drawn from
            break;
        case FrameResource::Vertices:
            break;  // vertex buffers, bound by the draws
        case FrameResource::ShadowMap:
            glBindTextureUnit(UNIT_SHADOW_MAP, bind ? shadows_.map().texture() : 0);
            break;
    }
}

void Renderer::execute(const FramePlan& plan, FrameContext& frame, bool timed) {
    for (const PlannedPass& step : plan.steps) {
        if (timed) timer_.begin(step.name());
        bind_target(step.target, step.clear_target);
        for (FrameResource r : step.samples) bind_resource(r, true);
        if (step.reads_resource(FrameResource::LightGrid)) bind_resource(FrameResource::LightGrid, true);
        if (step.reads_resource(FrameResource::EdgeMask)) bind_resource(FrameResource::EdgeMask, true);
        gl::apply(step.state);
        static const gl::Program kNoProgram;  // CPU steps (PassDraws::Upload) have none
        const gl::Program& program = step.program == ProgramKey{} ? kNoProgram : frame.use_program(step.program);
        step.pass->execute(frame, step, program);
        for (FrameResource r : step.samples) bind_resource(r, false);
        if (timed) timer_.end();
    }
}

FramePlan Renderer::plan(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    if (settings.culling == LightCulling::Oracle && settings.multisampled())
        throw Error("the oracle mode's lists are per pixel: it renders single-sampled only (MSAA 1), not " +
                    std::to_string(settings.msaa) + " samples");
    prepare_frame(scene, camera, settings);
    // With MSAA the multisampled target holds the HDR colour (no single-sampled HDR target).
    target_.set_msaa(settings.msaa, settings.hdr());
    target_.set_hdr(settings.hdr() && !settings.multisampled());
    target_.set_post_aa(settings.fxaa());
    return plan_frame(frame_facts(settings), passes_);
}

void Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    stats_.reset();
    light_stats_read_ = false;
    edge_stats_read_ = false;
    timer_.begin_frame();
    plan_ = plan(scene, camera, settings);
    clear(settings);
    FrameContext frame = frame_context(camera, settings, stats_);
    stats_.shadowed_local_lights = int(shadows_.local().lights.size());
    stats_.shadowed_lights = (shadows_.cascades() > 0 ? 1 : 0) + stats_.shadowed_local_lights;
    stats_.shadow_cascades = shadows_.cascades();
    stats_.shadow_faces = int(shadows_.local().faces.size());
    stats_.shadow_faces_hidden = shadows_.faces_hidden();
    stats_.shadow_map_bytes = shadows_.any() ? shadows_.map().bytes() : 0;
    execute(plan_, frame, true);
    shadows_.frame_done();  // the shadow step (if planned) drew what the cache lacked
}

double Renderer::lights_tested_per_pixel(const DepthImage& depth) const {
    if (!stats_.light_culled) return 0.0;
    return oracle_lists() ? passes_.oracle_lists.mean_list_per_pixel() : passes_.light_cull.mean_list_per_pixel(depth);
}

FrameMemory Renderer::memory() const {
    const std::size_t list_bytes = !stats_.light_culled ? 0
                                   : oracle_lists()     ? passes_.oracle_lists.list_bytes()
                                                        : passes_.light_cull.list_bytes();
    return measure_frame_memory(plan_, target_, gbuffer_, list_bytes, shadows_.any() ? shadows_.map().bytes() : 0);
}

std::uint64_t Renderer::count_fragments(const Scene& scene, const Camera& camera) {
    RenderSettings settings;
    settings.mode = ModeOverride::AllForward;
    prepare_frame(scene, camera, settings);
    target_.set_msaa(1, false);  // fragments, not samples: a single-sampled target whatever the last frame had
    FramePlan plan{.facts = frame_facts(settings), .steps = {}};
    if (plan.facts.deform > 0) plan.steps.push_back(passes_.deform.plan(plan.facts));
    plan.steps.push_back(passes_.depth_complexity.plan(plan.facts));
    FrameStats stats;
    FrameContext frame = frame_context(camera, settings, stats);
    execute(plan, frame, false);
    return passes_.depth_complexity.fragments();
}

}  // namespace lucerna
