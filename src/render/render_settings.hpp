#pragma once
// How to render a frame (command line, viewer, benchmark) and what the frame cost in draws and state changes.
#include <cstddef>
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

enum class Tonemap : int { None = TONEMAP_NONE, Aces = TONEMAP_ACES, KhronosNeutral = TONEMAP_KHRONOS_NEUTRAL };

struct RenderSettings {
    MaterialToggles toggles;
    ModeOverride mode = ModeOverride::Scene;
    ViewMode view = ViewMode::Final;
    glm::vec3 clear_color{0.0f};  // linear
    // Forward meshes with one additive pass per point light (the classic forward renderer) instead of all lights in
    // one shader. For benchmarks: it gives the same image, slower.
    bool forward_multipass = false;
    // Exposure (EV: colours x 2^EV) and tone mapping, the last pass. With both at their defaults the passes draw
    // straight into the sRGB target (no HDR target); debug views ignore them.
    float exposure = 0.0f;
    Tonemap tonemap = Tonemap::None;
    bool hdr() const { return view == ViewMode::Final && (tonemap != Tonemap::None || exposure != 0.0f); }
};

struct FrameStats {
    int draw_calls = 0;
    int material_changes = 0;
    int program_changes = 0;
    std::size_t triangles = 0;
    void reset() { *this = FrameStats{}; }
};

}  // namespace lucerna
