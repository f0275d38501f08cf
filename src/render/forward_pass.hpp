#pragma once
// Forward shading of a draw list into the bound target: all lights in one shader, one draw per material set.
#include <vector>

#include "render/draw_list.hpp"
#include "render/render_settings.hpp"
#include "render/shader_library.hpp"

namespace lucerna {

class ForwardPass {
public:
    // Draws `items` in order; sets a material's uniforms only when it differs from the previous draw's.
    void execute(ShaderLibrary& shaders, const std::vector<DrawItem>& items, const RenderSettings& settings,
                 FrameStats& stats);
    // One pass for ambient + directional lights, then one additive pass per point light (depth test EQUAL).
    void execute_multipass(ShaderLibrary& shaders, const std::vector<DrawItem>& items, int point_lights,
                           const RenderSettings& settings, FrameStats& stats);
};

// Shared by every pass that draws meshes: per-object uniforms, the material when it changed, one glDrawElements.
void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, const MaterialToggles& toggles,
                FrameStats& stats);

}  // namespace lucerna
