#include "render/render_modes.hpp"

#include "core/error.hpp"

namespace lucerna {

namespace {
using M = ModeOverride;
using C = LightCulling;
// As tests/gl/deferred_parity_test.cpp: 8-bit sRGB albedo/specular, octahedral normals, position from depth and a
// float light target each move a channel by about one step.
const ModeTolerance kGBuffer{2, 0.001, "8-bit G-buffer, float32 light sum: <= 2/255 on all but 0.1% of pixels"};
const ModeTolerance kReordered{2, 0.001,
                               "the same lights in another order (float sums): <= 2/255 on all but 0.1% of pixels"};
const ModeTolerance kMixed{2, 0.001, "deferred meshes as deferred: <= 2/255 on all but 0.1% of pixels"};

const std::vector<RenderModeInfo> kModes{
    RenderModeInfo{"forward",
                   "every point light in one forward shader (the reference)",
                   M::AllForward,
                   C::None,
                   false,
                   {0, 0.0, "the reference"},
                   0,
                   0x1f77b4},
    // Each additive pass rounds into the 8-bit sRGB target, so a pixel drifts by up to half a step per light that
    // reaches it (the parity test allows 3/255 for the demo's 6 lights). Many lights per pixel drift further; such
    // bench rows are flagged rather than the tolerance stretched.
    RenderModeInfo{"forward-multipass",
                   "one additive forward pass per point light (the classic forward renderer)",
                   M::AllForward,
                   C::None,
                   true,
                   {3, 0.001, "each pass rounds into the 8-bit target: <= 3/255 on all but 0.1% of pixels"},
                   1024,
                   0xff7f0e},
    RenderModeInfo{"deferred", "G-buffer, instanced light volumes, compose", M::AllDeferred, C::None, false, kGBuffer,
                   0, 0x2ca02c},
    // Culled modes (docs/light-culling.md): the same shading over each pixel's tile or cluster list.
    RenderModeInfo{"tiled-forward", "Forward+: depth pre-pass, per-tile light lists (compute), forward shading",
                   M::AllForward, C::Tiled, false, kReordered, 0, 0x9467bd},
    RenderModeInfo{"clustered-forward", "per-cluster light lists (compute, no pre-pass), forward shading",
                   M::AllForward, C::Clustered, false, kReordered, 0, 0x8c564b},
    RenderModeInfo{"tiled-deferred", "G-buffer, per-tile light lists from its depth, one full-screen shading pass",
                   M::AllDeferred, C::Tiled, false, kGBuffer, 0, 0xe377c2},
    RenderModeInfo{"clustered-deferred", "G-buffer, per-cluster light lists, one full-screen shading pass",
                   M::AllDeferred, C::Clustered, false, kGBuffer, 0, 0x17becf},
    // Perfect culling, for measuring the others against: each pixel shades exactly the lights that reach it.
    RenderModeInfo{"oracle",
                   "exact per-pixel light lists built on the CPU from a depth pre-pass (the bench's bound for culling)",
                   M::AllForward, C::Oracle, false, kReordered, 0, 0x000000},
    // Each mesh's own render_mode (scene files; transparent materials are always forward).
    RenderModeInfo{"scene", "each mesh's own render_mode, every point light per pixel", M::Scene, C::None, false,
                   kMixed, 0, 0x7f7f7f},
    RenderModeInfo{"scene-tiled", "each mesh's own render_mode, tiled light lists", M::Scene, C::Tiled, false, kMixed,
                   0, 0xbcbd22},
    RenderModeInfo{"scene-clustered", "each mesh's own render_mode, clustered light lists", M::Scene, C::Clustered,
                   false, kMixed, 0, 0xaec7e8},
};
}  // namespace

std::span<const RenderModeInfo> render_modes() {
    return kModes;
}

const RenderModeInfo& forward_mode() {
    return kModes.front();
}

const RenderModeInfo* find_render_mode(std::string_view name) {
    for (const RenderModeInfo& mode : kModes)
        if (mode.name == name) return &mode;
    return nullptr;
}

const RenderModeInfo& render_mode(std::string_view name, std::string_view option) {
    if (const RenderModeInfo* mode = find_render_mode(name)) return *mode;
    throw Error(std::string(option) + " '" + std::string(name) + "': expected one of " + render_mode_names());
}

const RenderModeInfo& viewer_mode(std::string_view name, std::string_view option) {
    const RenderModeInfo& mode = render_mode(name, option);
    if (!mode.interactive())
        throw Error(std::string(option) + " '" + mode.name +
                    "': a measuring mode of `lucerna bench` and `lucerna render` (its lists are built on the CPU "
                    "whenever the camera moves), not offered by the viewer");
    return mode;
}

void apply_mode(const RenderModeInfo& mode, RenderSettings& settings) {
    settings.mode = mode.meshes;
    settings.culling = mode.culling;
    settings.forward_multipass = mode.forward_multipass;
}

const RenderModeInfo* mode_of(const RenderSettings& settings) {
    for (const RenderModeInfo& mode : kModes)
        if (mode.meshes == settings.mode && mode.culling == settings.culling &&
            mode.forward_multipass == settings.forward_multipass)
            return &mode;
    return nullptr;
}

const std::vector<const RenderModeInfo*>& uniform_render_modes() {
    static const std::vector<const RenderModeInfo*> modes = [] {
        std::vector<const RenderModeInfo*> uniform;
        for (const RenderModeInfo& mode : kModes)
            if (mode.uniform()) uniform.push_back(&mode);
        return uniform;
    }();
    return modes;
}

std::string render_mode_names(bool uniform_only) {
    std::string names;
    for (const RenderModeInfo& mode : kModes)
        if (!uniform_only || mode.uniform()) names += (names.empty() ? "" : ", ") + mode.name;
    return names;
}

std::string view_unavailable(const RenderSettings& settings) {
    if (settings.view == ViewMode::GridLights && settings.culling == LightCulling::None)
        return "the gridlights view shows light-list lengths: it needs a culled mode (tiled-forward, "
               "clustered-forward, "
               "tiled-deferred, clustered-deferred, scene-tiled or scene-clustered)";
    if (settings.view == ViewMode::GridSlices && settings.culling != LightCulling::Clustered)
        return "the gridslices view shows cluster depth slices: it needs a clustered mode (clustered-forward, "
               "clustered-deferred or scene-clustered)";
    return "";
}

const RenderModeInfo& scene_mode(std::string_view light_culling) {
    for (const RenderModeInfo& mode : kModes)
        if (mode.meshes == ModeOverride::Scene &&
            mode.culling == (light_culling == "tiled"       ? LightCulling::Tiled
                             : light_culling == "clustered" ? LightCulling::Clustered
                                                            : LightCulling::None))
            return mode;
    return kModes.front();  // unreachable: the table has every scene culling
}

}  // namespace lucerna
