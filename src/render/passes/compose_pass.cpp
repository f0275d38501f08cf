#include "render/passes/compose_pass.hpp"

namespace lucerna {

void ComposePass::execute(FrameContext& frame, const PlannedPass&, const gl::Program&) {
    triangle_.draw(frame.stats);
}

}  // namespace lucerna
