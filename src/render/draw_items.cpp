#include "render/draw_items.hpp"

namespace lucerna {

void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, FrameContext& frame) {
    // Back-face culling is a per-draw state here, inside the pass's own (which culls nothing): single-sided glTF
    // materials cull back faces, and a mirroring model matrix (negative determinant) turns the winding around.
    bool culling = false;
    bool mirrored = false;
    bool first = true;
    MaterialHandle current_material = 0;
    const Geometry* current_geometry = nullptr;
    const glm::mat4* current_model = nullptr;
    for (const DrawItem& item : items) {
        if (first || item.material != current_material) {
            frame.resources.bind_material(program, item.material);
            current_material = item.material;
            if (frame.resources.single_sided(item.material) != culling) {
                culling = !culling;
                culling ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            }
            ++frame.stats.material_changes;
        }
        first = false;
        if (!current_model || *current_model != item.model) {
            program.set("u_model", item.model);
            program.set("u_normal_matrix", item.normal_matrix);
            current_model = &item.model;
            if ((glm::determinant(glm::mat3(item.model)) < 0.0f) != mirrored) {
                mirrored = !mirrored;
                glFrontFace(mirrored ? GL_CW : GL_CCW);
            }
        }
        if (item.geometry != current_geometry) {
            item.geometry->bind();
            current_geometry = item.geometry;
        }
        item.geometry->draw_set(item.set);
        ++frame.stats.draw_calls;
        frame.stats.triangles += item.geometry->set(item.set).triangle_count();
    }
    if (culling) glDisable(GL_CULL_FACE);
    if (mirrored) glFrontFace(GL_CCW);
}

}  // namespace lucerna
