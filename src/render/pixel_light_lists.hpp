#pragma once
// Exact light lists, one per pixel: the `oracle` mode's (docs/light-culling.md). Each covered pixel lists exactly
// the point and spot lights that reach its visible surface point (render/light_coverage's test), in ascending light
// order as forward loops over them, so shading from these lists is what perfect culling would cost. Laid out as a
// light grid of 1-pixel tiles and one slice (render/light_grid.hpp), so the shading passes read them unchanged.
// CPU only: no GL.
#include <cstdint>
#include <vector>

#include "render/light_coverage.hpp"
#include "render/light_grid.hpp"

namespace lucerna {

struct PixelLightLists {
    int width = 0, height = 0;
    std::vector<LightGridCell> cells;    // one per pixel, rows bottom-up (cell index = y * width + x)
    std::vector<std::uint32_t> indices;  // every pixel's lights, one list after another
    std::size_t covered = 0;             // pixels with a surface
    int max_count = 0;                   // the longest list
};

// Relative slack on every radius: the GPU shades the interpolated position, the CPU one rebuilt from depth; a light
// just past the radius adds nothing (both falloffs reach zero there), so erring outwards costs a few entries only.
inline constexpr float kPixelListRadiusSlack = 1e-3f;

// Threaded over rows; `lights` indexed as the frame's point lights.
PixelLightLists exact_pixel_lists(const SurfaceImage& surface, const std::vector<LightSphere>& lights);

}  // namespace lucerna
