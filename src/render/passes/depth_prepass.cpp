#include "render/passes/depth_prepass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void DepthPrepass::execute(FrameContext& frame) {
    frame.target.bind();
    gl::apply(kState);
    const gl::Program& program = frame.use_program({"mesh.vert", "depth_only.frag", {}});
    draw_items(program, frame.lists.forward_opaque, frame);
}

}  // namespace lucerna
