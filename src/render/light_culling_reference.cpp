#include "render/light_culling_reference.hpp"

#include <algorithm>
#include <iterator>

#include "core/error.hpp"
#include "render/light_coverage.hpp"

namespace lucerna {

namespace {

std::vector<glm::vec3> view_centres(const glm::mat4& view, std::span<const CullLight> lights) {
    std::vector<glm::vec3> centres;
    centres.reserve(lights.size());
    for (const CullLight& l : lights) centres.push_back(glm::vec3(view * glm::vec4(l.position, 1.0f)));
    return centres;
}

void cull_cell(const CellBounds& bounds, const std::vector<glm::vec3>& centres, std::span<const CullLight> lights,
               std::vector<std::uint32_t>& out) {
    for (std::size_t i = 0; i < lights.size(); ++i)
        if (sphere_overlaps_cell(centres[i], lights[i].radius, bounds)) out.push_back(std::uint32_t(i));
}

void require_matching(const LightGrid& grid, const DepthImage& depth) {
    if (depth.width != grid.config().width || depth.height != grid.config().height ||
        depth.depth.size() != std::size_t(depth.width) * std::size_t(depth.height))
        throw Error("light culling reference: depth image " + std::to_string(depth.width) + "x" +
                    std::to_string(depth.height) + " does not match the grid's viewport " +
                    std::to_string(grid.config().width) + "x" + std::to_string(grid.config().height));
}

// One bit per (cell, light), turned into sorted lists at the end.
class CellBits {
public:
    CellBits(std::size_t cells, std::size_t lights) : words_((lights + 63) / 64), bits_(cells * words_, 0) {}
    void set(std::size_t cell, std::size_t light) { bits_[cell * words_ + light / 64] |= 1ull << (light % 64); }
    CellLightSets lists(std::size_t cells) const {
        CellLightSets out(cells);
        for (std::size_t c = 0; c < cells; ++c)
            for (std::size_t w = 0; w < words_; ++w)
                for (std::uint64_t word = bits_[c * words_ + w]; word != 0; word &= word - 1)
                    out[c].push_back(std::uint32_t(w * 64 + std::size_t(__builtin_ctzll(word))));
        return out;
    }

private:
    std::size_t words_;
    std::vector<std::uint64_t> bits_;
};

}  // namespace

CellLightSets cull_clusters(const LightGrid& grid, const glm::mat4& view, std::span<const CullLight> lights) {
    const std::vector<glm::vec3> centres = view_centres(view, lights);
    CellLightSets lists(grid.cell_count());
    for (int k = 0; k < grid.slices(); ++k)
        for (int ty = 0; ty < grid.tiles_y(); ++ty)
            for (int tx = 0; tx < grid.tiles_x(); ++tx)
                cull_cell(grid.cluster_bounds(tx, ty, k), centres, lights, lists[grid.cell_index(tx, ty, k)]);
    return lists;
}

CellLightSets cull_tiles(const LightGrid& grid, const glm::mat4& view, std::span<const CullLight> lights,
                         const std::vector<TileDepthRange>* depth) {
    if (depth && depth->size() != grid.tile_count())
        throw Error("light culling reference: " + std::to_string(depth->size()) + " tile depth ranges for " +
                    std::to_string(grid.tile_count()) + " tiles");
    const std::vector<glm::vec3> centres = view_centres(view, lights);
    CellLightSets lists(grid.tile_count());
    const float near_plane = grid.config().near_plane, far_plane = grid.config().far_plane;
    for (int ty = 0; ty < grid.tiles_y(); ++ty)
        for (int tx = 0; tx < grid.tiles_x(); ++tx) {
            const std::size_t t = grid.tile_index(tx, ty);
            float z0 = near_plane, z1 = far_plane;
            if (depth) {
                const TileDepthRange& range = (*depth)[t];
                if (range.empty) continue;
                z0 = range.min_z;
                z1 = range.max_z;
            }
            cull_cell(grid.tile_bounds(tx, ty, z0, z1), centres, lights, lists[t]);
        }
    return lists;
}

std::vector<std::uint32_t> LightLists::lights_of(std::size_t cell, std::size_t light_count) const {
    const LightGridCell& c = cells[cell];
    std::vector<std::uint32_t> out;
    if (c.offset == light_grid::kAllLights) {
        for (std::size_t i = 0; i < light_count; ++i) out.push_back(std::uint32_t(i));
        return out;
    }
    out.assign(indices.begin() + c.offset, indices.begin() + c.offset + c.count);
    return out;
}

CellLightSets LightLists::unpack(std::size_t light_count) const {
    CellLightSets out(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) out[c] = lights_of(c, light_count);
    return out;
}

LightLists pack_light_lists(const CellLightSets& lists, std::uint32_t capacity, std::size_t light_count) {
    LightLists packed;
    packed.cells.resize(lists.size());
    packed.indices.assign(capacity, 0u);
    std::uint64_t requested = 0;
    for (std::size_t c = 0; c < lists.size(); ++c) {
        const auto count = std::uint32_t(lists[c].size());
        const std::uint64_t offset = requested;  // the GPU's atomicAdd(requested, count)
        requested += count;
        packed.counters.max_cell_count = std::max(packed.counters.max_cell_count, count);
        if (offset + count > capacity) {
            packed.cells[c] = {light_grid::kAllLights, std::uint32_t(light_count)};
            ++packed.counters.overflowed_cells;
            continue;
        }
        packed.cells[c] = {std::uint32_t(offset), count};
        std::copy(lists[c].begin(), lists[c].end(), packed.indices.begin() + std::ptrdiff_t(offset));
    }
    packed.counters.requested = std::uint32_t(std::min<std::uint64_t>(requested, 0xFFFFFFFFu));
    return packed;
}

std::vector<TileDepthRange> tile_depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj) {
    require_matching(grid, depth);
    const glm::mat4 inv_proj = glm::inverse(proj);
    std::vector<TileDepthRange> ranges(grid.tile_count());
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (!(d < 1.0f)) continue;
            const glm::ivec2 t = grid.tile_of_pixel(x, y);
            TileDepthRange& r = ranges[grid.tile_index(t.x, t.y)];
            const float z = view_distance_from_depth(d, inv_proj);
            r.min_z = r.empty ? z : std::min(r.min_z, z);
            r.max_z = r.empty ? z : std::max(r.max_z, z);
            r.empty = false;
        }
    return ranges;
}

ExactCoverage exact_light_coverage(const LightGrid& grid, const DepthImage& depth, const glm::mat4& view,
                                   const glm::mat4& proj, std::span<const CullLight> lights) {
    require_matching(grid, depth);
    const glm::mat4 inv_view_proj = glm::inverse(proj * view);
    CellBits tiles(grid.tile_count(), lights.size()), clusters(grid.cell_count(), lights.size());
    ExactCoverage out;
    out.tile_pixels.assign(grid.tile_count(), 0);
    out.cluster_pixels.assign(grid.cell_count(), 0);
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (!(d < 1.0f)) continue;
            const glm::vec3 p = reconstruct_position(glm::vec2(float(x) + 0.5f, float(y) + 0.5f), d,
                                                     {depth.width, depth.height}, inv_view_proj);
            const float view_distance = -(view * glm::vec4(p, 1.0f)).z;
            const glm::ivec2 t = grid.tile_of_pixel(x, y);
            const std::size_t tile = grid.tile_index(t.x, t.y);
            const std::size_t cluster = grid.cell_index(t.x, t.y, grid.slice_of(view_distance));
            ++out.tile_pixels[tile];
            ++out.cluster_pixels[cluster];
            for (std::size_t i = 0; i < lights.size(); ++i)
                if (glm::distance(lights[i].position, p) < lights[i].radius) {
                    tiles.set(tile, i);
                    clusters.set(cluster, i);
                }
        }
    out.tiles = tiles.lists(grid.tile_count());
    out.clusters = clusters.lists(grid.cell_count());
    return out;
}

ListComparison compare_light_lists(const CellLightSets& lists, const CellLightSets& exact,
                                   const std::vector<std::uint32_t>* pixels) {
    if (lists.size() != exact.size() || (pixels && pixels->size() != exact.size()))
        throw Error("light culling reference: comparing " + std::to_string(lists.size()) + " lists with " +
                    std::to_string(exact.size()) + " exact sets");
    ListComparison r;
    r.cells = lists.size();
    for (std::size_t c = 0; c < lists.size(); ++c) {
        std::vector<std::uint32_t> listed = lists[c];
        std::sort(listed.begin(), listed.end());
        const std::vector<std::uint32_t>& truth = exact[c];  // sorted by construction
        std::vector<std::uint32_t> missing;
        std::set_difference(truth.begin(), truth.end(), listed.begin(), listed.end(), std::back_inserter(missing));
        const std::size_t common = truth.size() - missing.size();
        const std::size_t extra = listed.size() - common;
        r.missing += missing.size();
        r.extra += extra;
        r.exact += truth.size();
        r.listed += listed.size();
        r.cells_with_extra += extra > 0;
        r.max_extra = std::max(r.max_extra, extra);
        if (pixels) {
            r.pixels += (*pixels)[c];
            r.pixel_listed += std::uint64_t((*pixels)[c]) * listed.size();
            r.pixel_exact += std::uint64_t((*pixels)[c]) * truth.size();
        }
    }
    return r;
}

}  // namespace lucerna
