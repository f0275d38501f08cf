#pragma once
// The viewer's frame loop: window events -> camera, lights, shader reload -> Renderer into its offscreen target ->
// raw blit to the window -> ImGui on top -> swap. Owns everything that lives in the window's GL context, declared
// so the context (Window) is destroyed last.
#include <memory>
#include <string>
#include <vector>

#include "app/scene_setup.hpp"
#include "app/viewer/camera_controller.hpp"
#include "app/viewer/frame_history.hpp"
#include "app/viewer/gui_layer.hpp"
#include "app/viewer/light_rig.hpp"
#include "app/viewer/shader_watcher.hpp"
#include "app/viewer/thumbnails.hpp"
#include "app/viewer/ui_context.hpp"
#include "app/viewer/viewer_state.hpp"
#include "app/viewer/window.hpp"
#include "render/renderer.hpp"
#include "render/split_view.hpp"
#include "scene/asset_cache.hpp"

namespace lucerna::viewer {

struct ViewerOptions {
    SceneOptions scene;
    int width = 1280, height = 720;
    int frames = 0;                 // > 0: draw this many frames, then exit (scripted runs and tests)
    std::string screenshot;         // scripted: the last frame; interactive: where F12 writes (else a timestamped name)
    std::string window_screenshot;  // scripted: also read the window's back buffer (test of the blit path)
    bool debug_gl = false;
    bool quiet = false;
};

class ViewerApp {
public:
    ViewerApp(const ViewerOptions& options, const ViewerState& state);
    // Runs until the window closes (or the scripted frame count is reached); returns the exit code.
    int run();

private:
    void frame(bool last);
    void present(int width, int height);
    void handle_keys(const WindowEvents& events);
    void handle_camera(const WindowEvents& events, float seconds);
    void animate(float seconds);  // advances the clip's time (when playing) and poses the scene where it changed
    void open_scene(const std::string& path);  // "" = the built-in demo; on failure the current scene stays
    void install_scene(Scene scene, const std::string& source, const std::string& camera_option);
    void take_screenshots(bool last, bool requested, bool with_ui);
    bool save(const std::string& path, bool from_window);
    std::string next_screenshot_name() const;

    ViewerOptions options_;
    ViewerState state_;
    Window window_;  // first member: the GL context outlives everything below
    ImGuiLayer imgui_;
    Renderer renderer_;
    AssetCache assets_;
    Thumbnails thumbnails_;
    Scene scene_;
    std::string scene_source_;
    LightRig lights_;
    CameraController camera_;
    ShaderWatcher shader_watcher_;
    FrameHistory history_;
    StatusLine status_;
    PanelMemory panel_memory_;
    std::vector<PanelRect> panels_;  // where the panels were last drawn (the scripted run's "ui:" line)
    Stopwatch run_clock_, frame_clock_;
    glm::dvec2 last_cursor_{0.0};
    SplitView split_;
    bool dragging_divider_ = false, left_was_down_ = false;
    glm::ivec2 laid_out_for_{0};  // window size the panels were last placed for
    bool vsync_applied_ = false;
    int posed_clip_ = -2;  // what scene_ was last posed at (animate)
    float posed_time_ = -1.0f;
    bool screenshot_requested_ = false;  // F12 (with shift: the window, UI included)
    bool screenshot_with_ui_ = false;
    int screenshots_taken_ = 0;
    bool failed_ = false;  // a scripted run that could not do what it was asked exits non-zero
    // Sums over the frames after the first (which compiles the shaders), for the scripted run's summary.
    struct RunTotals {
        int frames = 0;
        double cpu_ms = 0.0;
        std::vector<std::pair<std::string, double>> pass_cpu_ms;  // per pass, in the order passes first ran
    };
    RunTotals after_first_;
    int frames_drawn_ = 0;
};

// The lines a scripted run prints at exit: the frame count, the mean frame time and the FPS it gives (both from the
// wall time of the frames after the first), the mean CPU time per frame, then the CPU time per pass and the last
// GPU query results.
std::string run_summary(int frames, int width, int height, double after_first_wall_ms, int after_first_frames,
                        double after_first_cpu_ms, const std::vector<std::pair<std::string, double>>& pass_cpu_ms,
                        bool sync_timing, const std::vector<std::pair<std::string, double>>& gpu_ms,
                        const std::string& renderer);

}  // namespace lucerna::viewer
