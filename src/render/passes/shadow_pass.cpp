#include "render/passes/shadow_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

void ShadowPass::gather(const ShadowCascade& cascade, std::span<const DrawItem> items, std::vector<DrawItem>& into) {
    for (const DrawItem& item : items)
        if (caster_in_cascade(cascade, item.world_centre, item.world_radius)) into.push_back(item);
}

void ShadowPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 1.0f);  // slope-scaled: surfaces the light grazes get more
    const gl::Program* alpha_test = nullptr;
    const gl::Program* current = &program;
    const std::size_t casters = frame.lists.forward_opaque.size() + frame.lists.deferred_opaque.size();
    for (int i = 0; i < frame.shadow_map.cascades(); ++i) {
        if ((frame.shadow_redraw & (1u << i)) == 0) continue;  // its layer holds this frame's map (the cache)
        ++frame.stats.shadow_cascades_drawn;
        const ShadowCascade& cascade = frame.cascades[std::size_t(i)];
        solid_.clear();
        masked_.clear();
        gather(cascade, solid_items(frame.lists.forward_opaque), solid_);
        gather(cascade, solid_items(frame.lists.deferred_opaque), solid_);
        gather(cascade, alpha_tested_items(frame.lists.forward_opaque), masked_);
        gather(cascade, alpha_tested_items(frame.lists.deferred_opaque), masked_);
        if (!masked_.empty() && step.alpha_test_program.fragment.empty()) {  // no variant planned: draw them solid
            solid_.insert(solid_.end(), masked_.begin(), masked_.end());
            masked_.clear();
        }
        frame.stats.shadow_casters_drawn += int(solid_.size() + masked_.size());
        frame.stats.shadow_casters_culled += int(casters - solid_.size() - masked_.size());
        frame.shadow_map.begin_layer(i);  // cleared even when nothing is drawn into it
        if (!solid_.empty()) {
            if (current != &program) {
                program.use();
                ++frame.stats.program_changes;
                current = &program;
            }
            program.set("u_shadow_caster_view_proj", cascade.view_proj);
            draw_items(program, solid_, step.state, frame);
        }
        if (!masked_.empty()) {
            if (!alpha_test) alpha_test = &frame.shaders.get(step.alpha_test_program);
            if (current != alpha_test) {
                alpha_test->use();
                ++frame.stats.program_changes;
                current = alpha_test;
            }
            alpha_test->set("u_shadow_caster_view_proj", cascade.view_proj);
            draw_items(*alpha_test, masked_, step.state, frame);
        }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace lucerna
