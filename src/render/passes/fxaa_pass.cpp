#include "render/passes/fxaa_pass.hpp"

namespace lucerna {

void FxaaPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    const int w = frame.target.width(), h = frame.target.height();
    if (w != width_ || h != height_ || !luma_.id()) {
        width_ = w;
        height_ = h;
        luma_ = gl::Framebuffer::create("fxaa luma");
        const GLuint id = luma_.add_color(w, h, GL_R8, "fxaa luma").id();
        luma_.finish();
        // The edge search reads luma between pixels: bilinear, clamped at the border.
        glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    // First the picture's luma, once per pixel (FXAA reads each pixel's up to 20 times): its own target (the
    // output's size, so the viewport stands), then the output the plan names.
    luma_.bind();
    frame.use_program({.vertex = "fullscreen.vert", .fragment = "fxaa_luma.frag"});
    triangle_.draw(frame.stats);
    frame.target.framebuffer().bind();
    program.use();
    ++frame.stats.program_changes;
    glBindTextureUnit(UNIT_FXAA_LUMA, luma_.color(0).id());
    program.set("u_texel", glm::vec2(1.0f / float(w), 1.0f / float(h)));
    triangle_.draw(frame.stats);
    glBindTextureUnit(UNIT_FXAA_LUMA, 0);
}

}  // namespace lucerna
