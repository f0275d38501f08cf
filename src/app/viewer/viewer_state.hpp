#pragma once
// What the viewer's interface controls, in one place: the command line (--mode, --view, --set key=value) sets the
// starting values, the panels change them while it runs, and the frame loop reads them.
#include <optional>
#include <string>

#include "app/scene_setup.hpp"
#include "render/render_settings.hpp"

namespace lucerna::viewer {

struct LightSettings {
    int extra = 0;  // seeded point lights added to the scene's own (the shared --lights option)
    unsigned seed = 1;
    float radius_scale = 1.0f;
    float intensity_scale = 1.0f;
    bool animate = false;       // off by default so a scripted run draws exactly what `lucerna render` draws
    float speed = 1.0f;         // radians per second of each light's little orbit
    bool show_markers = false;  // a dot per point light and a circle for its reach (drawn with the UI)
};

// Animated glTF files (docs/animation.md): which clip plays, where it is, and whether it moves.
struct AnimationSettings {
    int clip = -1;          // Scene::clips() index; -1: the rest pose
    float time = 0.0f;      // seconds into the clip
    bool playing = true;    // interactive runs play; scripted runs only with --set play=on (1/30 s per frame)
    float speed = 1.0f;     // x real time
    bool loop = true;       // wrap at the clip's end (else stop there)
    bool play_set = false;  // --set play=on|off was given
};

// The split view (render/split_view.hpp): picture A is drawn with the panel's settings, B with them and its own
// mode, MSAA and FXAA; side by side at the divider, or their difference x gain; the measured difference of the last
// frame.
struct SplitSettings {
    bool on = false;
    std::string mode_b = "deferred";  // a render mode's name (render/render_modes.hpp)
    int msaa_b = 1;
    bool fxaa_b = false;
    float divider = 0.5f;  // of the window's width: A left of it, B right
    bool difference = false;
    float gain = 8.0f;
    int max_difference = 0;        // bytes, the last frame's
    double mean_difference = 0.0;  // bytes, over every pixel's RGB
};

struct ViewerState {
    RenderSettings settings;
    bool vsync = true;
    bool sync_timing = false;  // glFinish around every pass, so the CPU time per pass includes its execution
    bool show_ui = true;
    LightSettings lights;
    AnimationSettings animation;
    std::optional<float> normal_factor;  // --set normal_factor=F: applied to every material of each loaded scene
    DisplayOptions display;              // --exposure / --tonemap; each loaded scene's own defaults where not given
    SplitSettings split;
};

// Picture B's settings: A's with the split view's mode, MSAA and FXAA.
RenderSettings split_settings(const ViewerState& state);

// Applies one "key=value" (the --set option). Throws lucerna::Error naming the key or value when it is not one of:
// normal_maps, specular_maps, diffuse_maps, animate, markers = on|off; mode = forward|deferred|scene;
// view = final|albedo|normal|specular|depth|position|lightcount; tangents = derivative|vertex|material;
// normal_factor = F; vsync, ui = on|off; light_radius, light_intensity = F (scales); timing = sync|async;
// play = on|off (animated files), animation_speed = F; split = on|off, split_mode = MODE, split_msaa = 1|2|4|8,
// split_fxaa, split_difference = on|off, split_divider = 0..1, split_gain = F.
void apply_setting(ViewerState& state, const std::string& key_value);

}  // namespace lucerna::viewer
