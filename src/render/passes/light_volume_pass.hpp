#pragma once
// Deferred, step 2: each point light's volume (an instanced icosphere) adds that light into a float target, shading
// the G-buffer pixels it covers. Back faces with depth test GEQUAL touch a pixel only where the scene surface lies in
// front of the volume's far side, which stays correct with the camera inside the volume.
#include "gl/pipeline_state.hpp"
#include "render/light_volume.hpp"
#include "render/passes/light_grid_defines.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class LightVolumePass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.depth_write = false,  // the depth buffer is sampled: read-only
                                              .depth_func = GL_GEQUAL,
                                              .depth_clamp = true,  // far sides beyond the far plane still count
                                              .blend = gl::Blend::Additive,
                                              .cull = gl::Cull::Front};

    const char* name() const override { return "lights"; }
    // Tiled and clustered deferred light the G-buffer in the compose pass from the light lists instead (without
    // point lights they compose like plain deferred, from this pass's cleared target).
    bool runs(const FrameContext& frame) const override {
        return !frame.lists.deferred_opaque.empty() && !uses_light_grid(frame);
    }
    void execute(FrameContext& frame) override;

private:
    LightVolumeMesh volume_;
};

}  // namespace lucerna
