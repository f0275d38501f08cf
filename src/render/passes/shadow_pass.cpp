#include "render/passes/shadow_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void ShadowPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 1.0f);  // slope-scaled: surfaces the light grazes get more
    for (int i = 0; i < frame.shadow_map.cascades(); ++i) {
        frame.shadow_map.begin_layer(i);
        program.set("u_shadow_caster_view_proj", frame.cascades[std::size_t(i)].view_proj);
        draw_items(program, frame.lists.forward_opaque, step.state, frame);
        draw_items(program, frame.lists.deferred_opaque, step.state, frame);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace lucerna
