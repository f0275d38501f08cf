#include "render/passes/depth_complexity_pass.hpp"

#include "gl/query.hpp"
#include "render/draw_items.hpp"

namespace lucerna {

void DepthComplexityPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    gl::Query query(GL_SAMPLES_PASSED);
    query.begin();
    draw_items(program, frame.lists.forward_opaque, step.state, frame);
    draw_items(program, frame.lists.deferred_opaque, step.state, frame);
    draw_items(program, frame.lists.transparent, step.state, frame);
    query.end();
    fragments_ = query.result();
}

}  // namespace lucerna
