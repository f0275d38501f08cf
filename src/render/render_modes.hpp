#pragma once
// Every render mode, in one table (render/render_modes.cpp): its name on the command line, in the bench, the viewer
// and the tests; the settings that select it; one line of help; and how far its picture may drift from single-pass
// forward (the bench's image check and the parity tests use that tolerance). Adding a mode is one row.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "render/render_settings.hpp"

namespace lucerna {

// How close a mode's image must be to single-pass forward. A pixel "differs" when any RGB channel is off by more
// than `channel`/255; the image matches when at most `fraction` of the pixels differ.
struct ModeTolerance {
    int channel = 0;
    double fraction = 0.0;
    std::string why;  // one line for the bench report
};

struct RenderModeInfo {
    std::string name;         // "tiled-deferred"
    std::string description;  // one line of help
    ModeOverride meshes;      // Scene: each mesh's own render_mode
    LightCulling culling;
    bool forward_multipass = false;
    ModeTolerance tolerance;
    int default_max_lights = 0;  // 0: no limit; above it the bench skips the mode (slow by construction)
    std::uint32_t colour = 0;    // 0xRRGGBB in bench plots
    bool uniform() const { return meshes != ModeOverride::Scene; }  // every mesh drawn one way (bench modes)
    // Offered by the viewer: every mode but the oracle, whose CPU-built lists would be rebuilt whenever the camera
    // moves (a measuring instrument for bench and render).
    bool interactive() const { return culling != LightCulling::Oracle; }
};

// Every mode, in the order they are listed and benchmarked. The first is single-pass forward, the reference.
std::span<const RenderModeInfo> render_modes();
const RenderModeInfo& forward_mode();
// nullptr when there is no such mode.
const RenderModeInfo* find_render_mode(std::string_view name);
// The mode's name, throwing lucerna::Error naming `option` and every mode when there is none.
const RenderModeInfo& render_mode(std::string_view name, std::string_view option = "--mode");
// render_mode, refusing the modes the viewer does not offer (RenderModeInfo::interactive), naming why.
const RenderModeInfo& viewer_mode(std::string_view name, std::string_view option = "--mode");
// The settings that select the mode (mesh modes, culling, multipass); everything else is left as it is.
void apply_mode(const RenderModeInfo& mode, RenderSettings& settings);
// The mode `settings` select, or nullptr when none does.
const RenderModeInfo* mode_of(const RenderSettings& settings);
// "forward, forward-multipass, deferred, ..." (uniform_only: the modes that draw every mesh one way).
std::string render_mode_names(bool uniform_only = false);
// The modes that draw every mesh one way (the bench's), in table order.
const std::vector<const RenderModeInfo*>& uniform_render_modes();
// Why `settings.view` cannot be shown in `settings`'s mode ("" when it can): the light-grid views need culled lights,
// the cluster-slice view clusters.
std::string view_unavailable(const RenderSettings& settings);
// "scene" with a scene file's "light_culling" ("", "tiled", "clustered") -> "scene", "scene-tiled", ...
const RenderModeInfo& scene_mode(std::string_view light_culling);

}  // namespace lucerna
