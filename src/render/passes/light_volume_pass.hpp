#pragma once
// Deferred, step 2: each point light's volume (an instanced icosphere) adds that light into a float target, shading
// the G-buffer pixels it covers. Back faces with depth test GEQUAL touch a pixel only where the scene surface lies in
// front of the volume's far side, which stays correct with the camera inside the volume. With MSAA, once per pixel
// where the samples agree (the stencil leaves the marked pixels out: compose-edges adds their lights per sample),
// into a one-sample accumulation target with a copy of one sample's depth and stencil.
#include "gl/pipeline_state.hpp"
#include "render/light_volume.hpp"
#include "render/passes/compose_pass.hpp"

namespace lucerna {

class LightVolumePass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.depth_write = false,  // the depth buffer is sampled: read-only
                                              .depth_func = GL_GEQUAL,
                                              .depth_clamp = true,  // far sides beyond the far plane still count
                                              .blend = gl::Blend::Additive,
                                              .cull = gl::Cull::Front};

    const char* name() const override { return "lights"; }
    // Without point lights the target is only cleared (compose adds nothing from it).
    PlannedPass plan(const FrameFacts& f) {
        PlannedPass step{
            .pass = this,
            .program = f.program("deferred_lights.vert", "deferred_lights.frag", ComposePass::msaa_defines(f, false)),
            .state = ComposePass::msaa_state(kState, f, false),
            .target = PassTarget::LightAccumulation,
            .clear_target = true,
            .draws = f.point_lights > 0 ? PassDraws::LightVolumes : PassDraws::None,
            .samples = {FrameResource::GBufferAlbedo, FrameResource::GBufferSpecular, FrameResource::GBufferNormal,
                        FrameResource::Depth},
            .reads = {FrameResource::Depth},
            .writes = {FrameResource::LightAccumulation}};
        if (f.msaa) step.reads.push_back(FrameResource::EdgeMask);
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    LightVolumeMesh volume_;
};

}  // namespace lucerna
