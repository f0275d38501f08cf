#include "render/passes/light_volume_pass.hpp"

namespace lucerna {

void LightVolumePass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    if (frame.point_lights <= 0) return;
    program.set("u_volume_scale", volume_.enclosing_scale());
    volume_.draw_instances(frame.point_lights);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
