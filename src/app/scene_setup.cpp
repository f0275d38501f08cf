#include "app/scene_setup.hpp"

#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/scene_loader.hpp"

namespace lucerna {

Scene load_scene_or_demo(const SceneOptions& options, AssetCache& assets) {
    register_builtin_textures(assets.images);
    assets.obj_options = options.obj;
    Scene scene = options.scene.empty() || options.scene == "demo" ? make_demo_scene(assets)
                  : options.scene == "hall"                        ? make_hall(assets, assets_dir())
                                                                   : load_scene(options.scene, assets);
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

namespace {
struct ModeName {
    const char* name;
    ModeOverride mode;
    LightCulling culling;
};
constexpr ModeName kModes[] = {
    {"scene", ModeOverride::Scene, LightCulling::None},
    {"forward", ModeOverride::AllForward, LightCulling::None},
    {"deferred", ModeOverride::AllDeferred, LightCulling::None},
    {"tiled-forward", ModeOverride::AllForward, LightCulling::Tiled},
    {"clustered-forward", ModeOverride::AllForward, LightCulling::Clustered},
    {"tiled-deferred", ModeOverride::AllDeferred, LightCulling::Tiled},
    {"clustered-deferred", ModeOverride::AllDeferred, LightCulling::Clustered},
    {"scene-tiled", ModeOverride::Scene, LightCulling::Tiled},
    {"scene-clustered", ModeOverride::Scene, LightCulling::Clustered},
};
const ModeName& find_mode_name(const std::string& text) {
    for (const ModeName& m : kModes)
        if (text == m.name) return m;
    throw Error("--mode '" + text +
                "': expected forward, deferred, tiled-forward, clustered-forward, tiled-deferred, clustered-deferred, "
                "scene, scene-tiled or scene-clustered");
}
}  // namespace

ModeOverride parse_mode(const std::string& text) {
    return find_mode_name(text).mode;
}

LightCulling parse_culling(const std::string& text) {
    return find_mode_name(text).culling;
}

ViewMode parse_view(const std::string& text) {
    static const std::pair<const char*, ViewMode> names[] = {
        {"final", ViewMode::Final},           {"albedo", ViewMode::Albedo},
        {"normal", ViewMode::Normal},         {"specular", ViewMode::Specular},
        {"depth", ViewMode::Depth},           {"position", ViewMode::Position},
        {"lightcount", ViewMode::LightCount}, {"gridlights", ViewMode::GridLights},
        {"gridslices", ViewMode::GridSlices}};
    for (auto [name, mode] : names)
        if (text == name) return mode;
    throw Error("--view '" + text +
                "': expected final, albedo, normal, specular, depth, position, lightcount, gridlights or gridslices");
}

MtlColors parse_mtl_colors(const std::string& text) {
    if (text == "linear") return MtlColors::Linear;
    if (text == "srgb") return MtlColors::Srgb;
    throw Error("--mtl-colors '" + text + "': expected linear or srgb");
}

}  // namespace lucerna
