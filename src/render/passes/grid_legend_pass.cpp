#include "render/passes/grid_legend_pass.hpp"

namespace lucerna {

void GridLegendPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program&) {
    triangle_.draw(frame.stats);
}

}  // namespace lucerna
