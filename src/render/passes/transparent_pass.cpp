#include "render/passes/transparent_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void TransparentPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    draw_items(program, frame.lists.transparent, step.state, frame);
}

}  // namespace lucerna
