#include "render/passes/gbuffer_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void GBufferPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    draw_items(program, frame.lists.deferred_opaque, step.state, frame);
}

}  // namespace lucerna
