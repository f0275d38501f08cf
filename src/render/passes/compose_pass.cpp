#include "render/passes/compose_pass.hpp"

#include "render/passes/light_grid_defines.hpp"

namespace lucerna {

void ComposePass::execute(FrameContext& frame) {
    if (!empty_vao_) empty_vao_ = gl::VertexArray::create("full-screen triangle");
    frame.target.bind();
    gl::apply(kState);
    const std::vector<std::string> defines = light_grid_defines(frame);
    if (defines.empty()) {
        glBindTextureUnit(UNIT_LIGHT_ACCUMULATION, frame.gbuffer.light_accumulation().id());
    } else {  // tiled/clustered deferred: the light-volume pass did not run; the G-buffer is bound here
        frame.gbuffer.bind_textures(frame.target.framebuffer().depth());
    }
    frame.use_program({"fullscreen.vert", "deferred_compose.frag", defines});
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++frame.stats.draw_calls;
    // Later passes write depth: the depth texture must not stay bound for sampling (a feedback loop).
    frame.gbuffer.unbind_textures();
}

}  // namespace lucerna
