#include "render/passes/multipass_forward_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void MultipassForwardPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    const auto& items = frame.lists.forward_opaque;
    program.set("u_light_index", -1);
    draw_items(program, items, step.state, frame);
    if (!frame.settings.final_shading()) return;
    gl::apply(kLightState);
    for (int light = 0; light < frame.point_lights; ++light) {
        program.set("u_light_index", light);
        draw_items(program, items, kLightState, frame);
    }
}

}  // namespace lucerna
