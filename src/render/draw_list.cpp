#include "render/draw_list.hpp"

#include <algorithm>

namespace lucerna {

void build_draw_lists(const Scene& scene, const SceneResources& resources, const glm::vec3& camera_position,
                      ModeOverride mode, DrawLists& lists) {
    lists.forward_opaque.clear();
    lists.deferred_opaque.clear();
    lists.transparent.clear();
    for (std::size_t index = 0; index < scene.objects.size(); ++index) {
        const SceneObject& object = scene.objects[index];
        const Mesh& mesh = object.mesh;
        const Geometry* geometry = resources.geometry(index);
        if (!geometry) continue;
        const glm::mat4 model = object.transform.matrix();
        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
        const Bounds local = object.local_bounds();
        const glm::vec3 center = glm::vec3(model * glm::vec4(local.center(), 1.0f));
        // The sphere around the local box, scaled by the model's largest axis scale: it holds the transformed box.
        const float scale = std::max(
            {glm::length(glm::vec3(model[0])), glm::length(glm::vec3(model[1])), glm::length(glm::vec3(model[2]))});
        const float radius = local.radius() * scale;
        const bool deferred = mode == ModeOverride::AllDeferred ||
                              (mode == ModeOverride::Scene && mesh.render_mode == RenderMode::Deferred);
        for (std::uint32_t set = 0; set < geometry->set_count(); ++set) {
            if (geometry->set(set).index_count == 0 || set >= mesh.materials.size()) continue;
            const SceneMaterial& material = scene.materials[mesh.materials[set]];
            const DrawItem item{
                geometry, set, mesh.materials[set], model, normal_matrix, glm::length(center - camera_position),
                // the shading that discards (glTF's; OBJ materials have no alpha mode)
                material.desc.alpha_mode == AlphaMode::Mask && material.desc.shading == ShadingModel::MetallicRoughness,
                center, radius};
            if (material.transparent())
                lists.transparent.push_back(item);
            else if (material.forward_only() || geometry->set(set).primitive != Primitive::Triangles)
                lists.forward_opaque.push_back(item);  // emission, unlit surfaces, points and lines: forward only
            else
                (deferred ? lists.deferred_opaque : lists.forward_opaque).push_back(item);
        }
    }
    auto by_material = [](const DrawItem& a, const DrawItem& b) {
        if (a.alpha_tested != b.alpha_tested) return b.alpha_tested;
        return a.material != b.material ? a.material < b.material : a.geometry < b.geometry;
    };
    std::stable_sort(lists.forward_opaque.begin(), lists.forward_opaque.end(), by_material);
    std::stable_sort(lists.deferred_opaque.begin(), lists.deferred_opaque.end(), by_material);
    std::stable_sort(lists.transparent.begin(), lists.transparent.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.view_depth > b.view_depth; });
}

}  // namespace lucerna
