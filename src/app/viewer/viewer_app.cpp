#include "app/viewer/viewer_app.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "app/cli_checks.hpp"
#include "app/viewer/window_pixels.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "gl/debug.hpp"
#include "gl/finish.hpp"
#include "gl/headless_context.hpp"
#include "gl/limits.hpp"
#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/scene_loader.hpp"

namespace lucerna::viewer {

ViewerApp::ViewerApp(const ViewerOptions& options, const ViewerState& state)
    : options_(options),
      state_(state),
      window_({.width = options.width, .height = options.height, .title = "Lucerna", .debug = options.debug_gl}),
      imgui_(window_.handle(), options.frames == 0),
      renderer_(shader_dir()),
      shader_watcher_(shader_dir()) {
    window_.set_vsync(state_.vsync);
    vsync_applied_ = state_.vsync;
    if (options.frames > 0 && !state_.animation.play_set) state_.animation.playing = false;
    glfwGetCursorPos(window_.handle(), &last_cursor_.x, &last_cursor_.y);
    if (state_.display.msaa > 0)
        check_msaa_against_driver("--msaa", state_.display.msaa, gl::msaa_sample_counts());  // a usage error

    // The first scene is loaded exactly as `lucerna render` loads it; the seeded extra lights go through the light
    // rig (the same add_random_point_lights call) so the Lights panel can change their count later.
    state_.lights.extra = options.scene.lights;
    state_.lights.seed = options.scene.seed;
    SceneOptions first = options.scene;
    first.lights = 0;
    try {
        install_scene(load_scene_or_demo(first, assets_), first.scene, first.camera);
        state_.animation.clip = choose_clip(scene_, options.scene.animation);  // as `render` posed it
        state_.animation.time = options.scene.time;
    } catch (const Error& e) {
        if (options.frames > 0) throw;  // a scripted run must not quietly show something else
        status_.error = e.what();
        std::fprintf(stderr, "lucerna: error: %s (showing the demo scene)\n", e.what());
        install_scene(load_scene_or_demo(SceneOptions{}, assets_), "", "");
    }
}

void ViewerApp::install_scene(Scene scene, const std::string& source, const std::string& camera_option) {
    const auto [width, height] = window_.framebuffer_size();
    const Camera home =
        choose_camera(scene, camera_option,
                      height > 0 ? float(width) / float(height) : 0.0f);  // may throw: nothing has changed yet
    apply_environment(state_.display, scene);
    apply_display(state_.display, scene, state_.settings);  // glTF scenes: khronos-neutral unless told
    if (const std::vector<int> offered = gl::msaa_sample_counts();
        std::find(offered.begin(), offered.end(), state_.settings.msaa) == offered.end()) {
        std::fprintf(stderr, "lucerna: warning: the scene's msaa %d is not offered by this driver; using %d\n",
                     state_.settings.msaa, offered.back());
        state_.settings.msaa = offered.back();
    }
    // The file's light culling for its per-mesh modes (scene-tiled / scene-clustered; the mode combo can change it).
    if (state_.settings.mode == ModeOverride::Scene && !scene.light_culling.empty())
        state_.settings.culling = scene_mode(scene.light_culling).culling;
    if (state_.normal_factor)
        for (auto& material : scene.materials) material.desc.normal_factor = *state_.normal_factor;
    thumbnails_.clear();
    lights_.capture(scene);
    state_.animation.clip = scene.clips().empty() ? -1 : 0;
    state_.animation.time = 0.0f;
    posed_clip_ = -2;
    scene_ = std::move(scene);
    scene_source_ = source;
    camera_.set_home(home, scene_.bounds());
    lights_.apply(scene_, state_.lights, 0.0);
}

void ViewerApp::open_scene(const std::string& path) {
    try {
        // Not load_scene_or_demo: a scene opened in the viewer gets no seeded lights from the command line.
        Scene scene = path.empty() ? make_demo_scene(assets_) : load_scene(path, assets_);
        install_scene(std::move(scene), path, "");
        status_.error.clear();
        status_.info = "opened " + (path.empty() ? std::string("the demo scene") : path);
        if (options_.frames == 0 && !options_.quiet) {  // as "saved ...": a script driving the window can wait for it
            std::printf("%s\n", status_.info.c_str());
            std::fflush(stdout);
        }
    } catch (const std::exception& e) {
        status_.error = "could not open " + path + ": " + e.what() + " (kept the previous scene)";
        std::fprintf(stderr, "lucerna: error: %s\n", status_.error.c_str());
    }
}

void ViewerApp::handle_keys(const WindowEvents& events) {
    const bool typing = state_.show_ui && imgui_.wants_keyboard();
    for (int key : events.pressed) {
        if (key == GLFW_KEY_F1)
            state_.show_ui = !state_.show_ui;
        else if (key == GLFW_KEY_F12) {
            screenshot_requested_ = true;
            screenshot_with_ui_ = glfwGetKey(window_.handle(), GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                                  glfwGetKey(window_.handle(), GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        } else if (typing)
            continue;
        else if (key == GLFW_KEY_ESCAPE)
            window_.request_close();
        else if (key == GLFW_KEY_TAB)
            camera_.fly_mode = !camera_.fly_mode;
        else if (key == GLFW_KEY_F)
            camera_.frame_scene();
        else if (key == GLFW_KEY_R)
            camera_.reset();
        else if (key == GLFW_KEY_SPACE)
            state_.animation.playing = !state_.animation.playing;
        else if (key == GLFW_KEY_V)
            state_.split.on = !state_.split.on;
        else if (key == GLFW_KEY_B)
            state_.split.difference = !state_.split.difference;
    }
}

void ViewerApp::animate(float seconds) {
    if (scene_.rigs.empty()) return;
    AnimationSettings& a = state_.animation;
    const std::vector<AnimationClip> clips = scene_.clips();
    const float duration = a.clip >= 0 && a.clip < int(clips.size()) ? clips[std::size_t(a.clip)].duration : 0.0f;
    if (a.playing && duration > 0.0f && posed_clip_ == a.clip) {  // the first frame of a clip shows its start
        a.time += seconds * a.speed;
        if (a.loop) {
            a.time = std::fmod(a.time, duration);
            if (a.time < 0.0f) a.time += duration;
        } else if (a.time >= duration || a.time <= 0.0f) {
            a.time = std::clamp(a.time, 0.0f, duration);
            a.playing = false;
        }
    }
    if (a.clip == posed_clip_ && a.time == posed_time_) return;  // paused: nothing to re-pose (or re-skin)
    scene_.animate(a.time, a.clip);
    posed_clip_ = a.clip;
    posed_time_ = a.time;
}

void ViewerApp::handle_camera(const WindowEvents& events, float seconds) {
    GLFWwindow* w = window_.handle();
    glm::dvec2 cursor;
    glfwGetCursorPos(w, &cursor.x, &cursor.y);
    const glm::vec2 delta(cursor - last_cursor_);
    last_cursor_ = cursor;
    auto key = [w](int k) { return glfwGetKey(w, k) == GLFW_PRESS; };
    auto button = [w](int b) { return glfwGetMouseButton(w, b) == GLFW_PRESS; };
    const bool shift = key(GLFW_KEY_LEFT_SHIFT) || key(GLFW_KEY_RIGHT_SHIFT);

    // The split view's divider: a left drag that starts on it moves it (and does not orbit).
    const bool left_down = button(GLFW_MOUSE_BUTTON_LEFT);
    int window_width = 0;
    glfwGetWindowSize(w, &window_width, nullptr);
    if (state_.split.on && !state_.split.difference && window_width > 0) {
        const double divider_x = double(state_.split.divider) * window_width;
        if (left_down && !left_was_down_ && std::abs(cursor.x - divider_x) < 8.0 &&
            !(state_.show_ui && imgui_.wants_mouse()))
            dragging_divider_ = true;
    }
    if (!left_down) dragging_divider_ = false;
    left_was_down_ = left_down;
    if (dragging_divider_) {
        state_.split.divider = float(std::clamp(cursor.x / std::max(window_width, 1), 0.0, 1.0));
    } else if (!(state_.show_ui && imgui_.wants_mouse())) {
        const bool left = button(GLFW_MOUSE_BUTTON_LEFT), right = button(GLFW_MOUSE_BUTTON_RIGHT),
                   middle = button(GLFW_MOUSE_BUTTON_MIDDLE);
        if (delta != glm::vec2(0.0f)) {
            int window_height = 0;
            glfwGetWindowSize(w, nullptr, &window_height);
            if (camera_.fly_mode) {
                if (left || right) camera_.look(delta);
            } else if (middle || right || (left && shift)) {
                camera_.pan(delta, window_height);
            } else if (left) {
                camera_.orbit(delta);
            }
        }
        if (events.scroll != 0.0) camera_.zoom(float(events.scroll));
    }
    if (camera_.fly_mode && !(state_.show_ui && imgui_.wants_keyboard())) {
        FlyKeys fly;
        fly.forward = float(key(GLFW_KEY_W)) - float(key(GLFW_KEY_S));
        fly.right = float(key(GLFW_KEY_D)) - float(key(GLFW_KEY_A));
        fly.up = float(key(GLFW_KEY_E)) - float(key(GLFW_KEY_Q));
        fly.fast = shift;
        camera_.fly(fly, std::min(seconds, 0.1f));  // a long stall must not throw the camera across the scene
    }
}

std::string ViewerApp::next_screenshot_name() const {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    return "lucerna-" + std::string(stamp) + "-" + std::to_string(screenshots_taken_ + 1) + ".png";
}

bool ViewerApp::save(const std::string& path, bool from_window) {
    try {
        const Image image = from_window ? read_window(renderer_.width(), renderer_.height()) : renderer_.read_color();
        write_png(path, image);
        ++screenshots_taken_;
        status_.info = "saved " + path;
        if (options_.frames == 0 && !options_.quiet) {
            std::printf("%s\n", status_.info.c_str());
            std::fflush(stdout);
        }
        return true;
    } catch (const Error& e) {
        status_.error = e.what();
        std::fprintf(stderr, "lucerna: error: %s\n", e.what());
        return false;
    }
}

void ViewerApp::take_screenshots(bool last, bool requested, bool with_ui) {
    // Without UI the picture comes from the offscreen target, the very image `lucerna render` would write.
    if (requested)
        save(options_.screenshot.empty() || options_.frames > 0 ? next_screenshot_name() : options_.screenshot,
             with_ui && state_.show_ui);
    if (!last) return;
    if (!options_.screenshot.empty() && !save(options_.screenshot, state_.show_ui)) failed_ = true;
    if (!options_.window_screenshot.empty() && !save(options_.window_screenshot, true)) failed_ = true;
}

void ViewerApp::frame(bool last) {
    const double frame_ms = frame_clock_.lap();
    const Stopwatch cpu;
    const WindowEvents events = window_.poll();
    // Scripted runs ignore the mouse and keyboard: their pictures must depend on the options alone.
    const bool interactive = options_.frames == 0;
    if (interactive) handle_keys(events);
    for (const auto& path : events.dropped) open_scene(path);
    if (state_.vsync != vsync_applied_) {
        window_.set_vsync(state_.vsync);
        vsync_applied_ = state_.vsync;
    }
    if (shader_watcher_.poll(renderer_.shaders(), run_clock_.ms())) {
        if (shader_watcher_.error().empty())
            std::fprintf(stderr, "lucerna: shaders reloaded\n");
        else
            std::fprintf(stderr, "lucerna: shader reload failed, previous program kept:\n%s",
                         shader_watcher_.error().c_str());
    }
    if (interactive) handle_camera(events, float(frame_ms * 1e-3));
    // Scripted runs step a fixed 1/30 s per frame, so their pictures depend on the options alone.
    animate(interactive ? float(frame_ms * 1e-3) : 1.0f / 30.0f);
    lights_.apply(scene_, state_.lights, run_clock_.ms() * 1e-3);

    const auto [width, height] = window_.framebuffer_size();
    UiRequests requests;
    ++frames_drawn_;
    if (width > 0 && height > 0) {  // zero while minimised
        renderer_.resize(width, height);
        renderer_.timer().set_sync(state_.sync_timing);
        renderer_.render(scene_, camera_.camera(), state_.settings);
        if (state_.split.on) {
            // Picture A kept, then B drawn (the stats panel shows B's frame), compared and shown beside A.
            split_.capture(renderer_.target());
            renderer_.render(scene_, camera_.camera(), split_settings(state_));
            const PictureDifference d = split_.measure(renderer_.shaders(), renderer_.target());
            state_.split.max_difference = d.max;
            state_.split.mean_difference = d.mean;
        }
        if (frames_drawn_ > 1)
            for (const auto& [pass, ms] : renderer_.timer().cpu_results()) {
                auto& sums = after_first_.pass_cpu_ms;
                auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& p) { return p.first == pass; });
                if (it == sums.end()) it = sums.insert(sums.end(), {pass, 0.0});
                it->second += ms;
            }
        if (state_.split.on)
            split_.present(renderer_.shaders(), renderer_.target(), state_.split.divider, state_.split.difference,
                           state_.split.gain);
        else
            present_to_window(renderer_.target().framebuffer(), width, height);
        if (state_.show_ui) {
            imgui_.begin_frame();
            const bool relayout = width != laid_out_for_.x || height != laid_out_for_.y;
            laid_out_for_ = {width, height};
            panels_.clear();
            UiContext ui{state_,    scene_,        scene_source_,   camera_,
                         renderer_, history_,      shader_watcher_, thumbnails_,
                         status_,   panel_memory_, relayout,        assets_.obj_options.mtl_colors,
                         panels_};
            ui.enter_pressed = std::any_of(events.pressed.begin(), events.pressed.end(),
                                           [](int key) { return key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER; });
            requests = draw_main_panel(ui);
            draw_stats_panel(ui);
            draw_material_panel(ui);
            if (state_.lights.show_markers) {
                const ImVec2 size = ImGui::GetIO().DisplaySize;
                draw_light_markers(scene_, camera_.camera(), size.x, size.y);
            }
            imgui_.end_frame();
        }
        take_screenshots(last, screenshot_requested_ || requests.screenshot,
                         requests.screenshot ? requests.screenshot_with_ui : screenshot_with_ui_);
        screenshot_requested_ = false;
    }
    const double cpu_ms = cpu.ms();
    history_.add(frame_ms, cpu_ms);
    if (frames_drawn_ > 1) {
        ++after_first_.frames;
        after_first_.cpu_ms += cpu_ms;
    }
    window_.swap();
    if (requests.mtl_colors) assets_.obj_options.mtl_colors = *requests.mtl_colors;
    if (requests.open) open_scene(requests.open_path);
}

namespace {

std::string format(const char* pattern, auto... values) {
    char text[512];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

}  // namespace

std::string run_summary(int frames, int width, int height, double after_first_wall_ms, int after_first_frames,
                        double after_first_cpu_ms, const std::vector<std::pair<std::string, double>>& pass_cpu_ms,
                        bool sync_timing, const std::vector<std::pair<std::string, double>>& gpu_ms,
                        const std::string& renderer) {
    std::string text = format("view: %d frames at %dx%d", frames, width, height);
    if (after_first_frames > 0) {
        const double frame_ms = after_first_wall_ms / after_first_frames;
        text += format(", after the first: %.2f ms per frame (%.1f FPS), CPU time %.2f ms per frame", frame_ms,
                       1000.0 / frame_ms, after_first_cpu_ms / after_first_frames);
    } else {
        text += " (the first frame, which compiles the shaders, is not timed)";
    }
    text += ", " + renderer + "\n";
    if (after_first_frames > 0 && !pass_cpu_ms.empty()) {
        text += format("view: CPU time per pass (ms per frame, timing %s):", sync_timing ? "sync" : "async");
        for (const auto& [pass, ms] : pass_cpu_ms) text += format(" %s %.2f", pass.c_str(), ms / after_first_frames);
        text += "\n";
    }
    if (!gpu_ms.empty()) {
        text += "view: GPU time per pass (ms, the last query read back):";
        for (const auto& [pass, ms] : gpu_ms) text += format(" %s %.3f", pass.c_str(), ms);
        text += "\n";
    }
    return text;
}

int ViewerApp::run() {
    const auto [width, height] = window_.framebuffer_size();
    if (options_.frames > 0 && (width != options_.width || height != options_.height))
        std::fprintf(stderr, "lucerna: warning: asked for %dx%d, the window's framebuffer is %dx%d\n", options_.width,
                     options_.height, width, height);
    int drawn = 0;
    double after_first_ms = 0.0;
    while (!window_.should_close() && (options_.frames == 0 || drawn < options_.frames)) {
        ++drawn;
        frame(drawn == options_.frames);
        if (drawn > 1) continue;
        after_first_ms = run_clock_.ms();  // the first frame compiles the shaders: not part of the FPS
        // Said once the first frame is up (its programs built), so a script may start editing shaders then.
        if (options_.frames == 0 && !options_.quiet) {
            std::printf("lucerna view: %s, %dx%d, %s (F1: interface, Esc: quit)\n",
                        scene_source_.empty() ? "demo scene" : scene_source_.c_str(), width, height,
                        gl::renderer_string().c_str());
            std::fflush(stdout);
        }
    }
    gl::finish();
    if (options_.frames > 0 && drawn < options_.frames) {
        std::fprintf(stderr, "lucerna: error: the window closed after %d of %d frames\n", drawn, options_.frames);
        failed_ = true;
    }
    if (options_.frames > 0 && !options_.quiet) {
        const std::string summary =
            run_summary(drawn, renderer_.width(), renderer_.height(), run_clock_.ms() - after_first_ms,
                        after_first_.frames, after_first_.cpu_ms, after_first_.pass_cpu_ms, state_.sync_timing,
                        renderer_.timer().results(), gl::renderer_string());
        std::fputs(summary.c_str(), stdout);
        if (state_.split.on) {
            // "split view: forward | deferred msaa 4: max |A-B| 12/255, mean 0.041"
            auto describe = [](const RenderSettings& s) {
                const RenderModeInfo* mode = mode_of(s);
                return (mode ? mode->name : std::string("custom")) +
                       (s.msaa > 1 ? " msaa " + std::to_string(s.msaa) : "") +
                       (s.aa == AntiAliasing::Fxaa ? " fxaa" : "");
            };
            std::printf("split view: %s | %s: max |A-B| %d/255, mean %.3f\n", describe(state_.settings).c_str(),
                        describe(split_settings(state_)).c_str(), state_.split.max_difference,
                        state_.split.mean_difference);
        }
        if (state_.show_ui) std::printf("ui: %s\n", panel_report(panels_, width, height).c_str());
    }
    if (options_.debug_gl && gl::debug_error_count() > 0) {
        std::fprintf(stderr, "lucerna: error: %d GL errors (last: %s)\n", gl::debug_error_count(),
                     gl::last_debug_error().c_str());
        return 1;
    }
    return failed_ ? 1 : 0;
}

}  // namespace lucerna::viewer
