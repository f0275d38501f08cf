#pragma once
// The draws of a frame: one per (object, material set). Opaque draws are sorted by material so each material's
// uniforms and textures are set once; transparent draws back to front for blending.
#include <glm/glm.hpp>
#include <vector>

#include "render/geometry.hpp"
#include "render/gpu_material.hpp"

namespace lucerna {

struct Scene;
enum class RenderMode;

struct DrawItem {
    const Geometry* geometry = nullptr;
    std::size_t set = 0;
    const GpuMaterial* material = nullptr;
    glm::mat4 model{1.0f};
    glm::mat3 normal_matrix{1.0f};
    float view_depth = 0.0f;  // distance of the object's centre from the camera
};

struct DrawLists {
    std::vector<DrawItem> forward_opaque;
    std::vector<DrawItem> deferred_opaque;
    std::vector<DrawItem> transparent;  // always forward, after everything opaque
};

enum class ModeOverride { Scene, AllForward, AllDeferred };

// Refills `lists` (cleared first; its vectors keep their capacity, so a steady scene allocates nothing per frame).
void build_draw_lists(const Scene& scene, const glm::vec3& camera_position, ModeOverride mode, DrawLists& lists);

}  // namespace lucerna
