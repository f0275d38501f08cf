// `lucerna view [SCENE]`: the interactive viewer, and its scripted form for tests (--frames N --screenshot out.png).
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/command.hpp"
#include "app/scene_setup.hpp"
#include "app/viewer/viewer_app.hpp"
#include "app/viewer/viewer_state.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

namespace {

struct ViewCommandOptions {
    viewer::ViewerOptions viewer;
    std::string size = "1280x720";
    std::string mode = "scene";
    std::string view = "final";
    std::vector<std::string> sets;
    bool show_ui = false;
    DisplayOptions display;
};

int run_view(ViewCommandOptions& options) {
    viewer::ViewerState state;
    as_usage_error([&] {  // fail before a window opens
        std::tie(options.viewer.width, options.viewer.height) = parse_size(options.size);
        apply_mode(viewer_mode(options.mode), state.settings);
        state.settings.view = parse_view(options.view);
        state.display = options.display;
        parse_tonemap(options.display.tonemap.empty() ? "none" : options.display.tonemap);
        state.show_ui = options.viewer.frames == 0 || options.show_ui;  // scripted runs draw the bare scene
        for (const auto& set : options.sets) viewer::apply_setting(state, set);
    });
    viewer::ViewerApp app(options.viewer, state);
    return app.run();
}

}  // namespace

Command add_view_command(CLI::App& app) {
    auto options = std::make_shared<ViewCommandOptions>();
    auto& v = options->viewer;
    auto* cmd = app.add_subcommand("view", "open a window on a scene (GLFW + Dear ImGui); see docs/viewer.md");
    add_scene_options(cmd, v.scene);
    add_display_options(cmd, options->display);
    cmd->add_option("--size", options->size, "window size WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(checked_by("--size", [](const std::string& text) { parse_size(text); }));
    cmd->add_option("--mode", options->mode, mode_help())
        ->capture_default_str()
        ->check(checked_by("--mode", [](const std::string& text) { viewer_mode(text); }));
    cmd->add_option("--view", options->view, kViewNames)
        ->capture_default_str()
        ->check(checked_by("--view", [](const std::string& text) { parse_view(text); }));
    cmd->add_option("--set", options->sets,
                    "key=value, repeatable: normal_maps|specular_maps|diffuse_maps=on|off, mode=..., view=..., "
                    "tangents=derivative|vertex|material, normal_factor=F, vsync=on|off, timing=sync|async, ui=on|off, "
                    "animate=on|off, markers=on|off, light_radius=F, light_intensity=F");
    cmd->add_option("--frames", v.frames, "draw N frames, then exit (scripted run; UI hidden unless --show-ui)")
        ->check(CLI::Range(1, 1 << 30));
    cmd->add_option("--screenshot", v.screenshot,
                    "PNG of the last frame with --frames (else where F12 saves); from the offscreen target unless the "
                    "UI is shown");
    cmd->add_option("--window-screenshot", v.window_screenshot,
                    "with --frames: also save the window's back buffer (checks the blit to the window)");
    cmd->add_flag("--show-ui", options->show_ui, "draw the interface in a scripted run (and in its screenshot)");
    cmd->add_flag("--debug-gl", v.debug_gl, "GL debug context; exit non-zero on any GL error");
    cmd->add_flag("-q,--quiet", v.quiet, "print nothing on success");
    return {cmd, [options] {
                Diagnostics::set_echo(true);
                return run_view(*options);
            }};
}

}  // namespace lucerna
