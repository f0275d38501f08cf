#include "render/passes/light_volume_pass.hpp"

namespace lucerna {

void LightVolumePass::execute(FrameContext& frame) {
    const GBuffer& gbuffer = frame.gbuffer;
    gbuffer.bind_textures(frame.target.framebuffer().depth());
    gbuffer.lights().bind();
    gl::apply(kState);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(gbuffer.lights().id(), GL_COLOR, 0, zero);
    if (frame.point_lights <= 0) return;
    const gl::Program& program = frame.use_program({"deferred_lights.vert", "deferred_lights.frag", {}});
    program.set("u_volume_scale", volume_.enclosing_scale());
    volume_.draw_instances(frame.point_lights);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
