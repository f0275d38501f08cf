// Light volumes: a dot for each point light and a circle for the sphere it reaches, drawn on ImGui's background
// list (over the scene, under the panels), so it needs no GL program of its own.
#include <imgui.h>

#include <cmath>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

void draw_light_markers(const Scene& scene, const Camera& camera, float width, float height) {
    constexpr std::size_t kMaxMarkers = 4096;  // beyond this the overlay costs more than it shows
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const glm::mat4 view_proj = camera.projection(width / std::max(height, 1.0f)) * camera.view();
    // Pixels per world unit at view distance 1 (perspective; divided by clip.w below) or anywhere (orthographic: w =
    // 1).
    const float pixels_per_unit = camera.orthographic
                                      ? 0.5f * height / camera.ortho_half_height
                                      : 0.5f * height / std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
    std::size_t drawn = 0;
    for (const Light& light : scene.lights) {
        if (!light.local()) continue;
        if (++drawn > kMaxMarkers) break;
        const glm::vec4 clip = view_proj * glm::vec4(light.position, 1.0f);
        if (clip.w <= camera.near_plane) continue;  // behind the eye
        const ImVec2 at((clip.x / clip.w * 0.5f + 0.5f) * width, (0.5f - clip.y / clip.w * 0.5f) * height);
        const glm::vec3 c = glm::clamp(light.color, 0.0f, 1.0f);
        const ImU32 color = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
        const ImU32 faint = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 0.45f));
        list->AddCircleFilled(at, 4.0f, color);
        const float r = light.radius * pixels_per_unit / clip.w;  // the sphere's outline, near enough
        if (r > 2.0f && r < 4.0f * std::max(width, height)) list->AddCircle(at, r, faint, 48, 1.0f);
    }
}

}  // namespace lucerna::viewer
