#pragma once
// The draws of a frame: one per (object, material set). Opaque draws are sorted by material so each material is set
// once per run, the alpha-tested (MASK) ones last, so that depth-only steps draw them apart with their alpha-testing
// program (render/draw_items.hpp); transparent draws back to front for blending.
#include <glm/glm.hpp>
#include <vector>

#include "render/geometry.hpp"
#include "render/render_settings.hpp"
#include "render/scene_resources.hpp"
#include "scene/scene.hpp"

namespace lucerna {

struct DrawItem {
    const Geometry* geometry = nullptr;
    std::uint32_t set = 0;  // material set of the geometry
    MaterialHandle material = 0;
    glm::mat4 model{1.0f};
    glm::mat3 normal_matrix{1.0f};
    float view_depth = 0.0f;       // distance of the object's centre from the camera
    bool alpha_tested = false;     // a MASK material: cut away where its alpha is below the cutoff
    glm::vec3 world_centre{0.0f};  // a sphere around the object in the world (its posed bounds), for culling
    float world_radius = 0.0f;
};

struct DrawLists {
    std::vector<DrawItem> forward_opaque;
    std::vector<DrawItem> deferred_opaque;
    std::vector<DrawItem> transparent;  // always forward, after everything opaque
};

// Refills `lists` (cleared first; its vectors keep their capacity, so a steady scene allocates nothing per frame).
// Geometries come from `resources`, which must have been synced with `scene`.
void build_draw_lists(const Scene& scene, const SceneResources& resources, const glm::vec3& camera_position,
                      ModeOverride mode, DrawLists& lists);

}  // namespace lucerna
