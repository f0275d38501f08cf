#pragma once
// The CPU oracle for light culling (tests only): the per-tile and per-cluster light lists the real culling pass
// (shaders/light_cull.comp) must produce, by the shared test of render/light_grid.hpp; the pass's overflow policy
// (the one statement of it in C++), with a check of what the GPU wrote against it; and the exact ground truth the
// lists must cover, from render/light_coverage.hpp (the bench's exact lights per pixel): which lights really reach
// a covered pixel of each cell. Pure CPU code.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "render/light_coverage.hpp"
#include "render/light_grid.hpp"
#include "scene/components.hpp"

namespace lucerna {

// The local (point and spot) lights of `lights` as the renderer uploads them, in order.
std::vector<LightSphere> culling_lights(const std::vector<Light>& lights);

// Per cell, the sorted indices of its lights.
using CellLightSets = std::vector<std::vector<std::uint32_t>>;

// Cluster lists (grid.cell_count() cells) by sphere_overlaps_cell: each cluster its whole slice of the tile, or with
// `depth` (cluster_depth_ranges) only the occupied clusters, each bounded by its pixels' depth range (the pass's
// LIGHT_GRID_TIGHT).
CellLightSets cull_clusters(const LightGrid& grid, const glm::mat4& view, std::span<const LightSphere> lights,
                            const std::vector<TileDepthRange>* depth = nullptr);
// Tile lists (grid.tile_count() cells). With `depth`, each tile is bounded by its covered pixels' depth range and
// an empty tile gets no light; without, tiles span near..far.
CellLightSets cull_tiles(const LightGrid& grid, const glm::mat4& view, std::span<const LightSphere> lights,
                         const std::vector<TileDepthRange>* depth = nullptr);

// Lists packed as the culling pass stores them, with its overflow policy: each tile reserves the entries of all its
// cells (slices in order) at once from one counter, in the order the GPU's work groups happen to run (`tile_order`;
// empty: tile index order); a tile with no entries reserves nothing. A tile whose range would pass `capacity` puts
// {kAllLights, light_count} in every non-empty cell and counts each; its empty cells stay {0, 0}. The counter runs
// on past the capacity: `counters.requested` is what grown_index_capacity() needs for the next frame.
struct LightLists {
    std::vector<LightGridCell> cells;
    std::vector<std::uint32_t> indices;  // capacity entries, those past counters.requested unused
    LightGridCounters counters;

    // The lights a pixel of `cell` loops over (0..light_count-1 for a fallback cell).
    std::vector<std::uint32_t> lights_of(std::size_t cell, std::size_t light_count) const;
    CellLightSets unpack(std::size_t light_count) const;
};
LightLists pack_light_lists(const CellLightSets& lists, std::size_t tile_count, std::uint32_t capacity,
                            std::size_t light_count, std::span<const std::size_t> tile_order = {});

// What the GPU wrote (`gpu`, read back) against the policy above applied to `lists` in the reservation order the GPU
// used (recovered from its offsets): the same counters, the same fallback cells, each fitted tile's cells filling
// its range exactly (the slices of a tile may reserve in any order), each list the same set. Empty when they agree;
// else the first few differences, in words.
std::vector<std::string> check_gpu_lists(const LightLists& gpu, const CellLightSets& lists, std::size_t tile_count,
                                         std::uint32_t capacity, std::size_t light_count);

// Per-tile view-distance range of the covered pixels, as the tiled pass reduces it: min and max raw depth of the
// tile's pixels with depth < 1, each turned into a view distance no nearer than the near plane.
std::vector<TileDepthRange> tile_depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj);

// Per-cluster view-distance range of the covered pixels as the tight clustered pass reduces it: each pixel bounds the
// clusters of its view distance x (1 -+ LG_SLICE_MARGIN); a cluster no pixel falls into is empty.
std::vector<TileDepthRange> cluster_depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj);

// Ground truth: every covered pixel's world position (surface_from_depth) and the lights reaching it
// (LightBuckets::lights_at), added to the pixel's tile and to its cluster (the slice of the pixel's view distance).
// The image must match the grid's viewport.
struct ExactCoverage {
    CellLightSets tiles;                                     // grid.tile_count()
    CellLightSets clusters;                                  // grid.cell_count()
    std::vector<std::uint32_t> tile_pixels, cluster_pixels;  // covered pixels per cell
};
ExactCoverage exact_light_coverage(const LightGrid& grid, const DepthImage& depth, const glm::mat4& view,
                                   const glm::mat4& proj, std::span<const LightSphere> lights);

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
