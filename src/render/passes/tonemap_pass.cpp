#include "render/passes/tonemap_pass.hpp"

#include <cmath>

namespace lucerna {

void TonemapPass::execute(FrameContext& frame) {
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
    frame.target.bind_output();
    gl::apply(kState);
    glBindTextureUnit(UNIT_HDR_COLOR, frame.target.hdr_color().id());
    const gl::Program& program = frame.use_program({"fullscreen.vert", "tonemap.frag", {}});
    program.set("u_exposure_scale", std::exp2(frame.settings.exposure));
    program.set("u_tonemap", int(frame.settings.tonemap));
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++frame.stats.draw_calls;
    glBindTextureUnit(UNIT_HDR_COLOR, 0);
}

}  // namespace lucerna
