#pragma once
// What the ImGui panels see and what they ask for. Panels edit the state, the scene's materials and the camera in
// place; anything that must wait for the frame to end (loading a file, saving a screenshot) comes back as a request.
#include <imgui.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/camera_controller.hpp"
#include "app/viewer/frame_history.hpp"
#include "app/viewer/shader_watcher.hpp"
#include "app/viewer/thumbnails.hpp"
#include "app/viewer/viewer_state.hpp"
#include "assets/mtl_parser.hpp"
#include "gl/texture.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace lucerna::viewer {

struct StatusLine {
    std::string error;  // last failure (file that did not load, screenshot that could not be written)
    std::string info;   // last success worth saying (screenshot saved, scene loaded)
};

// Widget state that must survive from one frame to the next (ImGui is immediate mode).
struct PanelMemory {
    char open_path[1024] = "";
    char environment_path[1024] = "";
    // An environment chosen in the panel, applied a frame later so the status line says it is being pre-computed
    // (about half a second on llvmpipe) before the frame that does it.
    std::optional<std::string> pending_environment;
    bool screenshot_with_ui = false;
    // The environment's thumbnail and what it was made from.
    gl::Texture thumbnail;
    std::shared_ptr<const FloatImage> thumbnail_map;
    float thumbnail_intensity = 0.0f;
    // Last frame's Stats and Materials rectangles (x, y, width, height; width 0: not drawn yet): the Stats panel,
    // which grows with its open sections, stops above the Materials panel where the two share columns.
    ImVec4 stats_rect{0, 0, 0, 0}, materials_rect{0, 0, 0, 0};
};

// Where a panel ended up this frame, for the scripted run's report (how much of the window the interface covers,
// and whether anything is cut off at a panel's right edge).
struct PanelRect {
    std::string name;
    float x = 0, y = 0, width = 0, height = 0;
    float overflow = 0;  // how far the widest item reaches past the panel's visible right edge, in pixels (> 0: cut)
};

struct UiContext {
    ViewerState& state;
    Scene& scene;
    const std::string& scene_source;  // path, or "" for the demo
    CameraController& camera;
    Renderer& renderer;
    const FrameHistory& history;
    const ShaderWatcher& shaders;
    Thumbnails& thumbnails;
    StatusLine& status;
    PanelMemory& memory;
    bool relayout;         // first frame or the window changed size: panels go back to their places along the edges
    MtlColors mtl_colors;  // how the open scene's MTL colours were read
    std::vector<PanelRect>& panels;  // each panel adds its rectangle (report_panel)
    // Enter (or keypad Enter) went down during this frame's event poll. ImGui 1.86's GLFW backend keeps only whether a
    // key is down, so a key pressed and released within one slow frame (a normal tap at llvmpipe's 2-10 FPS) never
    // reaches ImGui; the path field reads this instead.
    bool enter_pressed = false;
};

// Records the current panel's rectangle and horizontal overflow; call just before ImGui::End().
void report_panel(UiContext& ui, const char* name);
// "panels cover 31.2% of 1280x720 (...); cut off: none; overlaps: none": the union of the rectangles, clipped to the
// window, the panels whose items reach past their right edge, and the pairs of panels that cover each other
// ("Stats/Materials 120x40").
std::string panel_report(const std::vector<PanelRect>& panels, int width, int height);

// The condition for SetNextWindowPos/Size: forced on relayout, else only the first time (the user may move them).
inline ImGuiCond layout_condition(const UiContext& ui) {
    return ui.relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
}

struct UiRequests {
    bool open = false;
    std::string open_path;                // "" = the built-in demo
    std::optional<MtlColors> mtl_colors;  // reopen with MTL colours read this way
    bool screenshot = false;
    bool screenshot_with_ui = false;
};

// The panels, one file each: scene/camera/rendering/lights/shaders, materials, stats, light markers.
UiRequests draw_main_panel(UiContext& ui);
void environment_section(UiContext& ui);  // part of the main panel (environment_panel.cpp)
void shadow_section(UiContext& ui);       // part of the main panel (shadow_panel.cpp)
void animation_section(UiContext& ui);    // part of the main panel, for scenes with clips (animation_panel.cpp)
void draw_material_panel(UiContext& ui);
void draw_stats_panel(UiContext& ui);
void draw_light_markers(const Scene& scene, const Camera& camera, float width, float height);

}  // namespace lucerna::viewer
