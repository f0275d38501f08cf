#include "render/passes/forward_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void ForwardPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    draw_items(program, frame.lists.forward_opaque, step.state, frame);
}

}  // namespace lucerna
