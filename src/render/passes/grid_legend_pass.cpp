#include "render/passes/grid_legend_pass.hpp"

namespace lucerna {

void GridLegendPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program&) {
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
