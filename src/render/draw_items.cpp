#include "render/draw_items.hpp"

namespace lucerna {

void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, FrameContext& frame) {
    bool first = true;
    MaterialHandle current_material = 0;
    const Geometry* current_geometry = nullptr;
    const glm::mat4* current_model = nullptr;
    for (const DrawItem& item : items) {
        if (first || item.material != current_material) {
            frame.resources.bind_material(program, item.material);
            current_material = item.material;
            ++frame.stats.material_changes;
        }
        first = false;
        if (!current_model || *current_model != item.model) {
            program.set("u_model", item.model);
            program.set("u_normal_matrix", item.normal_matrix);
            current_model = &item.model;
        }
        if (item.geometry != current_geometry) {
            item.geometry->bind();
            current_geometry = item.geometry;
        }
        item.geometry->draw_set(item.set);
        ++frame.stats.draw_calls;
        frame.stats.triangles += item.geometry->set(item.set).triangle_count();
    }
}

}  // namespace lucerna
