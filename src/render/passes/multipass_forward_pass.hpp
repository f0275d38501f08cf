#pragma once
// The classic multi-pass forward renderer (for the benchmark): one pass for ambient and directional light, then one
// additive pass per point light over the surfaces the first pass left. Same image as ForwardPass, slower.
#include "gl/pipeline_state.hpp"
#include "render/passes/forward_pass.hpp"

namespace lucerna {

class MultipassForwardPass : public RenderPass {
public:
    static constexpr gl::PipelineState kBaseState = ForwardPass::kState;
    // Later passes add light where the first pass left the visible surface: same depth, no depth writes.
    static constexpr gl::PipelineState kLightState{
        .depth_write = false, .depth_func = GL_EQUAL, .blend = gl::Blend::Additive, .color_mask = gl::ColorMask::rgb()};

    const char* name() const override { return "forward"; }
    PlannedPass plan(const FrameFacts& f) {
        const bool lights = f.settings.final_shading() && f.point_lights > 0;
        return {.pass = this,
                .program = f.program("mesh.vert", "forward.frag", {"FORWARD_MULTIPASS"}),
                .state = kBaseState,
                .target = PassTarget::Color,
                .draws = PassDraws::ForwardOpaque,
                .writes = {FrameResource::Color, FrameResource::Depth},
                .note = lights ? "then the same meshes once per point light (" + std::to_string(f.point_lights) +
                                     " passes): depth EQUAL read-only, additive"
                               : ""};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
};

}  // namespace lucerna
