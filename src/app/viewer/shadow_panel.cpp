// The main panel's Shadows section: the directional light's cascaded shadow maps (docs/shadows.md).
#include <imgui.h>

#include "app/viewer/ui_context.hpp"

namespace lucerna::viewer {

void shadow_section(UiContext& ui) {
    ShadowSettings& s = ui.state.settings.shadows;
    ImGui::Checkbox("shadows", &s.enabled);
    ImGui::SameLine();
    bool cascades_view = ui.state.settings.view == ViewMode::Cascades;
    if (ImGui::Checkbox("show cascades", &cascades_view))
        ui.state.settings.view = cascades_view ? ViewMode::Cascades : ViewMode::Final;
    ImGui::SliderInt("cascades", &s.cascades, 1, MAX_SHADOW_CASCADES);
    ImGui::Checkbox("keep unchanged cascades", &s.cache);
    static const int sizes[] = {256, 512, 1024, 2048, 4096};
    int size_index = 2;
    for (int i = 0; i < 5; ++i)
        if (sizes[i] == s.resolution) size_index = i;
    if (ImGui::SliderInt("resolution", &size_index, 0, 4, std::to_string(sizes[size_index]).c_str()))
        s.resolution = sizes[size_index];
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
    ImGui::Text("%d light shadowed, %d cascades, %.1f MiB", stats.shadowed_lights, stats.shadow_cascades,
                double(stats.shadow_map_bytes) / (1024.0 * 1024.0));
    ImGui::Text("cascades drawn %d of %d, caster draws %d (%d culled by cascade)", stats.shadow_cascades_drawn,
                stats.shadow_cascades, stats.shadow_casters_drawn, stats.shadow_casters_culled);
}

}  // namespace lucerna::viewer
