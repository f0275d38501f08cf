#pragma once
// Depth pre-pass for the opaque forward meshes (`--depth-prepass`, and always in tiled modes with point lights,
// whose tile depth ranges come from it): depth only, so the forward pass then shades each pixel once (LEQUAL).
// MASK materials' draws go last with the ALPHA_TEST variant: their cut-away texels write no depth, so what is
// behind them is shaded (and the tile depth ranges see it).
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
                .alpha_test_program =
                    f.alpha_tested ? f.program("mesh.vert", "depth_only.frag", {"ALPHA_TEST"}) : ProgramKey{},
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::ForwardOpaque,
                .writes = {FrameResource::Depth}};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
};

}  // namespace lucerna
