#include "render/draw_items.hpp"

namespace lucerna {

namespace {
std::size_t solid_count(const std::vector<DrawItem>& items) {
    std::size_t n = items.size();
    while (n > 0 && items[n - 1].alpha_tested) --n;
    return n;
}
}  // namespace

std::span<const DrawItem> solid_items(const std::vector<DrawItem>& items) {
    return std::span<const DrawItem>(items).first(solid_count(items));
}

std::span<const DrawItem> alpha_tested_items(const std::vector<DrawItem>& items) {
    return std::span<const DrawItem>(items).subspan(solid_count(items));
}

void draw_items(const gl::Program& program, std::span<const DrawItem> items, const gl::PipelineState& state,
                FrameContext& frame) {
    gl::Cull cull = state.cull;
    gl::Winding winding = state.front_face;
    bool first = true;
    MaterialHandle current_material = 0;
    const Geometry* current_geometry = nullptr;
    const glm::mat4* current_model = nullptr;
    for (const DrawItem& item : items) {
        gl::Cull item_cull = cull;
        gl::Winding item_winding = winding;
        if (first || item.material != current_material) {
            frame.resources.bind_material(program, item.material);
            current_material = item.material;
            item_cull = frame.resources.single_sided(item.material) ? gl::Cull::Back : state.cull;
            ++frame.stats.material_changes;
        }
        first = false;
        if (!current_model || *current_model != item.model) {
            program.set("u_model", item.model);
            program.set("u_normal_matrix", item.normal_matrix);
            current_model = &item.model;
            const bool mirrored = glm::determinant(glm::mat3(item.model)) < 0.0f;
            item_winding = (mirrored != (state.front_face == gl::Winding::Clockwise)) ? gl::Winding::Clockwise
                                                                                      : gl::Winding::CounterClockwise;
        }
        if (item_cull != cull || item_winding != winding) {
            cull = item_cull;
            winding = item_winding;
            gl::apply_faces(cull, winding);
        }
        if (item.geometry != current_geometry) {
            item.geometry->bind();
            current_geometry = item.geometry;
        }
        item.geometry->draw_set(item.set);
        ++frame.stats.draw_calls;
        frame.stats.triangles += item.geometry->set(item.set).triangle_count();
    }
    if (cull != state.cull || winding != state.front_face) gl::apply_faces(state.cull, state.front_face);
}

}  // namespace lucerna
