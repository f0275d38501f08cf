#pragma once
// What every command does before drawing: load the scene (or the built-in demo), add seeded lights, pick a camera.
#include <optional>
#include <string>

#include "assets/obj_loader.hpp"
#include "render/render_settings.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

struct SceneOptions {
    std::string scene;  // .obj or .json, or a built-in scene: "demo" (also empty) or "hall"
    int lights = 0;     // extra seeded point lights
    unsigned seed = 1;
    std::string camera = "";  // "" = the scene's camera (or auto), "auto", or "x,y,z:x,y,z"
    ObjLoadOptions obj;       // --strict, --mtl-colors
};

Scene load_scene_or_demo(const SceneOptions& options, AssetCache& assets);
Camera choose_camera(const Scene& scene, const std::string& camera_option);

// "1280x720" -> {1280, 720}; throws lucerna::Error on anything else.
std::pair<int, int> parse_size(const std::string& text);
// Option values shared by render, bench and view.
TangentMode parse_tangents(const std::string& text);
ModeOverride parse_mode(const std::string& text);
// The light culling a mode name selects: "tiled-forward" -> Tiled, "clustered-deferred" -> Clustered, "forward" ->
// None; "scene-tiled"/"scene-clustered" keep each mesh's own mode with culled lights.
LightCulling parse_culling(const std::string& text);
ViewMode parse_view(const std::string& text);
MtlColors parse_mtl_colors(const std::string& text);  // "linear" | "srgb"

}  // namespace lucerna
