#pragma once
// Renders a Scene from a Camera into an offscreen target: deferred meshes through the G-buffer (when present),
// forward meshes, then transparent materials forward on top, sharing one depth buffer.
#include <filesystem>
#include <memory>

#include "core/image.hpp"
#include "render/deferred_pass.hpp"
#include "render/forward_pass.hpp"
#include "render/frame_resources.hpp"
#include "render/gpu_timer.hpp"
#include "render/render_settings.hpp"
#include "render/render_target.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

struct Scene;
struct Camera;

class Renderer {
public:
    explicit Renderer(const std::filesystem::path& shader_root);
    ~Renderer();

    void resize(int width, int height);
    void render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
    Image read_color() const { return target_.read_color(); }

    const RenderTarget& target() const { return target_; }
    const GBuffer& gbuffer() const { return deferred_.gbuffer(); }
    const FrameStats& stats() const { return stats_; }
    GpuTimer& timer() { return timer_; }
    ShaderLibrary& shaders() { return shaders_; }
    int width() const { return target_.width(); }
    int height() const { return target_.height(); }

private:
    FrameUniforms frame_uniforms(const Scene& scene, const Camera& camera, const RenderSettings& settings) const;
    void upload_lights(const Scene& scene);

    ShaderLibrary shaders_;
    FrameResources frame_;
    RenderTarget target_;
    ForwardPass forward_;
    DeferredPass deferred_;
    GpuTimer timer_;
    FrameStats stats_;
    std::vector<PointLightGpu> light_scratch_;
    DrawLists lists_;  // reused every frame
};

}  // namespace lucerna
