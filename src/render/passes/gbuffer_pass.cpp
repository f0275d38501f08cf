#include "render/passes/gbuffer_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void GBufferPass::execute(FrameContext& frame) {
    const RenderTarget& target = frame.target;
    frame.gbuffer.resize(target.width(), target.height(), target.framebuffer().depth());
    const gl::Framebuffer& fb = frame.gbuffer.geometry();
    fb.bind();
    glViewport(0, 0, target.width(), target.height());
    gl::apply(kState);
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < fb.color_count(); ++i) glClearNamedFramebufferfv(fb.id(), GL_COLOR, i, zero);
    const gl::Program& program = frame.use_program({"mesh.vert", "gbuffer.frag", {}});
    draw_items(program, frame.lists.deferred_opaque, frame);
}

}  // namespace lucerna
