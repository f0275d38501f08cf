#pragma once
// Renders a Scene from a Camera into an offscreen target. The renderer owns everything on the GPU: the scene's
// geometry, textures and materials (SceneResources, synced every frame), the targets, and the passes. A frame is
// the list of passes frame_passes() returns, run in order on one depth buffer: deferred meshes through the G-buffer
// (when there are any), forward meshes, then transparent materials forward on top.
#include <array>
#include <filesystem>

#include "core/image.hpp"
#include "render/draw_list.hpp"
#include "render/frame_resources.hpp"
#include "render/gbuffer.hpp"
#include "render/gpu_timer.hpp"
#include "render/passes/compose_pass.hpp"
#include "render/passes/depth_prepass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/gbuffer_pass.hpp"
#include "render/passes/light_cull_pass.hpp"
#include "render/passes/light_volume_pass.hpp"
#include "render/passes/multipass_forward_pass.hpp"
#include "render/passes/tonemap_pass.hpp"
#include "render/passes/transparent_pass.hpp"
#include "render/render_settings.hpp"
#include "render/render_target.hpp"
#include "render/scene_resources.hpp"
#include "render/shader_library.hpp"
#include "scene/scene.hpp"

namespace lucerna {

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_root);
    ~Renderer();

    void resize(int width, int height);
    void render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    Image read_color() const { return target_.read_color(); }
    // Fragments rasterised by every mesh with no depth test (render/depth_complexity.cpp); divided by the covered
    // pixels it is the scene's depth complexity. Leaves the target's colour and depth alone.
    std::uint64_t count_fragments(const Scene& scene, const Camera& camera);

    const RenderTarget& target() const { return target_; }
    const GBuffer& gbuffer() const { return gbuffer_; }
    // The last frame's counters. The light-list figures are read from the culling pass on the first call after a
    // culled frame (that waits for the frame: call it after reading the image or finishing, not mid-frame).
    const FrameStats& stats() const;
    const LightCullPass& light_cull_pass() const { return light_cull_pass_; }
    GpuTimer& timer() { return timer_; }
    ShaderLibrary& shaders() { return shaders_; }
    SceneResources& resources() { return resources_; }
    int width() const { return target_.width(); }
    int height() const { return target_.height(); }

private:
    // The passes of a frame, in order.
    std::array<RenderPass*, 8> frame_passes(const RenderSettings& settings);
    FrameUniforms frame_uniforms(const Scene& scene, const Camera& camera, const RenderSettings& settings) const;
    void upload_lights(const Scene& scene);
    // What every frame does before its passes: sync the scene's GPU resources, upload the frame's uniforms and
    // lights, build the draw lists.
    void prepare_frame(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    void clear(const RenderSettings& settings);

    ShaderLibrary shaders_;
    SceneResources resources_;
    FrameResources frame_;
    RenderTarget target_;
    GBuffer gbuffer_;
    GpuTimer timer_;
    mutable FrameStats stats_;
    mutable bool light_stats_read_ = false;
    std::vector<PointLightGpu> light_scratch_;
    DrawLists lists_;  // reused every frame

    GBufferPass gbuffer_pass_;
    DepthPrepass depth_prepass_;
    LightCullPass light_cull_pass_;
    LightVolumePass light_volume_pass_;
    ComposePass compose_pass_;
    ForwardPass forward_pass_;
    MultipassForwardPass multipass_forward_pass_;
    TransparentPass transparent_pass_;
    TonemapPass tonemap_pass_;
};

}  // namespace lucerna
