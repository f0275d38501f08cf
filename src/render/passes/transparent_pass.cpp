#include "render/passes/transparent_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void TransparentPass::execute(FrameContext& frame) {
    const auto& items = frame.lists.transparent;
    if (items.empty()) return;
    frame.target.bind();
    gl::apply(kState);
    const gl::Program& program = frame.use_program({"mesh.vert", "forward.frag", {}});
    draw_items(program, items, frame);
}

}  // namespace lucerna
