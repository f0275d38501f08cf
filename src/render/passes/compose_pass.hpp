#pragma once
// Deferred, step 3: ambient and directional light from the G-buffer plus the point lights (accumulated by the light
// volumes, or looped over from the light grid in the culled modes), written to the frame's colour target with one
// full-screen triangle. Pixels without deferred geometry are left alone.
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/forward_pass.hpp"

namespace lucerna {

class ComposePass : public RenderPass {
public:
    // The triangle lies on the far plane (fullscreen.vert): GREATER passes only where deferred geometry wrote depth,
    // so uncovered pixels are never shaded (a `discard` there saved nothing on llvmpipe). Depth clamp keeps the
    // triangle from being clipped at the far plane. The depth buffer is sampled too, read-only as in the light pass.
    static constexpr gl::PipelineState kState{
        .depth_test = true, .depth_write = false, .depth_func = GL_GREATER, .depth_clamp = true};

    const char* name() const override { return "compose"; }
    PlannedPass plan(const FrameFacts& f) {
        PlannedPass step{.pass = this,
                         .program = f.program("fullscreen.vert", "deferred_compose.frag", ForwardPass::grid_defines(f)),
                         .state = kState,
                         .target = PassTarget::Color,
                         .draws = PassDraws::FullScreen,
                         .samples = {FrameResource::GBufferAlbedo, FrameResource::GBufferSpecular,
                                     FrameResource::GBufferNormal, FrameResource::Depth},
                         .reads = {FrameResource::Depth},
                         .writes = {FrameResource::Color}};
        if (f.light_grid)
            step.reads.push_back(FrameResource::LightGrid);
        else
            step.samples.push_back(FrameResource::LightAccumulation);
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    FullScreenTriangle triangle_;
};

}  // namespace lucerna
