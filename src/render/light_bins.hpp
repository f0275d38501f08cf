#pragma once
// Coarse screen bins for light culling (docs/light-culling.md): each point light goes into the bins of
// kBinTiles x kBinTiles tiles that its bounding sphere's screen rectangle overlaps, so the culling pass tests a tile
// only against its bin's lights instead of every light. Conservative by construction: the rectangle is that of the
// projected corners of the sphere's box (a box in front of the eye projects inside their hull), widened by one
// tile; a sphere reaching the near plane (or behind it) goes into every bin. Pure CPU code: glm only, no GL.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "common/bindings.h"

namespace lucerna {

struct LightBins {
    static constexpr int kBinTiles = LIGHT_GRID_BIN_TILES;  // 128 px bins with 16 px tiles
    int bins_x = 0, bins_y = 0;
    // Packed as the shader reads it (BINDING_LIGHT_GRID_BINS): bins + 1 offsets into the index part, which
    // starts right after them, then the light indices of every bin, one list after another, each sorted by the view
    // distance of the spheres' centres (nearest first), and last the largest radius (float bits): a tile bisects its
    // bin to the lights within that radius of its depth range.
    std::vector<std::uint32_t> packed;
    float max_radius = 0.0f;
    std::uint32_t begin(int bin) const { return packed[std::size_t(bin)]; }
    std::uint32_t end(int bin) const { return packed[std::size_t(bin) + 1]; }
    std::uint32_t light(std::uint32_t i) const { return packed[std::size_t(bins_x * bins_y + 1) + i]; }
};

// The indices of `spheres` (view-space centres) by view distance -z, nearest first, ties in index order, NaN centres
// last (the shader's bisection takes them as farther than anything). A radix sort: std::sort with an indirect
// comparator was about half of bin_lights' time at 65,536 lights.
std::vector<std::uint32_t> sort_by_view_distance(std::span<const glm::vec4> spheres);

// `spheres`: view-space centre (xyz) and radius (w); `proj`: a perspective projection; `near_plane` its near plane.
void bin_lights(std::span<const glm::vec4> spheres, const glm::mat4& proj, float near_plane, int tiles_x, int tiles_y,
                int tile_size, int width, int height, LightBins& out);

}  // namespace lucerna
