#include "app/render_command.hpp"

#include <chrono>
#include <cstdio>

#include "app/command.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"
#include "core/paths.hpp"
#include "gl/debug.hpp"
#include "gl/headless_context.hpp"
#include "render/renderer.hpp"

namespace lucerna {

int run_render(const RenderCommandOptions& options) {
    const auto [width, height] = parse_size(options.size);
    RenderSettings settings;
    settings.toggles.normal_maps = !options.no_normal_maps;
    settings.toggles.specular_maps = !options.no_specular_maps;
    if (!options.tangents.empty()) {
        settings.toggles.override_tangents = true;
        settings.toggles.tangents = parse_tangents(options.tangents);
    }
    settings.mode = parse_mode(options.mode);
    settings.view = parse_view(options.view);

    const auto start = std::chrono::steady_clock::now();
#ifdef NDEBUG
    const bool debug = options.debug_gl;
#else
    const bool debug = true;  // debug builds always report GL errors
#endif
    gl::HeadlessContext context({.debug = debug, .echo_debug = debug});
    AssetCache assets;
    Scene scene = load_scene_or_demo(options.scene, assets);
    const Camera camera = choose_camera(scene, options.scene.camera);
    apply_display(options.display, scene, settings);

    Renderer renderer(shader_dir());
    renderer.resize(width, height);
    renderer.render(scene, camera, settings);
    Image image = renderer.read_color();
    write_png(options.output, image);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!options.quiet) {
        const auto& stats = renderer.stats();
        std::printf("%s: %dx%d, %zu objects, %zu point lights, %d draws, %zu triangles, %.2f s (%s)\n",
                    options.output.c_str(), width, height, scene.objects.size(), scene.point_light_count(),
                    stats.draw_calls, stats.triangles, seconds, context.description().c_str());
    }
    if (debug && gl::debug_error_count() > 0) {
        std::fprintf(stderr, "lucerna: %d GL errors (last: %s)\n", gl::debug_error_count(),
                     gl::last_debug_error().c_str());
        return 1;
    }
    return 0;
}

void add_scene_options(CLI::App* command, SceneOptions& scene) {
    command->add_option("scene", scene.scene, "an .obj file or a scene .json (default: the built-in demo scene)");
    command->add_option("--lights", scene.lights, "add N point lights placed from the seed inside the scene bounds")
        ->check(CLI::Range(0, 1 << 20));
    command->add_option("--seed", scene.seed, "seed for --lights");
    command->add_option("--camera", scene.camera, "auto (frame the bounds) or EYE:TARGET as x,y,z:x,y,z");
}

Command add_render_command(CLI::App& app) {
    auto options = std::make_shared<RenderCommandOptions>();
    auto* cmd = app.add_subcommand("render", "render one frame headless to a PNG");
    add_scene_options(cmd, options->scene);
    add_display_options(cmd, options->display);
    cmd->add_option("-o,--output", options->output, "output PNG")->capture_default_str();
    cmd->add_option("--size", options->size, "WIDTHxHEIGHT")->capture_default_str();
    cmd->add_flag("--no-normal-maps", options->no_normal_maps, "ignore normal maps");
    cmd->add_flag("--no-specular-maps", options->no_specular_maps, "ignore specular maps");
    cmd->add_option("--tangents", options->tangents,
                    "derivative (frame from screen-space derivatives) or vertex (precomputed); default per material");
    cmd->add_option("--mode", options->mode, "forward, deferred, or scene (each mesh's render_mode)")
        ->capture_default_str();
    cmd->add_option("--view", options->view, kViewNames)->capture_default_str();
    cmd->add_flag("--debug-gl", options->debug_gl, "GL debug context; fail on any GL error");
    cmd->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    return {cmd, [options] {
                Diagnostics::set_echo(true);
                return run_render(*options);
            }};
}

}  // namespace lucerna
