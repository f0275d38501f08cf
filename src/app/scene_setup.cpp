#include "app/scene_setup.hpp"

#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "scene/demo_scene.hpp"
#include "scene/scene_loader.hpp"

namespace lucerna {

Scene load_scene_or_demo(const SceneOptions& options, AssetCache& assets) {
    register_builtin_textures(assets.images);
    assets.obj_options = options.obj;
    Scene scene = options.scene.empty() ? make_demo_scene(assets) : load_scene(options.scene, assets);
    add_random_point_lights(scene, options.lights, options.seed);
    return scene;
}

Camera choose_camera(const Scene& scene, const std::string& camera_option) {
    if (camera_option.empty()) return scene.has_camera ? scene.camera : frame_bounds(scene.bounds());
    return parse_camera(camera_option, scene.bounds());
}

std::pair<int, int> parse_size(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0 ||
        w > 16384 || h > 16384)
        throw Error("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 1280x720 (at most 16384 each)");
    return {w, h};
}

TangentMode parse_tangents(const std::string& text) {
    if (text == "derivative") return TangentMode::Derivative;
    if (text == "vertex") return TangentMode::Vertex;
    throw Error("--tangents '" + text + "': expected derivative or vertex");
}

ModeOverride parse_mode(const std::string& text) {
    if (text == "scene") return ModeOverride::Scene;
    if (text == "forward") return ModeOverride::AllForward;
    if (text == "deferred") return ModeOverride::AllDeferred;
    throw Error("--mode '" + text + "': expected forward, deferred or scene");
}

ViewMode parse_view(const std::string& text) {
    static const std::pair<const char*, ViewMode> names[] = {
        {"final", ViewMode::Final},          {"albedo", ViewMode::Albedo}, {"normal", ViewMode::Normal},
        {"specular", ViewMode::Specular},    {"depth", ViewMode::Depth},   {"position", ViewMode::Position},
        {"lightcount", ViewMode::LightCount}};
    for (auto [name, mode] : names)
        if (text == name) return mode;
    throw Error("--view '" + text + "': expected final, albedo, normal, specular, depth, position or lightcount");
}

MtlColors parse_mtl_colors(const std::string& text) {
    if (text == "linear") return MtlColors::Linear;
    if (text == "srgb") return MtlColors::Srgb;
    throw Error("--mtl-colors '" + text + "': expected linear or srgb");
}

}  // namespace lucerna
