#pragma once
// The shader variant a shading pass uses for the frame's light culling: LIGHT_GRID loops over the pixel's
// light-grid cell (shaders/common/light_grid_shading.glsl) instead of every light.
#include <string>
#include <vector>

#include "render/frame_context.hpp"

namespace lucerna {

// Whether the frame's shading reads the light grid: a culled mode with point lights (a frame without any runs no
// culling and shades like plain forward/deferred), or a light-grid debug view (which shows empty lists then).
inline bool uses_light_grid(const FrameContext& frame) {
    if (frame.settings.culling == LightCulling::None) return false;
    return frame.point_lights > 0 || frame.settings.view == ViewMode::GridLights ||
           frame.settings.view == ViewMode::GridSlices;
}

// `depth_range_safe`: whether the pass's surfaces lie inside the tile depth ranges of tiled culling (opaque ones
// do; transparent ones may be in front of them, so they loop over every light in tiled modes).
inline std::vector<std::string> light_grid_defines(const FrameContext& frame, bool depth_range_safe = true) {
    if (!uses_light_grid(frame)) return {};
    if (frame.settings.culling == LightCulling::Tiled && !depth_range_safe) return {};
    return {"LIGHT_GRID"};
}

}  // namespace lucerna
