#include "app/scene_setup.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "app/cli_checks.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/srgb.hpp"
#include "render/render_modes.hpp"
#include "render/shadow_atlas.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/scene_environment.hpp"
#include "scene/scene_loader.hpp"

namespace lucerna {

Scene load_scene_or_demo(const SceneOptions& options, AssetCache& assets) {
    register_builtin_textures(assets.images);
    assets.obj_options = options.obj;
    Scene scene = options.scene.empty() || options.scene == "demo" ? make_demo_scene(assets)
                  : options.scene == "hall"                        ? make_hall(assets, assets_dir())
                                                                   : load_scene(options.scene, assets);
    add_random_point_lights(scene, options.lights, options.seed);
    if (!scene.rigs.empty()) scene.animate(options.time, choose_clip(scene, options.animation));
    return scene;
}

int choose_clip(const Scene& scene, const std::string& animation) {
    const std::vector<AnimationClip> clips = scene.clips();
    if (animation == "none" || (animation.empty() && clips.empty())) return -1;
    if (animation.empty()) return 0;
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name == animation || std::to_string(i) == animation) return int(i);
    std::string list;
    for (std::size_t i = 0; i < clips.size(); ++i)
        list += (i ? ", " : "") + std::to_string(i) + " \"" + clips[i].name + "\"";
    throw Error("--animation", 0,
                "no animation \"" + animation + "\" in the scene (" +
                    (clips.empty() ? std::string("it has none") : "it has " + list) + "; or none)");
}

void add_display_options(CLI::App* command, DisplayOptions& display, std::vector<std::string>* shadows_axis,
                         std::vector<std::string>* aa_axis, std::vector<int>* msaa_axis) {
    command->add_option("--exposure", display.exposure, "exposure in EV (colours x 2^EV); default: the scene's, 0")
        ->check(checked_by("--exposure", [](const std::string& v) { parse_exposure(v); }));
    command
        ->add_option("--tonemap", display.tonemap,
                     "none, aces or khronos-neutral; default: the scene's (glTF files khronos-neutral, else none)")
        ->check(checked_by("--tonemap", [](const std::string& v) { parse_tonemap(v); }));
    command
        ->add_option("--anisotropy", display.anisotropy,
                     "anisotropic filtering of mipmapped maps, 1 (off) to 16; maps with NEAREST filters never get it")
        ->check(CLI::Range(1.0f, 16.0f))
        ->capture_default_str();
    command->add_option("--environment", display.environment,
                        "image-based lighting: studio, sky, uniform (radiance 1, the furnace), none, or an "
                        "equirectangular .hdr file; default: the scene's (glTF files studio, else none)");
    command->add_option("--environment-intensity", display.environment_intensity, "scales the environment (default 1)")
        ->check(CLI::Range(0.0f, 1e6f));
    command->add_option("--environment-rotation", display.environment_rotation,
                        "turns the environment about +Y, degrees (counter-clockwise seen from above)");
    command
        ->add_option("--ambient", display.ambient,
                     "the flat ambient term where there is no environment: a linear grey or R,G,B (0 for none, as "
                     "the outside references draw a file's own lights); default: the scene's")
        ->check(checked_by("--ambient", [](const std::string& v) { parse_ambient(v); }));
    command
        ->add_option("--background", display.background,
                     "environment, transparent (RGBA PNG, straight alpha) or R,G,B in sRGB 0..1; default: the "
                     "scene's, else mid grey")
        ->check(checked_by("--background", [](const std::string& v) {
            RenderSettings s;
            parse_background(v, s);
        }));
    command
        ->add_option("--background-blur", display.background_blur,
                     "with --background environment: 0 (sharp) to 1 (the roughest pre-filtered mip)")
        ->check(CLI::Range(0.0f, 1.0f));
    if (shadows_axis)
        command
            ->add_option("--shadows", *shadows_axis,
                         "on, off or both (on,off): cascaded shadows of the first directional light and shadows of the "
                         "--shadow-lights most important point and spot lights; with both, every mode runs with and "
                         "without, interleaved")
            ->delimiter(',')
            ->check(CLI::IsMember({"on", "off"}))
            ->capture_default_str();
    else
        command
            ->add_option("--shadows", display.shadows.enabled,
                         "on or off: cascaded shadows of the first directional light and shadows of the "
                         "--shadow-lights most important point and spot lights")
            ->capture_default_str();
    command->add_option("--shadow-resolution", display.shadows.resolution, "texels per side of each shadow cascade")
        ->check(CLI::Range(16, 8192))
        ->capture_default_str();
    command->add_option("--shadow-cascades", display.shadows.cascades, "cascades of the directional shadow map")
        ->check(CLI::Range(1, MAX_SHADOW_CASCADES))
        ->capture_default_str();
    command
        ->add_option("--shadow-lights", display.shadows.local_lights,
                     "point and spot lights with shadows, the most important this many (0: none)")
        ->check(CLI::Range(0, MAX_SHADOW_LIGHTS))
        ->capture_default_str();
    command
        ->add_option("--shadow-light-resolution", display.shadows.local_resolution,
                     "texels per side of the most important light's shadow faces (the others smaller)")
        ->check(CLI::Range(kMinShadowTile, 8192))
        ->capture_default_str();
    command
        ->add_option("--shadow-filter", display.shadows.filter,
                     "percentage-closer filter: 1, 3 or 5 hardware-compared bilinear taps per side")
        ->check(CLI::IsMember({1, 3, 5}))
        ->capture_default_str();
    if (aa_axis)
        command
            ->add_option("--aa", *aa_axis,
                         "none, fxaa or both (none,fxaa): post-process anti-aliasing; with both, every mode runs with "
                         "and without, interleaved")
            ->delimiter(',')
            ->check(CLI::IsMember({"none", "fxaa"}))
            ->capture_default_str();
    else
        command
            ->add_option("--aa", display.aa,
                         "post-process anti-aliasing of the final picture, the same in every mode: none or fxaa")
            ->transform(CLI::CheckedTransformer(
                std::map<std::string, AntiAliasing>{{"none", AntiAliasing::None}, {"fxaa", AntiAliasing::Fxaa}},
                CLI::ignore_case))
            ->capture_default_str();
    const char* msaa_help =
        "multisample anti-aliasing, samples per pixel: 1 (off), 2, 4 or 8 (as the driver offers), in every mode: "
        "forward shades once per pixel and triangle, deferred per sample where a pixel's samples differ";
    if (msaa_axis)
        command
            ->add_option("--msaa", *msaa_axis,
                         std::string(msaa_help) + "; a list (1,4) runs every mode at each, interleaved")
            ->delimiter(',')
            ->check(CLI::IsMember({1, 2, 4, 8}))
            ->capture_default_str();
    else
        command->add_option("--msaa", display.msaa, std::string(msaa_help) + " (default: the scene file's, else 1)")
            ->check(CLI::IsMember({1, 2, 4, 8}));
    command
        ->add_option("--energy-compensation", display.energy_compensation,
                     "on or off: the environment's multiple-scattering compensation of rough specular (Filament's; "
                     "the Khronos Sample Viewer has none)")
        ->capture_default_str();
}

void apply_environment(const DisplayOptions& display, Scene& scene) {
    if (!display.environment.empty()) {
        Diagnostics diagnostics;
        set_environment(scene, make_environment(display.environment, diagnostics));
        scene.diagnostics.append(diagnostics);
    }
    if (display.environment_intensity) scene.environment.intensity = *display.environment_intensity;
    if (display.environment_rotation) scene.environment.rotation_degrees = *display.environment_rotation;
    if (!display.ambient.empty()) scene.ambient = parse_ambient(display.ambient);
}

glm::vec3 parse_ambient(const std::string& text) {
    float c[3] = {0, 0, 0};
    char extra = 0;
    const int n = std::sscanf(text.c_str(), "%f,%f,%f%c", &c[0], &c[1], &c[2], &extra);
    if (n == 1) c[1] = c[2] = c[0];
    const bool ok = (n == 1 && text.find(',') == std::string::npos) || n == 3;
    for (float v : c)
        if (!ok || !std::isfinite(v) || v < 0.0f || v > 1e6f)
            throw Error("--ambient '" + text + "': expected a linear grey or R,G,B, each 0 or more (e.g. 0 or 0.03)");
    return {c[0], c[1], c[2]};
}

void parse_background(const std::string& text, RenderSettings& settings) {
    if (text == "environment" || text == "transparent") {
        settings.background = text == "environment" ? Background::Environment : Background::Transparent;
        return;
    }
    float c[3] = {0, 0, 0};
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &c[0], &c[1], &c[2], &extra) != 3 || c[0] < 0 || c[0] > 1 || c[1] < 0 ||
        c[1] > 1 || c[2] < 0 || c[2] > 1 || !std::isfinite(c[0] + c[1] + c[2]))
        throw Error("--background '" + text +
                    "': expected environment, transparent or R,G,B in sRGB 0..1 (e.g. 0.5,0.5,0.5)");
    settings.background = Background::Color;
    for (int i = 0; i < 3; ++i) settings.clear_color[i] = srgb_to_linear(c[i]);
}

float parse_exposure(const std::string& text) {
    try {
        std::size_t used = 0;
        const float ev = std::stof(text, &used);
        if (used != text.size() || !std::isfinite(ev)) throw std::invalid_argument("");
        return ev;
    } catch (const std::exception&) {
        throw Error("--exposure '" + text + "': expected a number of EV, e.g. -1 or 0.5");
    }
}

Tonemap parse_tonemap(const std::string& text) {
    if (text == "none") return Tonemap::None;
    if (text == "aces") return Tonemap::Aces;
    if (text == "khronos-neutral") return Tonemap::KhronosNeutral;
    throw Error("--tonemap '" + text + "': expected none, aces or khronos-neutral");
}

void apply_display(const DisplayOptions& display, const Scene& scene, RenderSettings& settings) {
    settings.tonemap = parse_tonemap(!display.tonemap.empty() ? display.tonemap
                                     : !scene.tonemap.empty() ? scene.tonemap
                                                              : std::string("none"));
    settings.exposure = scene.exposure;
    if (!display.exposure.empty()) settings.exposure = parse_exposure(display.exposure);
    settings.anisotropy = display.anisotropy;
    settings.background = Background::Color;
    settings.clear_color = glm::vec3(srgb_to_linear(kDefaultBackgroundSrgb));
    const std::string& background = !display.background.empty() ? display.background : scene.background;
    if (!background.empty()) parse_background(background, settings);
    if (settings.background == Background::Environment && !scene.environment.on())
        settings.background = Background::Color;  // nothing to show: the grey (or the colour given before)
    settings.background_blur = display.background_blur ? *display.background_blur : scene.background_blur;
    settings.energy_compensation = display.energy_compensation;
    settings.shadows = display.shadows;
    settings.aa = display.aa;
    settings.msaa = display.msaa > 0 ? display.msaa : scene.msaa > 0 ? scene.msaa : 1;
}

Camera choose_camera(const Scene& scene, const std::string& camera_option, float aspect) {
    if (camera_option.empty()) return scene.has_camera ? scene.camera : frame_bounds(scene.bounds(), 45.0f, aspect);
    return parse_camera(camera_option, scene.bounds(), aspect);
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
    if (text == "vertex" || text == "mikktspace") return TangentMode::Vertex;
    throw Error("--tangents '" + text + "': expected derivative, vertex or mikktspace");
}

const RenderModeInfo& mode_for(const std::string& mode_option, const Scene& scene) {
    const RenderModeInfo& mode = render_mode(mode_option);
    if (mode.name != "scene" || scene.light_culling.empty()) return mode;
    return scene_mode(scene.light_culling);
}

std::string mode_help() {
    std::string help = "render mode (default: scene):";
    for (const RenderModeInfo& mode : render_modes()) help += "\n  " + mode.name + ": " + mode.description;
    return help;
}

ViewMode parse_view(const std::string& text) {
    static const std::pair<const char*, ViewMode> names[] = {
        {"final", ViewMode::Final},           {"albedo", ViewMode::Albedo},
        {"normal", ViewMode::Normal},         {"specular", ViewMode::Specular},
        {"depth", ViewMode::Depth},           {"position", ViewMode::Position},
        {"lightcount", ViewMode::LightCount}, {"gridlights", ViewMode::GridLights},
        {"gridslices", ViewMode::GridSlices}, {"basecolor", ViewMode::BaseColor},
        {"roughness", ViewMode::Roughness},   {"metallic", ViewMode::Metallic},
        {"occlusion", ViewMode::Occlusion},   {"irradiance", ViewMode::Irradiance},
        {"reflection", ViewMode::Reflection}, {"cascades", ViewMode::Cascades},
        {"msaa-edges", ViewMode::MsaaEdges}};
    for (auto [name, mode] : names)
        if (text == name) return mode;
    throw Error("--view '" + text + "': expected " + std::string(kViewNames));
}

MtlColors parse_mtl_colors(const std::string& text) {
    if (text == "linear") return MtlColors::Linear;
    if (text == "srgb") return MtlColors::Srgb;
    throw Error("--mtl-colors '" + text + "': expected linear or srgb");
}

}  // namespace lucerna
