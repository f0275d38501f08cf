#include "app/bench/bench_modes.hpp"

namespace lucerna::bench {

const std::vector<ModeSpec>& all_modes() {
    static const std::vector<ModeSpec> modes{
        {"forward",
         "all point lights in one forward shader (ModeOverride::AllForward)",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllForward;
             s.forward_multipass = false;
         },
         {0, 0.0, "the reference"},
         0,
         0x1f77b4},
        {"forward-multipass",
         "one additive forward pass per point light (forward_multipass with AllForward)",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllForward;
             s.forward_multipass = true;
         },
         // Each additive pass rounds into the 8-bit sRGB target, so a pixel drifts by up to half a step per light
         // that reaches it (the parity test allows 3/255 for the demo's 6 lights). Many lights per pixel drift further;
         // such rows are flagged rather than the tolerance stretched.
         {3, 0.001, "each pass rounds into the 8-bit target: <= 3/255 on all but 0.1% of pixels"},
         1024,
         0xff7f0e},
        {"deferred",
         "G-buffer, instanced light volumes, compose (ModeOverride::AllDeferred)",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllDeferred;
             s.forward_multipass = false;
         },
         // As tests/gl/deferred_parity_test.cpp: 8-bit sRGB albedo/specular, octahedral normals, position from
         // depth and a half-float light target each move a channel by about one step.
         {2, 0.001, "8-bit G-buffer, float32 light sum: <= 2/255 on all but 0.1% of pixels"},
         0,
         0x2ca02c},
        // Culled modes (docs/light-culling.md): the same shading over each pixel's tile or cluster list.
        {"tiled-forward",
         "Forward+: depth pre-pass, per-tile light lists (compute), forward shading over the tile's lights",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllForward;
             s.forward_multipass = false;
             s.culling = LightCulling::Tiled;
         },
         {2, 0.001, "the same lights in another order (float sums): <= 2/255 on all but 0.1% of pixels"},
         0,
         0x9467bd},
        {"clustered-forward",
         "per-cluster light lists (compute, no pre-pass), forward shading over the cluster's lights",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllForward;
             s.forward_multipass = false;
             s.culling = LightCulling::Clustered;
         },
         {2, 0.001, "the same lights in another order (float sums): <= 2/255 on all but 0.1% of pixels"},
         0,
         0x8c564b},
        {"tiled-deferred",
         "G-buffer, per-tile light lists from its depth, one full-screen pass over the tile's lights",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllDeferred;
             s.forward_multipass = false;
             s.culling = LightCulling::Tiled;
         },
         {2, 0.001, "8-bit G-buffer as deferred: <= 2/255 on all but 0.1% of pixels"},
         0,
         0xe377c2},
        {"clustered-deferred",
         "G-buffer, per-cluster light lists, one full-screen pass over the cluster's lights",
         [](RenderSettings& s) {
             s.mode = ModeOverride::AllDeferred;
             s.forward_multipass = false;
             s.culling = LightCulling::Clustered;
         },
         {2, 0.001, "8-bit G-buffer as deferred: <= 2/255 on all but 0.1% of pixels"},
         0,
         0x17becf},
    };
    return modes;
}

const ModeSpec& reference_mode() {
    return all_modes().front();
}

const ModeSpec* find_mode(std::string_view name) {
    for (const ModeSpec& mode : all_modes())
        if (mode.name == name) return &mode;
    return nullptr;
}

std::string mode_names() {
    std::string names;
    for (const ModeSpec& mode : all_modes()) names += (names.empty() ? "" : ", ") + mode.name;
    return names;
}

}  // namespace lucerna::bench
