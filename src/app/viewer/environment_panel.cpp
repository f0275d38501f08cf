// The Environment section of the main panel: which environment lights the scene (a built-in or an .hdr file), its
// intensity and rotation, the background, and a thumbnail of the map (tone-mapped for the panel).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "app/viewer/ui_context.hpp"
#include "core/srgb.hpp"
#include "scene/scene_environment.hpp"

namespace lucerna::viewer {

namespace {

constexpr int kThumbWidth = 192, kThumbHeight = 96;

// The map, box-sampled down to the thumbnail and tone mapped c / (1 + c) into sRGB bytes (rows bottom-up for GL).
Image thumbnail_image(const FloatImage& map, float intensity) {
    Image image(kThumbWidth, kThumbHeight, 4);
    for (int y = 0; y < kThumbHeight; ++y)
        for (int x = 0; x < kThumbWidth; ++x) {
            const int x0 = x * map.width / kThumbWidth, x1 = std::max((x + 1) * map.width / kThumbWidth, x0 + 1);
            const int y0 = y * map.height / kThumbHeight, y1 = std::max((y + 1) * map.height / kThumbHeight, y0 + 1);
            glm::vec3 sum(0.0f);
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx) sum += map.at(sx, sy);
            const glm::vec3 c = sum * intensity / float((x1 - x0) * (y1 - y0));
            std::uint8_t* p = image.at(x, kThumbHeight - 1 - y);  // the map's row 0 (zenith) on top
            for (int k = 0; k < 3; ++k) {
                const float t = c[k] / (1.0f + c[k]);
                p[k] = std::uint8_t(std::clamp(linear_to_srgb(t), 0.0f, 1.0f) * 255.0f + 0.5f);
            }
            p[3] = 255;
        }
    return image;
}

// Asks for `source`; apply_pending makes it the scene's on the next frame.
void choose(UiContext& ui, const std::string& source) {
    ui.memory.pending_environment = source;
    ui.status.error.clear();
    ui.status.info =
        "pre-computing the environment maps for " + (source.empty() ? std::string("none") : source) + "...";
}

void apply_pending(UiContext& ui) {
    if (!ui.memory.pending_environment) return;
    const std::string source = *ui.memory.pending_environment;
    ui.memory.pending_environment.reset();
    Diagnostics diagnostics;
    set_environment(ui.scene, make_environment(source, diagnostics));
    ui.state.display.environment = source.empty() ? "none" : source;  // kept when another scene is opened
    if (const Diagnostic* warning = diagnostics.first_warning())
        ui.status.error = warning->text();
    else
        ui.status.info = "environment: " + (source.empty() ? std::string("none") : source);
}

}  // namespace

void environment_section(UiContext& ui) {
    apply_pending(ui);
    SceneEnvironment& env = ui.scene.environment;
    RenderSettings& s = ui.state.settings;
    const char* names[] = {"none", "studio", "sky", "uniform"};
    const std::string current = env.on() ? env.name : "none";
    if (ImGui::BeginCombo("environment", current.c_str())) {
        for (const char* name : names)
            if (ImGui::Selectable(name, current == name)) choose(ui, name == std::string("none") ? "" : name);
        ImGui::EndCombo();
    }
    ImGui::InputText("##hdr", ui.memory.environment_path, sizeof ui.memory.environment_path);
    ImGui::SameLine();
    if (ImGui::Button("load .hdr") && ui.memory.environment_path[0]) choose(ui, ui.memory.environment_path);
    if (env.on()) {
        ImGui::SliderFloat("intensity", &env.intensity, 0.01f, 16.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("rotation", &env.rotation_degrees, -180.0f, 180.0f, "%.0f deg");
        ImGui::Checkbox("image lighting", &s.environment_lighting);
        ImGui::SameLine();
        ImGui::Checkbox("energy compensation", &s.energy_compensation);
        // The thumbnail follows the map and its intensity.
        PanelMemory& m = ui.memory;
        if (m.thumbnail_map != env.map || m.thumbnail_intensity != env.intensity) {
            m.thumbnail = gl::Texture({.width = kThumbWidth,
                                       .height = kThumbHeight,
                                       .internal_format = GL_RGBA8,
                                       .levels = 1,
                                       .wrap = GL_CLAMP_TO_EDGE,
                                       .debug_name = "environment thumbnail"});
            m.thumbnail.upload(thumbnail_image(*env.map, env.intensity));
            m.thumbnail_map = env.map;
            m.thumbnail_intensity = env.intensity;
        }
        ImGui::Image(ImTextureID(std::intptr_t(m.thumbnail.id())), ImVec2(kThumbWidth, kThumbHeight), ImVec2(0, 1),
                     ImVec2(1, 0));
        ImGui::Text("%dx%d, maps %.0f ms, %.1f MB on the GPU", env.map->width, env.map->height,
                    ui.renderer.environment().last_build_ms(),
                    double(ui.renderer.environment().bytes()) / (1024.0 * 1024.0));
    }
    static const char* backgrounds[] = {"colour", "environment", "transparent"};  // Background order
    int background = int(s.background);
    if (ImGui::Combo("background", &background, backgrounds, IM_ARRAYSIZE(backgrounds)))
        s.background = Background(background);
    if (s.background == Background::Color)
        ImGui::ColorEdit3("colour", &s.clear_color.x, ImGuiColorEditFlags_Float);
    else if (s.background == Background::Environment)
        ImGui::SliderFloat("blur", &s.background_blur, 0.0f, 1.0f, "%.2f");
}

}  // namespace lucerna::viewer
