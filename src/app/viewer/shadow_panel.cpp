// The main panel's Shadows section: the directional light's cascaded shadow maps and the point and spot lights'
// atlas (docs/shadows.md).
#include <imgui.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

namespace {
// A slider over a few map sizes (the middle one when `value` is none of them).
void size_slider(const char* label, int& value, std::initializer_list<int> sizes) {
    const std::vector<int> list(sizes);
    int index = int(list.size()) / 2;
    for (int i = 0; i < int(list.size()); ++i)
        if (list[std::size_t(i)] == value) index = i;
    if (ImGui::SliderInt(label, &index, 0, int(list.size()) - 1, std::to_string(list[std::size_t(index)]).c_str()))
        value = list[std::size_t(index)];
}
}  // namespace

void shadow_section(UiContext& ui) {
    ShadowSettings& s = ui.state.settings.shadows;
    ImGui::Checkbox("shadows", &s.enabled);
    ImGui::SameLine();
    bool cascades_view = ui.state.settings.view == ViewMode::Cascades;
    if (ImGui::Checkbox("show cascades", &cascades_view))
        ui.state.settings.view = cascades_view ? ViewMode::Cascades : ViewMode::Final;
    ImGui::SliderInt("cascades", &s.cascades, 1, MAX_SHADOW_CASCADES);
    ImGui::Checkbox("keep unchanged maps", &s.cache);
    ImGui::SliderInt("shadowed point/spot lights", &s.local_lights, 0, MAX_SHADOW_LIGHTS);
    size_slider("light face size", s.local_resolution, {64, 128, 256, 512, 1024});
    size_slider("resolution", s.resolution, {256, 512, 1024, 2048, 4096});
    ImGui::SliderFloat("split lambda", &s.split_lambda, 0.0f, 1.0f, "%.2f");
    int filter = s.filter <= 1 ? 0 : s.filter <= 3 ? 1 : 2;
    if (ImGui::Combo("filter", &filter,
                     "1 tap\0"
                     "2x2 taps (3x3 texels)\0"
                     "4x4 taps (5x5 texels)\0"))
        s.filter = 1 + 2 * filter;
    ImGui::SliderFloat("normal offset", &s.normal_offset, 0.0f, 5.0f, "%.2f texels");
    ImGui::SliderFloat("depth bias", &s.depth_bias, 0.0f, 5.0f, "%.2f texels");
    ImGui::SliderFloat("distance", &s.max_distance, 0.0f, 500.0f, s.max_distance > 0.0f ? "%.1f" : "scene",
                       ImGuiSliderFlags_Logarithmic);
    const FrameStats& stats = ui.renderer.stats();
    ImGui::Text("%d lights shadowed (%d point/spot), %d cascades, %.1f MiB", stats.shadowed_lights,
                stats.shadowed_local_lights, stats.shadow_cascades, double(stats.shadow_map_bytes) / (1024.0 * 1024.0));
    ImGui::Text("light faces drawn %d of %d (%d out of view)", stats.shadow_faces_drawn, stats.shadow_faces,
                stats.shadow_faces_hidden);
    ImGui::Text("cascades drawn %d of %d, caster draws %d (%d culled by cascade or face)", stats.shadow_cascades_drawn,
                stats.shadow_cascades, stats.shadow_casters_drawn, stats.shadow_casters_culled);
}

}  // namespace lucerna::viewer
