#include "render/passes/multipass_forward_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void MultipassForwardPass::execute(FrameContext& frame) {
    const auto& items = frame.lists.forward_opaque;
    if (items.empty()) return;
    frame.target.bind();
    gl::apply(kBaseState);
    const gl::Program& program = frame.use_program({"mesh.vert", "forward.frag", {"FORWARD_MULTIPASS"}});
    program.set("u_light_index", -1);
    draw_items(program, items, frame);
    if (frame.settings.view != ViewMode::Final) return;
    gl::apply(kLightState);
    for (int light = 0; light < frame.point_lights; ++light) {
        program.set("u_light_index", light);
        draw_items(program, items, frame);
    }
}

}  // namespace lucerna
