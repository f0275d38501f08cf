#include "gl/pipeline_state.hpp"

namespace lucerna::gl {

namespace {
void enable(GLenum cap, bool on) {
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}
}  // namespace

void apply(const PipelineState& s) {
    enable(GL_DEPTH_TEST, s.depth_test);
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    glDepthFunc(s.depth_func);
    enable(GL_DEPTH_CLAMP, s.depth_clamp);
    enable(GL_BLEND, s.blend != Blend::None);
    // Alpha is coverage (a + dst (1 - a)): a transparent background ends with the alpha its meshes cover.
    if (s.blend == Blend::Alpha)
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (s.blend == Blend::Additive) glBlendFunc(GL_ONE, GL_ONE);
    apply_faces(s.cull, s.front_face);
    glColorMaski(0, s.color_mask.r, s.color_mask.g, s.color_mask.b, s.color_mask.a);
    enable(GL_FRAMEBUFFER_SRGB, s.srgb_write);
    enable(GL_SAMPLE_ALPHA_TO_COVERAGE, s.alpha_to_coverage);
    enable(GL_SAMPLE_ALPHA_TO_ONE, s.alpha_to_coverage);
    enable(GL_STENCIL_TEST, s.stencil != Stencil::Off);
    // Off leaves the bit writable, so that clears (which honour the write mask) reset it.
    glStencilMask(s.stencil == Stencil::Off || s.stencil == Stencil::Mark ? 0x1u : 0x0u);
    if (s.stencil == Stencil::Mark) {
        glStencilFunc(GL_ALWAYS, 1, 0x1u);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    } else if (s.stencil != Stencil::Off) {
        glStencilFunc(GL_EQUAL, s.stencil == Stencil::Marked ? 1 : 0, 0x1u);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
}

void apply_faces(Cull cull, Winding front_face) {
    enable(GL_CULL_FACE, cull != Cull::None);
    if (cull != Cull::None) glCullFace(cull == Cull::Front ? GL_FRONT : GL_BACK);
    glFrontFace(front_face == Winding::Clockwise ? GL_CW : GL_CCW);
}

}  // namespace lucerna::gl
