#include "app/viewer/viewer_state.hpp"

#include <cstdlib>

#include "app/scene_setup.hpp"
#include "core/error.hpp"

namespace lucerna::viewer {

namespace {

bool parse_on_off(const std::string& key, const std::string& value) {
    if (value == "on" || value == "true" || value == "1") return true;
    if (value == "off" || value == "false" || value == "0") return false;
    throw Error("--set " + key + "=" + value + ": expected on or off");
}

float parse_float(const std::string& key, const std::string& value, float lo, float hi) {
    char* end = nullptr;
    const float f = std::strtof(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(f >= lo && f <= hi))
        throw Error("--set " + key + "=" + value + ": expected a number from " + std::to_string(lo) + " to " +
                    std::to_string(hi));
    return f;
}

}  // namespace

void apply_setting(ViewerState& state, const std::string& key_value) {
    const auto eq = key_value.find('=');
    if (eq == std::string::npos || eq == 0) throw Error("--set '" + key_value + "': expected key=value");
    const std::string key = key_value.substr(0, eq);
    const std::string value = key_value.substr(eq + 1);
    MaterialToggles& toggles = state.settings.toggles;

    if (key == "normal_maps")
        toggles.normal_maps = parse_on_off(key, value);
    else if (key == "specular_maps")
        toggles.specular_maps = parse_on_off(key, value);
    else if (key == "diffuse_maps")
        toggles.diffuse_maps = parse_on_off(key, value);
    else if (key == "mode") {
        apply_mode(viewer_mode(value, "mode"), state.settings);
    } else if (key == "view")
        state.settings.view = parse_view(value);
    else if (key == "tangents") {
        toggles.override_tangents = value != "material";
        if (toggles.override_tangents) toggles.tangents = parse_tangents(value);
    } else if (key == "normal_factor")
        state.normal_factor = parse_float(key, value, 0.0f, 100.0f);
    else if (key == "vsync")
        state.vsync = parse_on_off(key, value);
    else if (key == "timing") {
        if (value != "sync" && value != "async") throw Error("--set " + key + "=" + value + ": expected sync or async");
        state.sync_timing = value == "sync";
    } else if (key == "ui")
        state.show_ui = parse_on_off(key, value);
    else if (key == "animate")
        state.lights.animate = parse_on_off(key, value);
    else if (key == "play") {
        state.animation.playing = parse_on_off(key, value);
        state.animation.play_set = true;
    } else if (key == "animation_speed")
        state.animation.speed = parse_float(key, value, -10.0f, 10.0f);
    else if (key == "markers")
        state.lights.show_markers = parse_on_off(key, value);
    else if (key == "light_radius")
        state.lights.radius_scale = parse_float(key, value, 0.0f, 100.0f);
    else if (key == "light_intensity")
        state.lights.intensity_scale = parse_float(key, value, 0.0f, 100.0f);
    else if (key == "tonemap") {
        parse_tonemap(value);  // throws on a bad name
        state.display.tonemap = value;
        state.settings.tonemap = parse_tonemap(value);
    } else if (key == "exposure") {
        state.settings.exposure = parse_float(key, value, -20.0f, 20.0f);
        state.display.exposure = value;
    } else if (key == "split")
        state.split.on = parse_on_off(key, value);
    else if (key == "split_mode") {
        viewer_mode(value, "split_mode");  // throws naming every mode
        state.split.mode_b = value;
    } else if (key == "split_msaa") {
        const float n = parse_float(key, value, 1.0f, 8.0f);
        if (n != 1.0f && n != 2.0f && n != 4.0f && n != 8.0f)
            throw Error("--set " + key + "=" + value + ": expected 1, 2, 4 or 8");
        state.split.msaa_b = int(n);
    } else if (key == "split_fxaa")
        state.split.fxaa_b = parse_on_off(key, value);
    else if (key == "split_difference")
        state.split.difference = parse_on_off(key, value);
    else if (key == "split_divider")
        state.split.divider = parse_float(key, value, 0.0f, 1.0f);
    else if (key == "split_gain")
        state.split.gain = parse_float(key, value, 1.0f, 255.0f);
    else
        throw Error("--set '" + key_value +
                    "': unknown key (normal_maps, specular_maps, diffuse_maps, mode, view, tangents, normal_factor, "
                    "vsync, timing, ui, animate, play, animation_speed, markers, light_radius, light_intensity, "
                    "tonemap, exposure, split, split_mode, split_msaa, split_fxaa, split_difference, split_divider, "
                    "split_gain)");
}

RenderSettings split_settings(const ViewerState& state) {
    RenderSettings b = state.settings;
    apply_mode(render_mode(state.split.mode_b, "split_mode"), b);
    b.msaa = state.split.msaa_b;
    b.aa = state.split.fxaa_b ? AntiAliasing::Fxaa : AntiAliasing::None;
    return b;
}

}  // namespace lucerna::viewer
