#pragma once
// Renders a Scene from a Camera into an offscreen target. The renderer owns everything on the GPU: the scene's
// geometry, textures and materials (SceneResources, synced every frame), the targets, and the passes. A frame is
// a plan (render/frame_plan.hpp: plan_frame decides which passes run, with which variant and resources) that the
// renderer executes step by step on one depth buffer, binding what each step declares.
#include <filesystem>

#include "core/image.hpp"
#include "render/draw_list.hpp"
#include "render/environment_maps.hpp"
#include "render/frame_memory.hpp"
#include "render/frame_passes.hpp"
#include "render/frame_plan.hpp"
#include "render/frame_resources.hpp"
#include "render/gbuffer.hpp"
#include "render/gpu_timer.hpp"
#include "render/render_settings.hpp"
#include "render/render_target.hpp"
#include "render/scene_resources.hpp"
#include "render/shader_library.hpp"
#include "render/shadow_frame.hpp"
#include "scene/scene.hpp"

namespace lucerna {

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_root);
    ~Renderer();

    void resize(int width, int height);
    void render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    // Uploads what the scene's objects and materials need (geometry, textures with their mipmaps, the material
    // buffer), as render() does first; a render() right after finds it all there.
    void upload(const Scene& scene, const RenderSettings& settings) { resources_.sync(scene, settings.toggles); }
    // The plan render() would run for this frame, without running it (syncs the scene's GPU resources).
    FramePlan plan(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    // The plan of the last rendered frame.
    const FramePlan& last_plan() const { return plan_; }
    Image read_color() const { return target_.read_color(); }
    // Fragments rasterised by every mesh with no depth test (render/passes/depth_complexity_pass.hpp); divided by the
    // covered pixels it is the scene's depth complexity. Leaves the target's colour and depth alone.
    std::uint64_t count_fragments(const Scene& scene, const Camera& camera);

    const RenderTarget& target() const { return target_; }
    const GBuffer& gbuffer() const { return gbuffer_; }
    // The last frame's GPU memory and estimated traffic (render/frame_memory.hpp).
    FrameMemory memory() const;
    // The last frame's counters. The light-list figures are read from the culling pass on the first call after a
    // culled frame (that waits for the frame: call it after reading the image or finishing, not mid-frame).
    const FrameStats& stats() const;
    const DrawLists& draw_lists() const { return lists_; }  // the last frame's
    const LightCullPass& light_cull_pass() const { return passes_.light_cull; }
    const OracleListsPass& oracle_lists_pass() const { return passes_.oracle_lists; }
    // The last frame's light lists: how many lights each covered pixel of `depth` (that frame's) looped over, on
    // average (0 when it used none). Reads the lists back.
    double lights_tested_per_pixel(const DepthImage& depth) const;
    GpuTimer& timer() { return timer_; }
    ShaderLibrary& shaders() { return shaders_; }
    SceneResources& resources() { return resources_; }
    // The environment's GPU maps (made from the scene's environment on the first frame that has it).
    const EnvironmentMaps& environment() const { return environment_; }
    int width() const { return target_.width(); }
    int height() const { return target_.height(); }
    // The last frame's shadows: the sun's cascades, the shadowed point and spot lights and their faces.
    const ShadowFrame& shadows() const { return shadows_; }

private:
    // The facts plan_frame decides from (after prepare_frame).
    FrameFacts frame_facts(const RenderSettings& settings) const;
    FrameContext frame_context(const Camera& camera, const RenderSettings& settings, FrameStats& stats);
    // Runs the plan's steps in order: binds each step's target and the resources it samples and reads, applies its
    // state and program, executes it (timed under its name when `timed`), unbinds its textures.
    void execute(const FramePlan& plan, FrameContext& frame, bool timed);
    void bind_target(PassTarget target, bool clear);
    void bind_resource(FrameResource resource, bool bind);
    FrameUniforms frame_uniforms(const Scene& scene, const Camera& camera, const RenderSettings& settings) const;
    void upload_lights(const Scene& scene, const RenderSettings& settings);
    // Decides the frame's shadows (render/shadow_frame.hpp): the sun's cascades and the shadowed local lights, whose
    // slots go into light_scratch_ before it is uploaded.
    void prepare_shadows(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    // What every frame does before its passes: sync the scene's GPU resources, gather the lights, build the draw
    // lists, decide the shadows (which give lights their slots), then upload the frame's uniforms and lights.
    void prepare_frame(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    void clear(const RenderSettings& settings);

    ShaderLibrary shaders_;
    SceneResources resources_;
    EnvironmentMaps environment_;
    FrameResources frame_;
    RenderTarget target_;
    GBuffer gbuffer_;
    GpuTimer timer_;
    mutable FrameStats stats_;
    mutable bool light_stats_read_ = false;
    // The last frame's lists are the oracle's (built on the CPU), not the culling pass's.
    bool oracle_lists() const { return plan_.facts.settings.culling == LightCulling::Oracle; }
    mutable bool edge_stats_read_ = false;
    std::vector<PointLightGpu> light_scratch_;
    std::vector<LocalShadowLight> shadow_candidates_;  // the local lights that cast shadows ...
    std::vector<int> shadow_candidate_index_;          // ... and their index in light_scratch_
    DrawLists lists_;                                  // reused every frame
    FramePasses passes_;
    FramePlan plan_;
    ShadowFrame shadows_;
};

}  // namespace lucerna
