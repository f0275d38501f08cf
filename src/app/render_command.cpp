#include "app/render_command.hpp"

#include <chrono>
#include <cstdio>

#include "core/image.hpp"
#include "gl/debug.hpp"
#include "gl/headless_context.hpp"
#include "core/paths.hpp"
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
    gl::HeadlessContext context({.debug = options.debug_gl, .echo_debug = options.debug_gl});
    AssetCache assets;
    Scene scene = load_scene_or_demo(options.scene, assets);
    const Camera camera = choose_camera(scene, options.scene.camera);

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
    if (options.debug_gl && gl::debug_error_count() > 0) {
        std::fprintf(stderr, "lucerna: %d GL errors (last: %s)\n", gl::debug_error_count(),
                     gl::last_debug_error().c_str());
        return 1;
    }
    return 0;
}

}  // namespace lucerna
