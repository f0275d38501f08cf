#include "render/light_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lucerna {

namespace lg = light_grid_geometry;

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw Error("light grid: " + what);
}

}  // namespace

LightGrid::LightGrid(const LightGridConfig& config, const glm::mat4& proj) : config_(config) {
    require(config.width > 0 && config.height > 0,
            "viewport " + std::to_string(config.width) + "x" + std::to_string(config.height) + " is empty");
    require(config.tile_size >= 1, "tile size " + std::to_string(config.tile_size) + " is below 1");
    require(config.slices >= 1, "slice count " + std::to_string(config.slices) + " is below 1");
    require(config.near_plane > 0.0f && config.far_plane > config.near_plane,
            "depth range " + std::to_string(config.near_plane) + ".." + std::to_string(config.far_plane) +
                " is not 0 < near < far");
    // A perspective matrix has w_clip = -z_view: column 2 row 3 is -1, column 3 row 3 is 0; an orthographic one keeps
    // w = 1 (row 3 is 0, 0, 0, 1).
    const bool perspective = proj[2][3] < 0.0f && std::abs(proj[3][3]) < 1e-6f;
    const bool orthographic = proj[0][3] == 0.0f && proj[1][3] == 0.0f && proj[2][3] == 0.0f && proj[3][3] == 1.0f;
    require(perspective || orthographic, "the projection is neither perspective nor orthographic");

    tiles_x_ = (config.width + config.tile_size - 1) / config.tile_size;
    tiles_y_ = (config.height + config.tile_size - 1) / config.tile_size;
    const float log_ratio = std::log(config.far_plane / config.near_plane);
    slice_scale_ = float(config.slices) / log_ratio;
    slice_bias_ = -float(config.slices) * std::log(config.near_plane) / log_ratio;

    inv_proj_ = glm::inverse(proj);
    const glm::vec2 viewport(float(config.width), float(config.height));  // LightGridUniforms::viewport.xy
    corner_rays_.resize(std::size_t(tiles_x_ + 1) * std::size_t(tiles_y_ + 1));
    corner_origins_.resize(corner_rays_.size());
    for (int cy = 0; cy <= tiles_y_; ++cy)
        for (int cx = 0; cx <= tiles_x_; ++cx) {
            const std::size_t i = std::size_t(cy) * std::size_t(tiles_x_ + 1) + std::size_t(cx);
            const glm::uvec2 corner{std::uint32_t(cx), std::uint32_t(cy)};
            corner_rays_[i] = lg::lg_corner_ray(inv_proj_, viewport, std::uint32_t(config.tile_size), corner);
            corner_origins_[i] = lg::lg_corner_origin(inv_proj_, viewport, std::uint32_t(config.tile_size), corner);
        }
}

glm::vec3 LightGrid::corner_ray(int cx, int cy) const {
    return corner_rays_[std::size_t(cy) * std::size_t(tiles_x_ + 1) + std::size_t(cx)];
}

glm::vec3 LightGrid::corner_origin(int cx, int cy) const {
    return corner_origins_[std::size_t(cy) * std::size_t(tiles_x_ + 1) + std::size_t(cx)];
}

float LightGrid::slice_start(int k) const {
    return lg::lg_slice_start(std::uint32_t(std::max(k, 0)), std::uint32_t(config_.slices), config_.near_plane,
                              config_.far_plane);
}

int LightGrid::slice_of(float view_distance) const {
    return int(
        lg::lg_slice_of(view_distance, config_.near_plane, slice_scale_, slice_bias_, std::uint32_t(config_.slices)));
}

CellBounds LightGrid::tile_bounds(int tx, int ty, float z0, float z1) const {
    return lg::lg_tile_bounds(corner_origin(tx, ty), corner_ray(tx, ty), corner_origin(tx + 1, ty),
                              corner_ray(tx + 1, ty), corner_origin(tx + 1, ty + 1), corner_ray(tx + 1, ty + 1),
                              corner_origin(tx, ty + 1), corner_ray(tx, ty + 1), z0, z1);
}

LightGridUniforms LightGrid::uniforms(std::uint32_t index_capacity) const {
    LightGridUniforms u;
    u.inv_proj = inv_proj_;
    u.dims = glm::uvec4(std::uint32_t(tiles_x_), std::uint32_t(tiles_y_), std::uint32_t(config_.slices),
                        std::uint32_t(config_.tile_size));
    u.depth = glm::vec4(config_.near_plane, config_.far_plane, slice_scale_, slice_bias_);
    u.counts = glm::uvec4(index_capacity, std::uint32_t(cell_count()), 0u, 0u);
    const glm::vec2 size(float(config_.width), float(config_.height));
    u.viewport = glm::vec4(size, 1.0f / size);
    return u;
}

bool sphere_overlaps_cell(const glm::vec3& center, float radius, const CellBounds& cell) {
    return lg::lg_sphere_overlaps_cell(center, radius, cell);
}

float view_distance_from_depth(float depth, const glm::mat4& inv_proj) {
    return lg::lg_view_distance_from_depth(depth, inv_proj);
}

std::uint32_t initial_index_capacity(std::size_t cell_count, std::size_t light_count) {
    const std::uint64_t per_cell = std::min<std::uint64_t>(light_count, light_grid::kInitialEntriesPerCell);
    const std::uint64_t n = std::uint64_t(cell_count) * per_cell;
    return std::uint32_t(std::clamp<std::uint64_t>(n, 1, light_grid::kMaxIndexCapacity));
}

std::uint32_t grown_index_capacity(std::uint64_t requested, std::uint32_t capacity, std::size_t cell_count,
                                   std::size_t light_count) {
    if (requested <= capacity) return capacity;
    std::uint64_t grown = 1;
    while (grown < requested) grown <<= 1;
    const std::uint64_t cap =
        std::min<std::uint64_t>(std::uint64_t(cell_count) * std::uint64_t(light_count), light_grid::kMaxIndexCapacity);
    return std::uint32_t(std::max<std::uint64_t>(capacity, std::min(grown, std::max<std::uint64_t>(cap, 1))));
}

}  // namespace lucerna
