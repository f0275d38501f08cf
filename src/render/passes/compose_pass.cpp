#include "render/passes/compose_pass.hpp"

namespace lucerna {

void ComposePass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program&) {
    if (step.draws != PassDraws::EdgePoints) {
        triangle_.draw(frame.stats);
        return;
    }
    // The list's points (bound with FrameResource::EdgeMask), as many as the classification appended.
    if (!points_) points_ = gl::VertexArray::create("msaa edge points");
    glBindVertexArray(points_.id());
    glDrawArraysIndirect(GL_POINTS, nullptr);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
