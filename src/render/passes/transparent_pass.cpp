#include "render/passes/transparent_pass.hpp"

#include "render/passes/forward_pass.hpp"

namespace lucerna {

void TransparentPass::execute(FrameContext& frame) {
    draw_forward(frame, frame.lists.transparent, kState);
}

}  // namespace lucerna
