#pragma once
// The CPU reference for light culling: the per-tile and per-cluster light lists the GPU passes must produce (the
// same conservative test, render/light_grid.hpp), packed into the same buffers with the same overflow policy, and
// the exact ground truth they are checked against: which lights really reach a covered pixel of each cell, from a
// depth image. Pure CPU code.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/light_grid.hpp"

namespace lucerna {

struct CullLight {
    glm::vec3 position{0.0f};  // world space
    float radius = 1.0f;       // no light at distance >= radius (the shaders' cut-off)
};

// Per cell, the sorted indices of its lights.
using CellLightSets = std::vector<std::vector<std::uint32_t>>;

// Cluster lists (grid.cell_count() cells) by sphere_overlaps_cell, without depth information.
CellLightSets cull_clusters(const LightGrid& grid, const glm::mat4& view, std::span<const CullLight> lights);
// Tile lists (grid.tile_count() cells). With `depth`, each tile is bounded by its covered pixels' depth range and
// an empty tile gets no light; without, tiles span near..far.
CellLightSets cull_tiles(const LightGrid& grid, const glm::mat4& view, std::span<const CullLight> lights,
                         const std::vector<TileDepthRange>* depth = nullptr);

// Lists packed as the GPU stores them, with its overflow policy: cells reserve their range in cell order (the GPU
// in any order) from one counter; a cell whose range would pass `capacity` gets {kAllLights, light_count} and is
// counted. `counters.requested` is what grown_index_capacity() needs for the next frame.
struct LightLists {
    std::vector<LightGridCell> cells;
    std::vector<std::uint32_t> indices;  // capacity entries, those past counters.requested unused
    LightGridCounters counters;

    // The lights a pixel of `cell` loops over (0..light_count-1 for a fallback cell).
    std::vector<std::uint32_t> lights_of(std::size_t cell, std::size_t light_count) const;
    CellLightSets unpack(std::size_t light_count) const;
};
LightLists pack_light_lists(const CellLightSets& lists, std::uint32_t capacity, std::size_t light_count);

// Window-space depth (OpenGL's [0, 1], 1 = nothing drawn), rows bottom-up as read back from GL.
struct DepthImage {
    int width = 0, height = 0;
    std::vector<float> depth;
    float at(int x, int y) const { return depth[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Per-tile view-distance range of the covered pixels: what the depth pre-pass reduction computes.
std::vector<TileDepthRange> tile_depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj);

// Ground truth: for every covered pixel (depth < 1), its world position is rebuilt from depth (as the deferred
// shaders do) and every light with distance < radius is added to the pixel's tile and to its cluster (the slice of
// the pixel's view distance). The image must match the grid's viewport.
struct ExactCoverage {
    CellLightSets tiles;                                     // grid.tile_count()
    CellLightSets clusters;                                  // grid.cell_count()
    std::vector<std::uint32_t> tile_pixels, cluster_pixels;  // covered pixels per cell
};
ExactCoverage exact_light_coverage(const LightGrid& grid, const DepthImage& depth, const glm::mat4& view,
                                   const glm::mat4& proj, std::span<const CullLight> lights);

// Lists against the exact sets. `missing` must be 0 (conservative); `extra` is what culling costs beyond the
// truth, summed over cells. With `pixels` (covered pixels per cell), the pixel-weighted sums say how many lights
// the shading loops visit against how many reach the cell: the surplus that costs time.
struct ListComparison {
    std::size_t cells = 0;
    std::size_t missing = 0;           // (cell, light) pairs in the truth but not in the list
    std::size_t extra = 0;             // pairs in the list but not in the truth
    std::size_t exact = 0;             // pairs in the truth
    std::size_t listed = 0;            // pairs in the lists
    std::size_t cells_with_extra = 0;  // cells whose list is longer than the truth
    std::size_t max_extra = 0;         // largest surplus of one cell
    std::uint64_t pixels = 0;          // covered pixels
    std::uint64_t pixel_listed = 0;    // sum over cells of pixels * list length
    std::uint64_t pixel_exact = 0;     // sum over cells of pixels * exact set size
};
ListComparison compare_light_lists(const CellLightSets& lists, const CellLightSets& exact,
                                   const std::vector<std::uint32_t>* pixels = nullptr);

}  // namespace lucerna
