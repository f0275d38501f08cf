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
};

struct FrameStats {
    int draw_calls = 0;
    int material_changes = 0;
    int program_changes = 0;
    std::size_t triangles = 0;
    void reset() { *this = FrameStats{}; }
};

}  // namespace lucerna
