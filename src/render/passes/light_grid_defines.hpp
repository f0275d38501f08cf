#pragma once
// The shader variant a shading pass uses for the frame's light culling: LIGHT_GRID loops over the pixel's
// light-grid cell (shaders/common/light_grid_shading.glsl) instead of every light.
#include <string>
#include <vector>

#include "render/render_settings.hpp"

namespace lucerna {

// `depth_range_safe`: whether the pass's surfaces lie inside the tile depth ranges of tiled culling (opaque ones
// do; transparent ones may be in front of them, so they loop over every light in tiled modes).
inline std::vector<std::string> light_grid_defines(const RenderSettings& settings, bool depth_range_safe = true) {
    if (settings.culling == LightCulling::None) return {};
    if (settings.culling == LightCulling::Tiled && !depth_range_safe) return {};
    return {"LIGHT_GRID"};
}

}  // namespace lucerna
