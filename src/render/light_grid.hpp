#pragma once
// The light grid shared by the light-culling compute passes, the shaders that read their lists and the CPU
// oracle (tests/support/light_oracle.hpp). Pure CPU code: glm only, no GL. docs/light-culling.md explains
// the choices.
//
// The grid: screen tiles of `tile_size` pixels (tile (0, 0) at the bottom-left, like gl_FragCoord), each split into
// `slices` exponential depth slices between near and far (Olsson et al. 2012 / Doom 2016): slice k spans view
// distances [z_k, z_k+1) with z_k = near * (far / near)^(k / slices). A tile grid is the same grid with one slice
// (or with one slice whose depth range comes from a depth pre-pass). Cell index = (slice * tiles_y + ty) * tiles_x +
// tx. View space is OpenGL's: the camera looks down -z, "view distance" is -z.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/bindings.h"
#include "common/light_grid_geometry.h"  // the geometry, shared with GLSL (needs <cstdint> and glm first)

namespace lucerna {

// Constants; the ones GLSL needs too come from the shared bindings header (shaders/common/bindings.h).
namespace light_grid {
constexpr int kDefaultTileSize = LIGHT_GRID_TILE_SIZE;
constexpr int kDefaultSlices = LIGHT_GRID_SLICES;
constexpr unsigned kGridUniformBinding = BINDING_LIGHT_GRID;       // uniform block, std140 LightGridUniforms
constexpr unsigned kCellBinding = BINDING_LIGHT_GRID_CELLS;        // std430 LightGridCell[cell_count]
constexpr unsigned kIndexBinding = BINDING_LIGHT_GRID_INDICES;     // std430 uint[index_capacity]
constexpr unsigned kCounterBinding = BINDING_LIGHT_GRID_COUNTERS;  // std430 LightGridCounters
constexpr unsigned kBinBinding = BINDING_LIGHT_GRID_BINS;          // std430 uint[]: LightBins::packed
constexpr unsigned kConeBinding = BINDING_LIGHT_GRID_CONES;        // std430 vec4[2 x lights]: spots' cones (view space)
constexpr unsigned kSphereBinding = BINDING_LIGHT_GRID_SPHERES;    // std430 vec4[lights]: view-space centre, radius
constexpr std::uint32_t kAllLights = LIGHT_GRID_ALL_LIGHTS;
// First allocation: this many list entries per cell on average (grown from the measured need afterwards).
constexpr std::uint32_t kInitialEntriesPerCell = 32;
// Never allocate more list entries than this (256 MiB of indices); beyond it cells fall back to kAllLights.
constexpr std::uint64_t kMaxIndexCapacity = 64ull << 20;
// Relative slack of every cell's bounds (common/light_grid_geometry.h).
constexpr float kBoundsSlack = light_grid_geometry::LG_BOUNDS_SLACK;
}  // namespace light_grid

// ---- GPU layouts (mirrored by GLSL; the static_asserts pin them) ----

// GLSL: shaders/common/light_grid.glsl.
struct LightGridUniforms {  // std140, binding light_grid::kGridUniformBinding
    glm::mat4 inv_proj;     // cell corners are unprojected with it, as on the CPU
    glm::uvec4 dims;        // tiles_x, tiles_y, slices, tile_size
    glm::vec4 depth;        // near, far, slice_scale, slice_bias: slice = floor(log(z) * scale + bias)
    glm::uvec4 counts;      // x: index capacity, y: cell count, z: spots in the frame, w: tight clusters
    glm::vec4 viewport;     // width, height, 1 / width, 1 / height
};
static_assert(offsetof(LightGridUniforms, dims) == 64);
static_assert(offsetof(LightGridUniforms, depth) == 80);
static_assert(offsetof(LightGridUniforms, counts) == 96);
static_assert(offsetof(LightGridUniforms, viewport) == 112);
static_assert(sizeof(LightGridUniforms) == 128);

struct LightGridCell {         // std430 uvec2, binding light_grid::kCellBinding
    std::uint32_t offset = 0;  // into the index list, or light_grid::kAllLights
    std::uint32_t count = 0;   // lights in the list (the frame's light count for kAllLights)
    bool operator==(const LightGridCell&) const = default;
};
static_assert(sizeof(LightGridCell) == 8);

struct LightGridCounters {        // std430, binding light_grid::kCounterBinding; zeroed before each culling dispatch
    std::uint32_t requested = 0;  // entries every cell asked for (atomicAdd), also past the capacity
    std::uint32_t overflowed_cells = 0;  // cells that fell back to kAllLights this frame
    std::uint32_t max_cell_count = 0;    // longest list (atomicMax), for the stats and the heat-map legend
    std::uint32_t pad = 0;
};
static_assert(offsetof(LightGridCounters, overflowed_cells) == 4);
static_assert(sizeof(LightGridCounters) == 16);

// ---- geometry ----

struct LightGridConfig {
    int width = 0, height = 0;  // viewport in pixels
    int tile_size = light_grid::kDefaultTileSize;
    int slices = light_grid::kDefaultSlices;  // 1 for a tile grid
    float near_plane = 0.05f, far_plane = 100.0f;
};

// A cell's view-space bounds (AABB lo..hi and four side planes), defined in common/light_grid_geometry.h.
using light_grid_geometry::CellBounds;

// Per-tile view-distance range of the covered pixels (from a depth pre-pass or the G-buffer).
struct TileDepthRange {
    float min_z = 0.0f, max_z = 0.0f;
    bool empty = true;  // no covered pixel: the tile needs no light
};

class LightGrid {
public:
    // `proj` must be a perspective projection (glm::perspective or an off-centre frustum). Throws lucerna::Error
    // naming the bad value for an empty viewport, tile_size < 1, slices < 1 or not 0 < near < far.
    LightGrid(const LightGridConfig& config, const glm::mat4& proj);

    const LightGridConfig& config() const { return config_; }
    int tiles_x() const { return tiles_x_; }
    int tiles_y() const { return tiles_y_; }
    int slices() const { return config_.slices; }
    std::size_t tile_count() const { return std::size_t(tiles_x_) * std::size_t(tiles_y_); }
    std::size_t cell_count() const { return tile_count() * std::size_t(config_.slices); }

    std::size_t tile_index(int tx, int ty) const { return std::size_t(ty) * std::size_t(tiles_x_) + std::size_t(tx); }
    std::size_t cell_index(int tx, int ty, int slice) const {
        return light_grid_geometry::lg_cell_index(glm::uvec2(tx, ty), std::uint32_t(slice),
                                                  glm::uvec2(tiles_x_, tiles_y_));
    }
    // Tile of a pixel (integer pixel coordinates, bottom-up rows).
    glm::ivec2 tile_of_pixel(int x, int y) const { return {x / config_.tile_size, y / config_.tile_size}; }
    // View distance where slice k starts (k = slices gives far).
    float slice_start(int k) const;
    // Slice of a view distance, clamped to [0, slices - 1] (what the shaders compute with the uniforms' scale/bias).
    int slice_of(float view_distance) const;

    // Bounds of tile (tx, ty) between view distances z0 <= z1 (near..far for a tile without depth information).
    CellBounds tile_bounds(int tx, int ty, float z0, float z1) const;
    CellBounds cluster_bounds(int tx, int ty, int slice) const {
        return tile_bounds(tx, ty, slice_start(slice), slice_start(slice + 1));
    }

    LightGridUniforms uniforms(std::uint32_t index_capacity) const;

private:
    // View-space direction through tile corner (cx, cy), z = -1 (light_grid_geometry::lg_corner_ray, cached).
    glm::vec3 corner_ray(int cx, int cy) const;
    // Where that corner's line meets z = 0: the eye (0) in perspective, the corner's x, y in orthographic projection.
    glm::vec3 corner_origin(int cx, int cy) const;

    LightGridConfig config_;
    int tiles_x_ = 0, tiles_y_ = 0;
    float slice_scale_ = 0.0f, slice_bias_ = 0.0f;
    glm::mat4 inv_proj_{1.0f};
    std::vector<glm::vec3> corner_rays_;  // (tiles_x + 1) * (tiles_y + 1)
    std::vector<glm::vec3> corner_origins_;
};

// The test both the GPU passes and the CPU reference use: the sphere (view space) touches the cell's AABB and is not
// wholly outside any side plane. Conservative: a point of the cell within `radius` of `center` always passes.
bool sphere_overlaps_cell(const glm::vec3& center, float radius, const CellBounds& cell);

// View distance of a window-space depth in [0, 1] (OpenGL's default depth range, no glClipControl).
float view_distance_from_depth(float depth, const glm::mat4& inv_proj);

// ---- list sizing and overflow ----

// Index capacity for the first frame: cells * min(lights, kInitialEntriesPerCell), at least 1.
std::uint32_t initial_index_capacity(std::size_t cell_count, std::size_t light_count);
// Capacity after a frame that requested `requested` entries with `capacity`: unchanged when it fitted, else the next
// power of two >= requested, capped at cells * lights and at kMaxIndexCapacity.
std::uint32_t grown_index_capacity(std::uint64_t requested, std::uint32_t capacity, std::size_t cell_count,
                                   std::size_t light_count);

}  // namespace lucerna
