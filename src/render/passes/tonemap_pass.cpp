#include "render/passes/tonemap_pass.hpp"

#include <cmath>

namespace lucerna {

void TonemapPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
    program.set("u_exposure_scale", std::exp2(frame.settings.exposure));
    program.set("u_tonemap", int(frame.settings.tonemap));
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
