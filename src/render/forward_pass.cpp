#include "render/forward_pass.hpp"

namespace lucerna {

void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, const MaterialToggles& toggles,
                FrameStats& stats) {
    const GpuMaterial* current_material = nullptr;
    const Geometry* current_geometry = nullptr;
    const glm::mat4* current_model = nullptr;
    for (const DrawItem& item : items) {
        if (item.material != current_material) {
            apply_material(program, *item.material, toggles);
            current_material = item.material;
            ++stats.material_changes;
        }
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
        ++stats.draw_calls;
        stats.triangles += item.geometry->set(item.set).triangle_count();
    }
}

void ForwardPass::execute(ShaderLibrary& shaders, const std::vector<DrawItem>& items, const RenderSettings& settings,
                          FrameStats& stats) {
    if (items.empty()) return;
    const gl::Program& program = shaders.get({"mesh.vert", "forward.frag", {}});
    program.use();
    ++stats.program_changes;
    draw_items(program, items, settings.toggles, stats);
}

void ForwardPass::execute_multipass(ShaderLibrary& shaders, const std::vector<DrawItem>& items, int point_lights,
                                    const RenderSettings& settings, FrameStats& stats) {
    if (items.empty()) return;
    const gl::Program& program = shaders.get({"mesh.vert", "forward.frag", {"FORWARD_MULTIPASS"}});
    program.use();
    ++stats.program_changes;
    program.set("u_light_index", -1);
    draw_items(program, items, settings.toggles, stats);
    if (settings.view != ViewMode::Final) return;
    // Later passes add light where the first pass left the visible surface: same depth, no depth writes.
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int light = 0; light < point_lights; ++light) {
        program.set("u_light_index", light);
        draw_items(program, items, settings.toggles, stats);
    }
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

}  // namespace lucerna
