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
                    f.alpha_tested ? f.program("mesh.vert", "depth_only.frag", alpha_defines(f)) : ProgramKey{},
                .state = alpha_state(kState, f),
                .target = PassTarget::Color,
                .draws = PassDraws::ForwardOpaque,
                .writes = {FrameResource::Depth}};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

    // MSAA: MASK materials' coverage from their alpha (alpha to coverage), in the pre-pass as in the forward step.
    static bool alpha_to_coverage(const FrameFacts& f) { return f.msaa && f.alpha_tested; }
    static std::vector<std::string> alpha_defines(const FrameFacts& f) {
        if (alpha_to_coverage(f)) return {"ALPHA_TEST", "ALPHA_TO_COVERAGE"};
        return {"ALPHA_TEST"};
    }
    static gl::PipelineState alpha_state(gl::PipelineState state, const FrameFacts& f) {
        state.alpha_to_coverage = alpha_to_coverage(f);
        return state;
    }
};

}  // namespace lucerna
