#include "render/passes/depth_prepass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void DepthPrepass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    const auto masked = alpha_tested_items(frame.lists.forward_opaque);
    if (masked.empty() || step.alpha_test_program.fragment.empty()) {
        draw_items(program, frame.lists.forward_opaque, step.state, frame);
        return;
    }
    // The solid draws' program writes no colour, so no alpha to turn into coverage: only the MASK draws get it.
    if (step.state.alpha_to_coverage) glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    draw_items(program, solid_items(frame.lists.forward_opaque), step.state, frame);
    if (step.state.alpha_to_coverage) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    draw_items(frame.use_program(step.alpha_test_program), masked, step.state, frame);
}

}  // namespace lucerna
