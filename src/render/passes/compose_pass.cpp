#include "render/passes/compose_pass.hpp"

namespace lucerna {

void ComposePass::execute(FrameContext& frame) {
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
    frame.target.bind();
    gl::apply(kState);
    glBindTextureUnit(UNIT_LIGHT_ACCUMULATION, frame.gbuffer.light_accumulation().id());
    frame.use_program({"fullscreen.vert", "deferred_compose.frag", {}});
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++frame.stats.draw_calls;
    // Later passes write depth: the depth texture must not stay bound for sampling (a feedback loop).
    frame.gbuffer.unbind_textures();
}

}  // namespace lucerna
