#include "render/passes/forward_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void draw_forward(FrameContext& frame, const std::vector<DrawItem>& items, const gl::PipelineState& state) {
    if (items.empty()) return;
    frame.target.bind();
    gl::apply(state);
    const gl::Program& program = frame.use_program({"mesh.vert", "forward.frag", {}});
    draw_items(program, items, frame);
}

void ForwardPass::execute(FrameContext& frame) {
    draw_forward(frame, frame.lists.forward_opaque, kState);
}

}  // namespace lucerna
