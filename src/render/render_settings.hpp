#pragma once
// How to render a frame (command line, viewer, benchmark) and what the frame cost in draws and state changes.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "render/gpu_layouts.hpp"
#include "scene/scene_material.hpp"

namespace lucerna {

// Global switches applied on top of each material's own.
struct MaterialToggles {
    bool diffuse_maps = true;
    bool normal_maps = true;
    bool specular_maps = true;
    bool override_tangents = false;
    TangentMode tangents = TangentMode::Derivative;
    bool operator==(const MaterialToggles&) const = default;
};

enum class ModeOverride { Scene, AllForward, AllDeferred };

// Point-light culling (docs/light-culling.md): every light per pixel, the lights of the pixel's screen tile (depth
// range from a depth pre-pass or the G-buffer), or those of its cluster (tile x depth slice; only occupied clusters,
// bounded by their pixels' depths, when the frame has the opaque depth and no transparent meshes: FrameFacts).
// Oracle: the exact lights of each pixel, built on the CPU from the pre-pass depth
// (render/passes/oracle_lists_pass.hpp): perfect culling, what the bench measures the others against; forward meshes
// only, single-sampled.
enum class LightCulling { None, Tiled, Clustered, Oracle };
enum class Tonemap : int { None = TONEMAP_NONE, Aces = TONEMAP_ACES, KhronosNeutral = TONEMAP_KHRONOS_NEUTRAL };

// What the pixels no geometry covers show: clear_color, the scene's environment (a colour where it has none), or
// nothing (alpha 0, for compositing: the PNG keeps straight alpha).
enum class Background { Color, Environment, Transparent };

// Anisotropic filtering (the most texels a lookup may take along a slanted footprint) of mipmapped, linearly
// filtered maps; 1 = off. Maps whose glTF sampler asks for NEAREST filtering never get it.
inline constexpr float kDefaultAnisotropy = 8.0f;

// Cascaded shadow maps for the first directional light that casts shadows, and an atlas for the most important point
// and spot lights (docs/shadows.md).
struct ShadowSettings {
    bool enabled = true;
    int cascades = 4;            // 1..MAX_SHADOW_CASCADES
    int resolution = 1024;       // texels per side of each cascade
    float split_lambda = 0.75f;  // practical split scheme: 0 uniform .. 1 logarithmic
    int filter = 3;              // PCF taps per side (1, 3 or 5), each a hardware-compared 2x2 bilinear lookup
    float normal_offset = 1.5f;  // texels along the normal (the receiver pushed out of the surface: no acne)
    float depth_bias = 1.0f;     // texels of depth
    float blend = 0.1f;          // share of each cascade over which it fades into the next
    float max_distance = 0.0f;   // shadows end here (view distance; 0: where the scene ends, at most the far plane)
    // Point and spot lights: the `local_lights` most important (shadow_atlas.hpp) get shadows (0: none), the first
    // one's faces `local_resolution` texels wide, in at most `atlas_layers` more layers of the shadow texture.
    int local_lights = 8;
    int local_resolution = 512;
    int atlas_layers = 4;
    // Keep the cascades and faces drawn earlier and draw again only those whose projection or casters changed (off:
    // every frame draws every cascade and visible face, as the bench times them: the cost of a moving camera).
    bool cache = true;
    bool operator==(const ShadowSettings&) const = default;
};

// A post-process anti-aliasing step over the final picture (docs/antialiasing.md): none, or FXAA (render/passes/
// fxaa_pass.hpp), the same for every mode. Debug views never get it.
enum class AntiAliasing { None, Fxaa };

struct RenderSettings {
    MaterialToggles toggles;
    ModeOverride mode = ModeOverride::Scene;
    ViewMode view = ViewMode::Final;
    glm::vec3 clear_color{0.0f};  // linear
    Background background = Background::Color;
    float background_blur = 0.0f;  // 0..1: the environment background at this roughness (0: the sharp map)
    // The scene's environment lights it (when it has one; docs/environment.md), with multiple-scattering energy
    // compensation of the GGX specular (off only to show what it buys: without it a white metal of roughness 1 keeps
    // 42% of a uniform environment).
    bool environment_lighting = true;
    bool energy_compensation = true;
    // Forward meshes with one additive pass per point light (the classic forward renderer) instead of all lights in
    // one shader. For benchmarks: it gives the same image, slower.
    bool forward_multipass = false;
    LightCulling culling = LightCulling::None;
    // Forward meshes write depth first, then shade with depth test LEQUAL: each pixel is shaded once (tiled culling
    // always has it, for the tile depth ranges).
    bool depth_prepass = false;
    // Tests: at most this many light-list entries (0: no limit but light_grid::kMaxIndexCapacity), so that the
    // overflow fallback is exercised.
    std::uint32_t light_list_limit = 0;
    // Exposure (EV: colours x 2^EV) and tone mapping, the last pass. With both at their defaults the passes draw
    // straight into the sRGB target (no HDR target); debug views ignore them.
    float exposure = 0.0f;
    Tonemap tonemap = Tonemap::None;
    float anisotropy = kDefaultAnisotropy;  // 1..16 (clamped to the driver's maximum)
    ShadowSettings shadows;
    AntiAliasing aa = AntiAliasing::None;
    // Multisample anti-aliasing (docs/antialiasing.md): samples per pixel, 1 (off), 2, 4 or 8, every mode and view.
    // Forward shades once per pixel and triangle; deferred once per pixel where its samples agree and per sample at
    // the edges between surfaces. A resolve step tone maps each sample and averages.
    int msaa = 1;
    bool multisampled() const { return msaa > 1; }
    // Views whose pixels are shaded as the final picture (the msaa-edges view tints them).
    bool final_shading() const { return view == ViewMode::Final || view == ViewMode::MsaaEdges; }
    bool fxaa() const { return view == ViewMode::Final && aa == AntiAliasing::Fxaa; }
    bool hdr() const { return view == ViewMode::Final && (tonemap != Tonemap::None || exposure != 0.0f); }
};

struct FrameStats {
    int draw_calls = 0;
    int material_changes = 0;
    int program_changes = 0;
    std::size_t triangles = 0;
    // Light culling: list entries written and their capacity, cells whose list did not fit (they loop over every
    // light: correct, slower), the longest list, and whether this frame's lists were grown from an earlier frame's
    // overflow (grown lists take effect a frame later; meanwhile overflowed cells loop over every light, so the picture
    // is right either way).
    std::size_t light_list_entries = 0;
    std::size_t light_list_capacity = 0;
    std::size_t light_list_overflowed_cells = 0;
    std::size_t light_list_max = 0;
    int light_list_grown = 0;
    std::size_t deformed_vertices = 0;  // written by the deform step (skins, morph targets)
    int shadowed_lights = 0;            // lights with shadows this frame (the sun and the local ones)
    int shadowed_local_lights = 0;      // point and spot lights among them
    int shadow_faces = 0;               // their faces in the atlas
    int shadow_faces_drawn = 0;         // faces drawn this frame (the rest kept from earlier frames or out of view)
    int shadow_faces_hidden = 0;        // faces nothing in view can read (not drawn)
    int shadow_cascades = 0;
    std::size_t shadow_map_bytes = 0;  // the shadow texture's memory (depth 32F: every cascade and atlas layer)
    // Opaque draws into the cascades and faces, summed over them, and those left out because they cannot reach one.
    int shadow_casters_drawn = 0, shadow_casters_culled = 0;
    int shadow_cascades_drawn = 0;  // cascades drawn this frame (the rest kept from earlier frames)
    bool light_culled = false;      // the frame ran the light-cull pass (the light_list_* figures are read when asked)
    // Deferred MSAA: pixels whose samples differ (shaded per sample), counted when asked (msaa_edges_counted).
    std::size_t msaa_edge_pixels = 0;
    bool msaa_edges_counted = false;  // the frame classified its deferred pixels (msaa_edge_pixels is read when asked)
    void reset() { *this = FrameStats{}; }
};

}  // namespace lucerna
