#include "render/light_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lucerna {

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
    // A perspective matrix has w_clip = -z_view: column 2 row 3 is -1, column 3 row 3 is 0.
    require(proj[2][3] < 0.0f && std::abs(proj[3][3]) < 1e-6f, "the projection is not a perspective projection");

    tiles_x_ = (config.width + config.tile_size - 1) / config.tile_size;
    tiles_y_ = (config.height + config.tile_size - 1) / config.tile_size;
    const float log_ratio = std::log(config.far_plane / config.near_plane);
    slice_scale_ = float(config.slices) / log_ratio;
    slice_bias_ = -float(config.slices) * std::log(config.near_plane) / log_ratio;

    inv_proj_ = glm::inverse(proj);
    const glm::mat4& inv_proj = inv_proj_;
    corner_rays_.resize(std::size_t(tiles_x_ + 1) * std::size_t(tiles_y_ + 1));
    for (int cy = 0; cy <= tiles_y_; ++cy)
        for (int cx = 0; cx <= tiles_x_; ++cx) {
            const float px = float(std::min(cx * config.tile_size, config.width));
            const float py = float(std::min(cy * config.tile_size, config.height));
            const glm::vec4 ndc(px / float(config.width) * 2.0f - 1.0f, py / float(config.height) * 2.0f - 1.0f, -1.0f,
                                1.0f);
            const glm::vec4 q = inv_proj * ndc;
            const glm::vec3 p = glm::vec3(q) / q.w;
            corner_rays_[std::size_t(cy) * std::size_t(tiles_x_ + 1) + std::size_t(cx)] = p / -p.z;
        }
}

glm::vec3 LightGrid::corner_ray(int cx, int cy) const {
    return corner_rays_[std::size_t(cy) * std::size_t(tiles_x_ + 1) + std::size_t(cx)];
}

float LightGrid::slice_start(int k) const {
    if (k <= 0) return config_.near_plane;
    if (k >= config_.slices) return config_.far_plane;
    return config_.near_plane * std::pow(config_.far_plane / config_.near_plane, float(k) / float(config_.slices));
}

int LightGrid::slice_of(float view_distance) const {
    if (!(view_distance > config_.near_plane)) return 0;
    const int k = int(std::floor(std::log(view_distance) * slice_scale_ + slice_bias_));
    return std::clamp(k, 0, config_.slices - 1);
}

CellBounds LightGrid::tile_bounds(int tx, int ty, float z0, float z1) const {
    const glm::vec3 rays[4] = {corner_ray(tx, ty), corner_ray(tx + 1, ty), corner_ray(tx + 1, ty + 1),
                               corner_ray(tx, ty + 1)};  // counter-clockwise from the bottom-left
    CellBounds cell;
    cell.min = glm::vec3(1e30f);
    cell.max = glm::vec3(-1e30f);
    for (const glm::vec3& r : rays)
        for (float z : {z0, z1}) {
            cell.min = glm::min(cell.min, r * z);
            cell.max = glm::max(cell.max, r * z);
        }
    const glm::vec3 reach = glm::max(glm::abs(cell.min), glm::abs(cell.max));  // max is exact: GLSL agrees
    const float extent = std::max(std::max(reach.x, reach.y), z1);
    const float slack = light_grid::kBoundsSlack * extent;
    cell.min -= glm::vec3(slack);
    cell.max += glm::vec3(slack);

    const glm::vec3 centre = rays[0] + rays[1] + rays[2] + rays[3];
    for (int i = 0; i < 4; ++i) {
        glm::vec3 n = glm::cross(rays[i], rays[(i + 1) % 4]);
        const float len = glm::length(n);
        if (len < 1e-12f) {  // degenerate (cannot happen with ceil-divided tiles): keep only the AABB
            cell.planes[std::size_t(i)] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            continue;
        }
        n /= len;
        if (glm::dot(n, centre) < 0.0f) n = -n;
        cell.planes[std::size_t(i)] = glm::vec4(n, slack);
    }
    return cell;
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
    const glm::vec3 outside = glm::max(glm::max(cell.min - center, center - cell.max), glm::vec3(0.0f));
    if (glm::dot(outside, outside) > radius * radius) return false;
    for (const glm::vec4& plane : cell.planes)
        if (glm::dot(glm::vec3(plane), center) + plane.w < -radius) return false;
    return true;
}

float view_distance_from_depth(float depth, const glm::mat4& inv_proj) {
    const glm::vec4 p = inv_proj * glm::vec4(0.0f, 0.0f, depth * 2.0f - 1.0f, 1.0f);
    return -p.z / p.w;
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
