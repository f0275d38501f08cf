#pragma once
// Depth pre-pass for the opaque forward meshes (`--depth-prepass`, and always in tiled modes with point lights,
// whose tile depth ranges come from it): depth only, so the forward pass then shades each pixel once (LEQUAL).
#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class DepthPrepass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.color_mask = {false, false, false, false}};

    const char* name() const override { return "depth-prepass"; }
    PlannedPass plan(const FrameFacts& f) {
        return {.pass = this,
                .program = f.program("mesh.vert", "depth_only.frag"),
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::ForwardOpaque,
                .writes = {FrameResource::Depth}};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
};

}  // namespace lucerna
