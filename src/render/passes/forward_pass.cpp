#include "render/passes/forward_pass.hpp"

#include "render/draw_items.hpp"
#include "render/passes/depth_prepass.hpp"
#include "render/passes/light_grid_defines.hpp"

namespace lucerna {

void ForwardPass::execute(FrameContext& frame) {
    const auto& items = frame.lists.forward_opaque;
    if (items.empty()) return;
    frame.target.bind();
    gl::apply(DepthPrepass::wanted(frame) ? kAfterPrepassState : kState);
    const gl::Program& program = frame.use_program({"mesh.vert", "forward.frag", light_grid_defines(frame)});
    draw_items(program, items, frame);
}

}  // namespace lucerna
