#include "render/passes/transparent_pass.hpp"

#include "render/draw_items.hpp"
#include "render/passes/light_grid_defines.hpp"

namespace lucerna {

void TransparentPass::execute(FrameContext& frame) {
    const auto& items = frame.lists.transparent;
    if (items.empty()) return;
    frame.target.bind();
    gl::apply(kState);
    const gl::Program& program = frame.use_program({"mesh.vert", "forward.frag", light_grid_defines(frame, false)});
    draw_items(program, items, frame);
}

}  // namespace lucerna
