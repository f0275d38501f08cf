#include "render/passes/shadow_pass.hpp"

#include "render/draw_items.hpp"

namespace lucerna {

template <class Reaches>
void ShadowPass::gather(const FrameContext& frame, bool alpha_test, Reaches reaches) {
    solid_.clear();
    masked_.clear();
    for (const auto* list : {&frame.lists.forward_opaque, &frame.lists.deferred_opaque}) {
        for (const DrawItem& item : solid_items(*list))
            if (reaches(item)) solid_.push_back(item);
        for (const DrawItem& item : alpha_tested_items(*list))
            if (reaches(item)) (alpha_test ? masked_ : solid_).push_back(item);  // no variant planned: drawn solid
    }
    const std::size_t casters = frame.lists.forward_opaque.size() + frame.lists.deferred_opaque.size();
    frame.stats.shadow_casters_drawn += int(solid_.size() + masked_.size());
    frame.stats.shadow_casters_culled += int(casters - solid_.size() - masked_.size());
}

void ShadowPass::draw_casters(FrameContext& frame, const PlannedPass& step, const gl::Program& program,
                              const glm::mat4& view_proj) {
    auto draw = [&](const gl::Program& p, std::span<const DrawItem> items) {
        if (items.empty()) return;
        if (current_ != &p) {
            p.use();
            ++frame.stats.program_changes;
            current_ = &p;
        }
        p.set("u_shadow_caster_view_proj", view_proj);
        draw_items(p, items, step.state, frame);
    };
    draw(program, solid_);
    if (!masked_.empty()) {
        if (!alpha_test_) alpha_test_ = &frame.shaders.get(step.alpha_test_program);
        draw(*alpha_test_, masked_);
    }
}

void ShadowPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 1.0f);  // slope-scaled: surfaces the light grazes get more
    current_ = &program;
    alpha_test_ = nullptr;  // looked up when first needed (the library may have rebuilt it)
    const bool alpha_test = !step.alpha_test_program.fragment.empty();
    ShadowFrame& shadows = frame.shadows;
    ShadowMap& map = shadows.map();
    const std::span<const ShadowCascade> cascades = shadows.cascade_list();
    for (int i = 0; i < int(cascades.size()); ++i) {
        if ((shadows.cascade_redraw() & (1u << i)) == 0) continue;  // its layer holds this frame's map (the cache)
        ++frame.stats.shadow_cascades_drawn;
        const ShadowCascade& cascade = cascades[std::size_t(i)];
        gather(frame, alpha_test,
               [&](const DrawItem& item) { return caster_in_cascade(cascade, item.world_centre, item.world_radius); });
        map.begin_layer(i);  // cleared even when nothing is drawn into it
        draw_casters(frame, step, program, cascade.view_proj);
    }
    const LocalShadowPlan& local = shadows.local();
    for (std::size_t f = 0; f < local.faces.size(); ++f) {
        if (!shadows.face_redraw()[f]) continue;  // kept in its tile, or out of view
        ++frame.stats.shadow_faces_drawn;
        const ShadowFace& face = local.faces[f];
        const std::array<glm::vec4, 6> planes = frustum_planes(face.view_proj);
        gather(frame, alpha_test,
               [&](const DrawItem& item) { return sphere_in_frustum(planes, item.world_centre, item.world_radius); });
        map.begin_tile(face.layer, face.origin, face.size);
        draw_casters(frame, step, program, face.view_proj);
    }
    ShadowMap::end_tiles();
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace lucerna
