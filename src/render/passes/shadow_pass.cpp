#include "render/passes/shadow_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void ShadowPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 1.0f);  // slope-scaled: surfaces the light grazes get more
    const auto forward_masked = alpha_tested_items(frame.lists.forward_opaque);
    const auto deferred_masked = alpha_tested_items(frame.lists.deferred_opaque);
    const gl::Program* alpha_test =
        (forward_masked.empty() && deferred_masked.empty()) || step.alpha_test_program.fragment.empty()
            ? nullptr
            : &frame.shaders.get(step.alpha_test_program);
    for (int i = 0; i < frame.shadow_map.cascades(); ++i) {
        frame.shadow_map.begin_layer(i);
        const glm::mat4& view_proj = frame.cascades[std::size_t(i)].view_proj;
        if (alpha_test && i > 0) {
            program.use();
            ++frame.stats.program_changes;
        }
        program.set("u_shadow_caster_view_proj", view_proj);
        if (!alpha_test) {
            draw_items(program, frame.lists.forward_opaque, step.state, frame);
            draw_items(program, frame.lists.deferred_opaque, step.state, frame);
            continue;
        }
        draw_items(program, solid_items(frame.lists.forward_opaque), step.state, frame);
        draw_items(program, solid_items(frame.lists.deferred_opaque), step.state, frame);
        alpha_test->use();
        ++frame.stats.program_changes;
        alpha_test->set("u_shadow_caster_view_proj", view_proj);
        draw_items(*alpha_test, forward_masked, step.state, frame);
        draw_items(*alpha_test, deferred_masked, step.state, frame);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace lucerna
