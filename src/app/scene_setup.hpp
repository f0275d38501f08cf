#pragma once
// What every command does before drawing: load the scene (or the built-in demo), add seeded lights, pick a camera.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/obj_loader.hpp"
#include "render/render_modes.hpp"
#include "render/render_settings.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// --exposure / --tonemap as given ("" / NaN: the scene's own, see apply_display).
struct DisplayOptions {
    std::string tonemap;
    std::string exposure;
    float anisotropy = kDefaultAnisotropy;
    // The environment and background (docs/environment.md); "" / unset: the scene's.
    std::string environment;
    std::optional<float> environment_intensity, environment_rotation;
    std::string ambient;  // --ambient F or R,G,B (linear): the flat ambient term; "": the scene's
    std::string background;
    std::optional<float> background_blur;
    bool energy_compensation = true;       // multiple-scattering compensation of the environment's GGX specular
    ShadowSettings shadows;                // --shadows, --shadow-* (docs/shadows.md)
    AntiAliasing aa = AntiAliasing::None;  // --aa (docs/antialiasing.md)
    int msaa = 0;                          // --msaa samples per pixel (0: the scene file's "msaa", else 1)
};

// The background when neither the options nor the scene choose one: a neutral mid grey (sRGB 0.5, as f3d and the
// three.js editor), so that black objects stay visible.
inline constexpr float kDefaultBackgroundSrgb = 0.5f;

struct SceneOptions {
    std::string scene;  // .obj or .json, or a built-in scene: "demo" (also empty) or "hall"
    int lights = 0;     // extra seeded point lights
    unsigned seed = 1;
    std::string camera = "";  // "" = the scene's camera (or auto), "auto", or "x,y,z:x,y,z"
    ObjLoadOptions obj;       // --strict, --mtl-colors
    // Animated glTF files (docs/animation.md): the clip (an index or a name; "" the first, "none" the rest pose)
    // and the time in seconds it is posed at.
    std::string animation;
    float time = 0.0f;
};

// Loads the scene and poses it at options.time into options.animation.
Scene load_scene_or_demo(const SceneOptions& options, AssetCache& assets);
// The clip an --animation value names in `scene`: -1 for "none" (and for a scene without clips), 0 for "". Throws
// lucerna::Error listing the clips for an index or a name it does not have.
int choose_clip(const Scene& scene, const std::string& animation);
// Registers --exposure, --tonemap, --anisotropy, --environment*, --background* on `command`.
// With `shadows_axis` (lucerna bench), --shadows takes a list (on,off) into it instead of one value.
// The bench passes `shadows_axis` and `aa_axis`: --shadows and --aa take lists there (every mode under each).
// The bench passes `msaa_axis` too: --msaa 1,4.
void add_display_options(CLI::App* command, DisplayOptions& display, std::vector<std::string>* shadows_axis = nullptr,
                         std::vector<std::string>* aa_axis = nullptr, std::vector<int>* msaa_axis = nullptr);
// --ambient's value: one linear grey or R,G,B, each in [0, 1e6]. Throws lucerna::Error naming the option.
glm::vec3 parse_ambient(const std::string& text);
// Exposure and tone map: the options where given, else the scene's (scene files' keys; glTF files default to
// khronos-neutral, everything else to none and 0 EV). Throws lucerna::Error on bad values.
void apply_display(const DisplayOptions& display, const Scene& scene, RenderSettings& settings);
Tonemap parse_tonemap(const std::string& text);
// The options' environment (where given) made the scene's; a file that cannot be read falls back to the studio with
// a warning (printed, and kept in the scene's diagnostics).
void apply_environment(const DisplayOptions& display, Scene& scene);
// "environment", "transparent" or "R,G,B" (sRGB 0..1) into `settings` (background, clear_color); throws
// lucerna::Error on anything else.
void parse_background(const std::string& text, RenderSettings& settings);
float parse_exposure(const std::string& text);  // "-1.5" -> -1.5 EV; throws lucerna::Error on anything else
// The camera option's ("" = the scene's own, else auto-framed), framed for an image of `aspect` (width / height).
Camera choose_camera(const Scene& scene, const std::string& camera_option, float aspect);

// "1280x720" -> {1280, 720}; throws lucerna::Error on anything else.
std::pair<int, int> parse_size(const std::string& text);
// Option values shared by render, bench and view.
TangentMode parse_tangents(const std::string& text);
// The mode a --mode value names (render/render_modes.hpp; throws lucerna::Error listing every mode); `scene` takes
// the scene file's "light_culling" (scene-tiled, scene-clustered).
const RenderModeInfo& mode_for(const std::string& mode_option, const Scene& scene);
// --mode's help: every mode of the table with its one line.
std::string mode_help();
ViewMode parse_view(const std::string& text);
MtlColors parse_mtl_colors(const std::string& text);  // "linear" | "srgb"
inline constexpr const char* kViewNames =
    "final, albedo, normal, specular, depth, position, lightcount, gridlights (lights per tile/cluster; tiled and "
    "clustered modes), gridslices (cluster depth slices), basecolor, roughness, metallic, occlusion, irradiance (the "
    "environment's irradiance at the normal), reflection (its pre-filtered reflection), cascades (the shadow "
    "cascade of each pixel) or msaa-edges (with --msaa: the picture in grey, magenta where deferred shading ran per "
    "sample)";

}  // namespace lucerna
