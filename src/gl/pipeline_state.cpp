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
}

void apply_faces(Cull cull, Winding front_face) {
    enable(GL_CULL_FACE, cull != Cull::None);
    if (cull != Cull::None) glCullFace(cull == Cull::Front ? GL_FRONT : GL_BACK);
    glFrontFace(front_face == Winding::Clockwise ? GL_CW : GL_CCW);
}

}  // namespace lucerna::gl
