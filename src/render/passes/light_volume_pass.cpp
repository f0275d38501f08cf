#include "render/passes/light_volume_pass.hpp"

namespace lucerna {

void LightVolumePass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    if (frame.point_lights <= 0) return;
    // MSAA: the accumulation has one sample per pixel; its depth and stencil are one sample of each pixel's (the
    // marked pixels' samples all carry the mark, and an unmarked pixel's samples lie on one surface).
    if (frame.target.msaa())
        glBlitNamedFramebuffer(frame.target.draw_framebuffer().id(), frame.gbuffer.lights().id(), 0, 0,
                               frame.target.width(), frame.target.height(), 0, 0, frame.target.width(),
                               frame.target.height(), GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    program.set("u_volume_scale", volume_.enclosing_scale());
    volume_.draw_instances(frame.point_lights);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
