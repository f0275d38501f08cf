#include "render/passes/depth_prepass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void DepthPrepass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    const auto masked = alpha_tested_items(frame.lists.forward_opaque);
    if (masked.empty() || step.alpha_test_program.fragment.empty()) {
        draw_items(program, frame.lists.forward_opaque, step.state, frame);
        return;
    }
    draw_items(program, solid_items(frame.lists.forward_opaque), step.state, frame);
    draw_items(frame.use_program(step.alpha_test_program), masked, step.state, frame);
}

}  // namespace lucerna
