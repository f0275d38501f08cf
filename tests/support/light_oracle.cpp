#include "support/light_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <tuple>

#include "core/error.hpp"
#include "render/light_shape.hpp"

namespace lucerna {

namespace {

// The lights in view space as the culling pass uploads them (LightCullPass::upload_shapes): each light's bounding
// sphere, and a spot's cone (apex, axis, cos of its outer half angle).
struct ViewLight {
    glm::vec3 centre;
    float radius;
    bool spot;
    glm::vec3 apex, axis;
    float cos_outer, range;
};

std::vector<ViewLight> view_lights(const glm::mat4& view, std::span<const LightSphere> lights) {
    std::vector<ViewLight> out;
    out.reserve(lights.size());
    for (const LightSphere& l : lights) {
        const glm::vec4 bounds = light_shape::ls_bounding_sphere(glm::vec4(l.position, l.radius), l.spot);
        const bool spot = light_shape::ls_is_spot(l.spot);
        out.push_back({glm::vec3(view * glm::vec4(glm::vec3(bounds), 1.0f)), bounds.w, spot,
                       glm::vec3(view * glm::vec4(l.position, 1.0f)),
                       spot ? glm::normalize(glm::vec3(view * glm::vec4(glm::vec3(l.spot), 0.0f))) : glm::vec3(0.0f),
                       spot ? light_shape::ls_cos_outer(l.spot) : -2.0f, l.radius});
    }
    return out;
}

void cull_cell(const CellBounds& bounds, const std::vector<ViewLight>& lights, std::vector<std::uint32_t>& out) {
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const ViewLight& l = lights[i];
        if (!sphere_overlaps_cell(l.centre, l.radius, bounds)) continue;
        if (l.spot && !light_grid_geometry::lg_cone_overlaps_cell(l.apex, l.axis, l.cos_outer, l.range, bounds))
            continue;
        out.push_back(std::uint32_t(i));
    }
}

void require_matching(const LightGrid& grid, const DepthImage& depth) {
    if (depth.width != grid.config().width || depth.height != grid.config().height ||
        depth.depth.size() != std::size_t(depth.width) * std::size_t(depth.height))
        throw Error("light oracle: depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                    " does not match the grid's viewport " + std::to_string(grid.config().width) + "x" +
                    std::to_string(grid.config().height));
}

std::size_t slices_of(const CellLightSets& lists, std::size_t tile_count) {
    if (tile_count == 0 || lists.size() % tile_count != 0)
        throw Error("light oracle: " + std::to_string(lists.size()) + " cells are not whole slices of " +
                    std::to_string(tile_count) + " tiles");
    return lists.size() / tile_count;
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

std::vector<LightSphere> culling_lights(const std::vector<Light>& lights) {
    std::vector<LightSphere> out;
    for (const Light& l : lights)
        if (l.local())
            out.push_back({l.position, l.radius,
                           l.type == Light::Type::Spot ? spot_record(l.spot_axis, l.inner_cone, l.outer_cone)
                                                       : light_shape::ls_point_spot()});
    return out;
}

CellLightSets cull_clusters(const LightGrid& grid, const glm::mat4& view, std::span<const LightSphere> lights,
                            const std::vector<TileDepthRange>* depth) {
    if (depth && depth->size() != grid.cell_count())
        throw Error("light oracle: " + std::to_string(depth->size()) + " cluster depth ranges for " +
                    std::to_string(grid.cell_count()) + " clusters");
    const std::vector<ViewLight> view_space = view_lights(view, lights);
    CellLightSets lists(grid.cell_count());
    if (!depth) {
        for (int k = 0; k < grid.slices(); ++k)
            for (int ty = 0; ty < grid.tiles_y(); ++ty)
                for (int tx = 0; tx < grid.tiles_x(); ++tx)
                    cull_cell(grid.cluster_bounds(tx, ty, k), view_space, lists[grid.cell_index(tx, ty, k)]);
        return lists;
    }
    // As the pass: the tile's lights first (bounded by the whole tile's depth range), then each occupied cluster
    // tests those. The spot test is conservative but not monotonic in the bounds, so the order matters.
    for (int ty = 0; ty < grid.tiles_y(); ++ty)
        for (int tx = 0; tx < grid.tiles_x(); ++tx) {
            float z0 = INFINITY, z1 = -INFINITY;
            for (int k = 0; k < grid.slices(); ++k) {
                const TileDepthRange& range = (*depth)[grid.cell_index(tx, ty, k)];
                if (range.empty) continue;
                z0 = std::min(z0, range.min_z);
                z1 = std::max(z1, range.max_z);
            }
            if (!(z0 <= z1)) continue;
            std::vector<std::uint32_t> tile;
            cull_cell(grid.tile_bounds(tx, ty, z0, z1), view_space, tile);
            std::vector<ViewLight> tile_lights;
            for (std::uint32_t i : tile) tile_lights.push_back(view_space[i]);
            for (int k = 0; k < grid.slices(); ++k) {
                const std::size_t c = grid.cell_index(tx, ty, k);
                const TileDepthRange& range = (*depth)[c];
                if (range.empty) continue;
                std::vector<std::uint32_t> local;
                cull_cell(grid.tile_bounds(tx, ty, range.min_z, range.max_z), tile_lights, local);
                for (std::uint32_t j : local) lists[c].push_back(tile[j]);
            }
        }
    return lists;
}

CellLightSets cull_tiles(const LightGrid& grid, const glm::mat4& view, std::span<const LightSphere> lights,
                         const std::vector<TileDepthRange>* depth) {
    if (depth && depth->size() != grid.tile_count())
        throw Error("light oracle: " + std::to_string(depth->size()) + " tile depth ranges for " +
                    std::to_string(grid.tile_count()) + " tiles");
    const std::vector<ViewLight> view_space = view_lights(view, lights);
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
            cull_cell(grid.tile_bounds(tx, ty, z0, z1), view_space, lists[t]);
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

LightLists pack_light_lists(const CellLightSets& lists, std::size_t tile_count, std::uint32_t capacity,
                            std::size_t light_count, std::span<const std::size_t> tile_order) {
    const std::size_t slices = slices_of(lists, tile_count);
    std::vector<std::size_t> order(tile_order.begin(), tile_order.end());
    if (order.empty()) {
        order.resize(tile_count);
        std::iota(order.begin(), order.end(), std::size_t(0));
    }
    if (order.size() != tile_count) throw Error("light oracle: the tile order does not name every tile");
    LightLists packed;
    packed.cells.resize(lists.size());
    packed.indices.assign(capacity, 0u);
    std::uint64_t requested = 0;
    for (std::size_t t : order) {
        std::uint64_t total = 0;
        for (std::size_t k = 0; k < slices; ++k) {
            const auto n = std::uint32_t(lists[k * tile_count + t].size());
            total += n;
            packed.counters.max_cell_count = std::max(packed.counters.max_cell_count, n);
        }
        if (total == 0) continue;
        const std::uint64_t offset = requested;  // the pass's one atomicAdd(requested, total) per tile
        requested += total;
        const bool fits = offset + total <= capacity;
        std::uint64_t at = offset;
        for (std::size_t k = 0; k < slices; ++k) {
            const std::size_t c = k * tile_count + t;
            const auto n = std::uint32_t(lists[c].size());
            if (n == 0) continue;
            if (!fits) {
                packed.cells[c] = {light_grid::kAllLights, std::uint32_t(light_count)};
                ++packed.counters.overflowed_cells;
                continue;
            }
            packed.cells[c] = {std::uint32_t(at), n};
            std::copy(lists[c].begin(), lists[c].end(), packed.indices.begin() + std::ptrdiff_t(at));
            at += n;
        }
    }
    packed.counters.requested = std::uint32_t(std::min<std::uint64_t>(requested, 0xFFFFFFFFu));
    return packed;
}

std::vector<std::string> check_gpu_lists(const LightLists& gpu, const CellLightSets& lists, std::size_t tile_count,
                                         std::uint32_t capacity, std::size_t light_count) {
    std::vector<std::string> problems;
    const auto problem = [&](const std::string& what) {
        if (problems.size() < 16) problems.push_back(what);
    };
    const std::size_t slices = slices_of(lists, tile_count);
    if (gpu.cells.size() != lists.size()) {
        problem("the GPU wrote " + std::to_string(gpu.cells.size()) + " cells, the CPU has " +
                std::to_string(lists.size()));
        return problems;
    }
    // The order the GPU's tiles reserved in: fitted tiles by their lowest offset, then the others. Of those, the
    // first to reserve did not fit where the fitted ones end, and every later one lies past it; which one came first
    // is not recorded, so the longest goes first (if it fits there, none of them had to fall back).
    std::vector<std::tuple<std::uint64_t, std::uint64_t, std::size_t>> keyed;
    for (std::size_t t = 0; t < tile_count; ++t) {
        std::uint64_t key = ~std::uint64_t(0), total = 0;
        for (std::size_t k = 0; k < slices; ++k) {
            const LightGridCell& c = gpu.cells[k * tile_count + t];
            total += lists[k * tile_count + t].size();
            if (c.offset != light_grid::kAllLights && c.count > 0) key = std::min<std::uint64_t>(key, c.offset);
        }
        keyed.emplace_back(key, ~total, t);
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> order;
    for (const auto& [key, longest_first, t] : keyed) order.push_back(t);
    const LightLists expected = pack_light_lists(lists, tile_count, capacity, light_count, order);

    const LightGridCounters& g = gpu.counters;
    const LightGridCounters& e = expected.counters;
    if (g.requested != e.requested || g.overflowed_cells != e.overflowed_cells || g.max_cell_count != e.max_cell_count)
        problem("counters: GPU requested " + std::to_string(g.requested) + " overflowed " +
                std::to_string(g.overflowed_cells) + " longest " + std::to_string(g.max_cell_count) + "; CPU " +
                std::to_string(e.requested) + ", " + std::to_string(e.overflowed_cells) + ", " +
                std::to_string(e.max_cell_count));
    for (std::size_t t = 0; t < tile_count; ++t) {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> gpu_ranges;
        for (std::size_t k = 0; k < slices; ++k) {
            const std::size_t c = k * tile_count + t;
            const LightGridCell& gc = gpu.cells[c];
            const LightGridCell& ec = expected.cells[c];
            const bool gpu_all = gc.offset == light_grid::kAllLights, cpu_all = ec.offset == light_grid::kAllLights;
            if (gpu_all != cpu_all || gc.count != ec.count) {
                std::string which;
                if (!gpu_all && !cpu_all && std::uint64_t(gc.offset) + gc.count <= gpu.indices.size()) {
                    std::vector<std::uint32_t> listed = gpu.lights_of(c, light_count), only_gpu, only_cpu;
                    std::sort(listed.begin(), listed.end());
                    std::set_difference(listed.begin(), listed.end(), lists[c].begin(), lists[c].end(),
                                        std::back_inserter(only_gpu));
                    std::set_difference(lists[c].begin(), lists[c].end(), listed.begin(), listed.end(),
                                        std::back_inserter(only_cpu));
                    for (std::uint32_t l : only_gpu) which += " GPU only: light " + std::to_string(l);
                    for (std::uint32_t l : only_cpu) which += " CPU only: light " + std::to_string(l);
                }
                problem("cell " + std::to_string(c) + " (tile " + std::to_string(t) + ", slice " + std::to_string(k) +
                        "): GPU {" + std::to_string(gc.offset) + ", " + std::to_string(gc.count) + "}, CPU {" +
                        std::to_string(ec.offset) + ", " + std::to_string(ec.count) + "}" + which);
                continue;
            }
            if (gpu_all || gc.count == 0) continue;
            gpu_ranges.emplace_back(gc.offset, gc.count);
            if (std::uint64_t(gc.offset) + gc.count > gpu.indices.size()) {
                problem("cell " + std::to_string(c) + ": range past the index buffer");
                continue;
            }
            std::vector<std::uint32_t> listed = gpu.lights_of(c, light_count);
            std::sort(listed.begin(), listed.end());
            if (listed != lists[c]) problem("cell " + std::to_string(c) + ": the GPU lists other lights");
        }
        // The tile's cells fill its range [base, base + total) without gap or overlap, in any slice order.
        std::sort(gpu_ranges.begin(), gpu_ranges.end());
        std::uint64_t at = gpu_ranges.empty() ? 0 : gpu_ranges.front().first;
        for (const auto& [offset, count] : gpu_ranges) {
            if (offset != at) {
                problem("tile " + std::to_string(t) + ": cell range at " + std::to_string(offset) + ", expected " +
                        std::to_string(at));
                break;
            }
            at += count;
        }
    }
    return problems;
}

namespace {

// The raw depth range of the covered pixels per cell, each pixel going into the cells cells_of(x, y, view distance,
// add) adds, then turned into view distances no nearer than the near plane (as the passes reduce them).
template <typename CellsOf>
std::vector<TileDepthRange> depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj,
                                         std::size_t cells, CellsOf&& cells_of) {
    require_matching(grid, depth);
    const glm::mat4 inv_proj = glm::inverse(proj);
    std::vector<float> lo(cells, 1.0f), hi(cells, -1.0f);
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (!(d < 1.0f)) continue;
            cells_of(x, y, view_distance_from_depth(d, inv_proj), [&](std::size_t i) {
                lo[i] = std::min(lo[i], d);
                hi[i] = std::max(hi[i], d);
            });
        }
    std::vector<TileDepthRange> ranges(cells);
    const float near_plane = grid.config().near_plane;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (!(hi[i] >= 0.0f)) continue;
        ranges[i] = {std::max(view_distance_from_depth(lo[i], inv_proj), near_plane),
                     std::max(view_distance_from_depth(hi[i], inv_proj), near_plane), false};
    }
    return ranges;
}

}  // namespace

std::vector<TileDepthRange> tile_depth_ranges(const LightGrid& grid, const DepthImage& depth, const glm::mat4& proj) {
    return depth_ranges(grid, depth, proj, grid.tile_count(), [&](int x, int y, float, auto&& add) {
        const glm::ivec2 t = grid.tile_of_pixel(x, y);
        add(grid.tile_index(t.x, t.y));
    });
}

std::vector<TileDepthRange> cluster_depth_ranges(const LightGrid& grid, const DepthImage& depth,
                                                 const glm::mat4& proj) {
    const float margin = light_grid_geometry::LG_SLICE_MARGIN;
    return depth_ranges(grid, depth, proj, grid.cell_count(), [&](int x, int y, float z, auto&& add) {
        const glm::ivec2 t = grid.tile_of_pixel(x, y);
        for (int k = grid.slice_of(z * (1.0f - margin)); k <= grid.slice_of(z * (1.0f + margin)); ++k)
            add(grid.cell_index(t.x, t.y, k));
    });
}

ExactCoverage exact_light_coverage(const LightGrid& grid, const DepthImage& depth, const glm::mat4& view,
                                   const glm::mat4& proj, std::span<const LightSphere> lights) {
    require_matching(grid, depth);
    const SurfaceImage surface = surface_from_depth(depth, glm::inverse(proj * view));
    const LightBuckets buckets(std::vector<LightSphere>(lights.begin(), lights.end()));
    CellBits tiles(grid.tile_count(), lights.size()), clusters(grid.cell_count(), lights.size());
    ExactCoverage out;
    out.tile_pixels.assign(grid.tile_count(), 0);
    out.cluster_pixels.assign(grid.cell_count(), 0);
    std::vector<int> reaching;
    for (int y = 0; y < surface.height; ++y)
        for (int x = 0; x < surface.width; ++x) {
            const std::size_t i = surface.index(x, y);
            if (!surface.covered[i]) continue;
            const glm::vec3 p = surface.positions[i];
            const float view_distance = -(view * glm::vec4(p, 1.0f)).z;
            const glm::ivec2 t = grid.tile_of_pixel(x, y);
            const std::size_t tile = grid.tile_index(t.x, t.y);
            const std::size_t cluster = grid.cell_index(t.x, t.y, grid.slice_of(view_distance));
            ++out.tile_pixels[tile];
            ++out.cluster_pixels[cluster];
            reaching.clear();
            buckets.lights_at(p, reaching);
            for (int light : reaching) {
                tiles.set(tile, std::size_t(light));
                clusters.set(cluster, std::size_t(light));
            }
        }
    out.tiles = tiles.lists(grid.tile_count());
    out.clusters = clusters.lists(grid.cell_count());
    return out;
}

ListComparison compare_light_lists(const CellLightSets& lists, const CellLightSets& exact,
                                   const std::vector<std::uint32_t>* pixels) {
    if (lists.size() != exact.size() || (pixels && pixels->size() != exact.size()))
        throw Error("light oracle: comparing " + std::to_string(lists.size()) + " lists with " +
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
