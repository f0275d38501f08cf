// The left-hand panel: scene and files, camera, rendering switches, lights, shader reload status.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/viewer/ui_context.hpp"
#include "gl/limits.hpp"
#include "render/render_modes.hpp"

namespace lucerna::viewer {

namespace {

const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kDimColor(0.7f, 0.7f, 0.7f, 1.0f);
constexpr float kPanelWidth = 300.0f;

std::size_t triangle_count(const Scene& scene) {
    std::size_t n = 0;
    for (const auto& object : scene.objects)
        if (object.mesh.data) n += object.mesh.data->triangle_count();
    return n;
}

void scene_section(UiContext& ui, UiRequests& requests) {
    char* path = ui.memory.open_path;
    const Scene& scene = ui.scene;
    ImGui::PushTextWrapPos(0.0f);  // a long path wraps instead of running past the panel's edge
    ImGui::TextUnformatted(ui.scene_source.empty() ? "built-in demo scene" : ui.scene_source.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextColored(kDimColor, "%zu objects, %zu triangles, %zu lights", scene.objects.size(), triangle_count(scene),
                       scene.lights.size());
    // The default rig stands aside while the environment lights the scene (Light::default_rig): say so.
    const auto rig =
        std::count_if(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.default_rig; });
    if (rig > 0 && scene.environment.on() && ui.state.settings.environment_lighting)
        ImGui::TextColored(kDimColor, "(%d of them off: the default rig)", int(rig));
    ImGui::SetNextItemWidth(-110.0f);
    bool entered = ImGui::InputTextWithHint("##path", ".obj or scene .json", path, sizeof ui.memory.open_path,
                                            ImGuiInputTextFlags_EnterReturnsTrue);
    entered |= ui.enter_pressed && ImGui::IsItemActive();  // a tap within one frame, which ImGui does not see
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && path[0]) {
        requests.open = true;
        requests.open_path = path;
    }
    ImGui::SameLine();
    if (ImGui::Button("Demo")) {
        requests.open = true;
        requests.open_path.clear();
    }
    ImGui::TextColored(kDimColor, "or drop a file onto the window");
    // How OBJ files' MTL colours are read: reloading the scene is what changes them.
    int colors = int(ui.mtl_colors);
    ImGui::TextUnformatted("MTL colours");
    ImGui::SameLine();
    bool changed = ImGui::RadioButton("linear", &colors, int(MtlColors::Linear));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("sRGB (three.js)", &colors, int(MtlColors::Srgb));
    if (changed && colors != int(ui.mtl_colors)) {
        requests.open = true;
        requests.open_path = ui.scene_source;
        requests.mtl_colors = MtlColors(colors);
    }
    if (!ui.status.error.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kErrorColor, "%s", ui.status.error.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::SmallButton("Dismiss")) ui.status.error.clear();
    }
    if (!ui.status.info.empty()) ImGui::TextColored(kDimColor, "%s", ui.status.info.c_str());
    const auto& warnings = scene.diagnostics.items();
    if (!warnings.empty() && ImGui::TreeNode("warnings", "Load warnings (%zu)", warnings.size())) {
        ImGui::PushTextWrapPos(0.0f);
        for (const auto& w : warnings) ImGui::TextUnformatted(w.text().c_str());
        ImGui::PopTextWrapPos();
        ImGui::TreePop();
    }
}

void camera_section(UiContext& ui) {
    CameraController& cc = ui.camera;
    int fly = cc.fly_mode ? 1 : 0;
    ImGui::RadioButton("Orbit", &fly, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Fly (Tab)", &fly, 1);
    cc.fly_mode = fly == 1;
    if (ImGui::Button("Frame (F)")) cc.frame_scene();
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)")) cc.reset();
    Camera& c = cc.camera();
    const float step = 0.01f * std::max(cc.distance(), 1e-3f);
    if (ImGui::DragFloat3("eye", &c.eye.x, step) | ImGui::DragFloat3("target", &c.target.x, step))
        cc.update_clip_planes();
    if (c.orthographic)
        ImGui::DragFloat("half height", &c.ortho_half_height, step, 1e-4f, 1e6f, "%.3f");  // orthographic: the size
    else
        ImGui::SliderFloat("fov y", &c.fov_y_degrees, 10.0f, 120.0f, "%.0f deg");
    // Switching keeps the picture's size at the target: half height = distance x tan(fov / 2).
    if (ImGui::Checkbox("orthographic", &c.orthographic) && c.orthographic)
        c.ortho_half_height = std::max(cc.distance(), 1e-3f) * std::tan(glm::radians(c.fov_y_degrees) * 0.5f);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kDimColor, cc.fly_mode ? "drag: look, WASD: move, Q/E: down/up, shift: fast"
                                              : "drag: orbit, right/middle drag: pan, wheel: zoom");
    ImGui::PopTextWrapPos();
}

void rendering_section(UiContext& ui, UiRequests& requests) {
    RenderSettings& s = ui.state.settings;
    // The render-mode table (render/render_modes.hpp): one entry per mode, its help as the tooltip.
    const RenderModeInfo* current = mode_of(s);
    if (ImGui::BeginCombo("mode", current ? current->name.c_str() : "(custom)")) {
        for (const RenderModeInfo& mode : render_modes()) {
            if (!mode.interactive()) continue;
            if (ImGui::Selectable(mode.name.c_str(), &mode == current)) apply_mode(mode, s);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", mode.description.c_str());
        }
        ImGui::EndCombo();
    }
    ImGui::Checkbox("depth pre-pass", &s.depth_prepass);
    ImGui::SameLine();
    bool fxaa = s.aa == AntiAliasing::Fxaa;
    if (ImGui::Checkbox("FXAA", &fxaa)) s.aa = fxaa ? AntiAliasing::Fxaa : AntiAliasing::None;
    // MSAA: the sample counts this driver offers for every target (asked once).
    static const std::vector<int> offered = gl::msaa_sample_counts();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 3.0f);
    if (ImGui::BeginCombo("MSAA", (std::to_string(s.msaa) + "x").c_str())) {
        for (int n : offered)
            if (ImGui::Selectable((std::to_string(n) + "x").c_str(), n == s.msaa)) s.msaa = n;
        ImGui::EndCombo();
    }
    static const char* views[] = {"final",          "albedo",      "normal",      "specular",
                                  "depth",          "position",    "light count", "lights per tile/cluster",
                                  "cluster slices", "base colour", "roughness",   "metallic",
                                  "occlusion",      "irradiance",  "reflection",  "shadow cascades",
                                  "msaa per-sample"};  // ViewMode order
    int view = int(s.view);
    if (ImGui::Combo("view", &view, views, IM_ARRAYSIZE(views))) s.view = ViewMode(view);
    ImGui::Checkbox("diffuse maps", &s.toggles.diffuse_maps);
    ImGui::SameLine();
    ImGui::Checkbox("normal", &s.toggles.normal_maps);
    ImGui::SameLine();
    ImGui::Checkbox("specular", &s.toggles.specular_maps);
    static const char* tangents[] = {"per material", "derivative", "vertex"};
    int t = s.toggles.override_tangents ? 1 + int(s.toggles.tangents) : 0;
    if (ImGui::Combo("tangents", &t, tangents, IM_ARRAYSIZE(tangents))) {
        s.toggles.override_tangents = t != 0;
        if (t != 0) s.toggles.tangents = TangentMode(t - 1);
    }
    static const char* tonemaps[] = {"none", "aces", "khronos neutral"};
    int tonemap = int(s.tonemap);
    if (ImGui::Combo("tone map", &tonemap, tonemaps, IM_ARRAYSIZE(tonemaps))) s.tonemap = Tonemap(tonemap);
    ImGui::SliderFloat("exposure (EV)", &s.exposure, -6.0f, 6.0f, "%.1f");
    ImGui::Checkbox("vsync", &ui.state.vsync);
    ImGui::SameLine();
    bool& with_ui = ui.memory.screenshot_with_ui;
    if (ImGui::Button("Screenshot (F12)")) {
        requests.screenshot = true;
        requests.screenshot_with_ui = with_ui;
    }
    ImGui::SameLine();
    ImGui::Checkbox("with UI", &with_ui);
    ImGui::TextColored(kDimColor, "F1: hide this interface");
}

void lights_section(UiContext& ui) {
    LightSettings& l = ui.state.lights;
    std::size_t point = ui.scene.point_light_count();
    ImGui::Text("%zu point, %zu directional", point, ui.scene.lights.size() - point);
    ImGui::SliderInt("extra lights", &l.extra, 0, 4096, "%d", ImGuiSliderFlags_Logarithmic);
    int seed = int(l.seed);
    if (ImGui::InputInt("seed", &seed)) l.seed = unsigned(std::max(seed, 0));
    ImGui::SliderFloat("radius x", &l.radius_scale, 0.05f, 10.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("intensity x", &l.intensity_scale, 0.0f, 10.0f, "%.2f");
    ImGui::Checkbox("animate", &l.animate);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100.0f);
    ImGui::SliderFloat("speed", &l.speed, 0.0f, 5.0f, "%.1f");
    ImGui::Checkbox("show light volumes", &l.show_markers);
}

void shader_section(UiContext& ui) {
    ImGui::TextColored(kDimColor, "%s", ui.renderer.shaders().root().string().c_str());
    ImGui::Text("hot reload: on save (%d rebuilds)", ui.shaders.reloads());
    if (!ui.shaders.error().empty()) {
        ImGui::TextColored(kErrorColor, "compile failed, previous program kept:");
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kErrorColor, "%s", ui.shaders.error().c_str());
        ImGui::PopTextWrapPos();
    }
}

}  // namespace

UiRequests draw_main_panel(UiContext& ui) {
    UiRequests requests;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(10, 10), layout_condition(ui));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, 0), layout_condition(ui));  // height 0: fit the contents
    ImGui::SetNextWindowSizeConstraints(ImVec2(200, 100),
                                        ImVec2(std::max(200.0f, display.x - 20), std::max(100.0f, display.y - 20)));
    ImGui::Begin("Lucerna");
    // Sliders and combos leave room for the longest label on their right, so no label is cut at the panel's edge.
    ImGui::PushItemWidth(-(ImGui::CalcTextSize("exposure (EV)").x + ImGui::GetStyle().ItemInnerSpacing.x + 4.0f));
    // Scene and Rendering start open, Camera and Lights closed: the panel then leaves most of a 1280x720 window free.
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) scene_section(ui, requests);
    if (ImGui::CollapsingHeader("Camera")) camera_section(ui);
    if (ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) rendering_section(ui, requests);
    if (ImGui::CollapsingHeader("Environment")) environment_section(ui);
    if (ImGui::CollapsingHeader("Shadows")) shadow_section(ui);
    if (!ui.scene.rigs.empty() && ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen))
        animation_section(ui);
    if (ImGui::CollapsingHeader("Lights")) lights_section(ui);
    // Open by default only when something went wrong, so a broken shader is impossible to miss.
    if (!ui.shaders.error().empty()) ImGui::SetNextItemOpen(true);
    if (ImGui::CollapsingHeader("Shaders")) shader_section(ui);
    ImGui::PopItemWidth();
    report_panel(ui, "Lucerna");
    ImGui::End();
    return requests;
}

}  // namespace lucerna::viewer
