#pragma once
#include <glm/glm.hpp>

#include "render/draw_list.hpp"
#include "render/gpu_layouts.hpp"
#include "render/gpu_material.hpp"

namespace lucerna {

struct RenderSettings {
    MaterialToggles toggles;
    ModeOverride mode = ModeOverride::Scene;
    ViewMode view = ViewMode::Final;
    glm::vec3 clear_color{0.0f};  // linear
    // Forward meshes with one additive pass per point light (the classic forward renderer) instead of all lights in
    // one shader. For benchmarks: it gives the same image, slower.
    bool forward_multipass = false;
};

struct FrameStats {
    int draw_calls = 0;
    int material_changes = 0;
    int program_changes = 0;
    std::size_t triangles = 0;
    void reset() { *this = FrameStats{}; }
};

}  // namespace lucerna
