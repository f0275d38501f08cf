#pragma once
// Deferred shading of opaque meshes: G-buffer pass, point-light volumes into a float target, then a full-screen
// compose (ambient + directional + accumulated point light) into the final target. Uses the same material and
// lighting GLSL as the forward pass, so the two give the same image.
#include <vector>

#include "render/draw_list.hpp"
#include "render/gbuffer.hpp"
#include "render/gpu_timer.hpp"
#include "render/light_volume.hpp"
#include "render/render_settings.hpp"
#include "render/render_target.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

class DeferredPass {
public:
    void resize(const RenderTarget& target);
    // Leaves the final target bound with the deferred pixels shaded and the depth buffer holding their depth.
    void execute(ShaderLibrary& shaders, const std::vector<DrawItem>& items, int point_lights,
                 const RenderSettings& settings, const RenderTarget& target, GpuTimer& timer, FrameStats& stats);
    const GBuffer& gbuffer() const { return gbuffer_; }

private:
    GBuffer gbuffer_;
    LightVolumeMesh volume_;
    gl::VertexArray empty_vao_;  // full-screen passes make their vertices in the shader
};

}  // namespace lucerna
