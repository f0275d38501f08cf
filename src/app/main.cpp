// lucerna: render, inspect, benchmark and view OBJ scenes with forward and deferred shading.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/info_command.hpp"
#include "app/render_command.hpp"
#include "core/diagnostics.hpp"
#include "core/error.hpp"

namespace {

void add_scene_options(CLI::App* command, lucerna::SceneOptions& scene) {
    command->add_option("scene", scene.scene, "an .obj file or a scene .json (default: the built-in demo scene)");
    command->add_option("--lights", scene.lights, "add N point lights placed from the seed inside the scene bounds")
        ->check(CLI::Range(0, 1 << 20));
    command->add_option("--seed", scene.seed, "seed for --lights");
    command->add_option("--camera", scene.camera, "auto (frame the bounds) or EYE:TARGET as x,y,z:x,y,z");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Lucerna: forward and deferred rendering of multi-material OBJ scenes"};
    app.set_version_flag("--version", std::string(LUCERNA_VERSION));
    app.require_subcommand(1);

    lucerna::RenderCommandOptions render;
    auto* render_cmd = app.add_subcommand("render", "render one frame headless to a PNG");
    add_scene_options(render_cmd, render.scene);
    render_cmd->add_option("-o,--output", render.output, "output PNG")->capture_default_str();
    render_cmd->add_option("--size", render.size, "WIDTHxHEIGHT")->capture_default_str();
    render_cmd->add_flag("--no-normal-maps", render.no_normal_maps, "ignore normal maps");
    render_cmd->add_flag("--no-specular-maps", render.no_specular_maps, "ignore specular maps");
    render_cmd->add_option("--tangents", render.tangents, "derivative (frame from screen-space derivatives) or vertex");
    render_cmd->add_option("--mode", render.mode, "forward, deferred, or scene (each mesh's render_mode)")
        ->capture_default_str();
    render_cmd->add_option("--view", render.view,
                           "final, albedo, normal, specular, depth, position or lightcount")
        ->capture_default_str();
    render_cmd->add_flag("--debug-gl", render.debug_gl, "GL debug context; fail on any GL error");
    render_cmd->add_flag("-q,--quiet", render.quiet, "print nothing on success");

    std::string info_path;
    bool info_json = false;
    auto* info_cmd = app.add_subcommand("info", "list an OBJ's materials, material sets and warnings");
    info_cmd->add_option("file", info_path, "the .obj file")->required();
    info_cmd->add_flag("--json", info_json, "machine-readable output");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    try {
        if (*render_cmd) {
            lucerna::Diagnostics::set_echo(true);
            return lucerna::run_render(render);
        }
        if (*info_cmd) return lucerna::run_info(info_path, info_json, std::cout, std::cerr);
    } catch (const lucerna::Error& e) {
        std::fprintf(stderr, "lucerna: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucerna: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
