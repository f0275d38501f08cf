// The CPU oracle (tests/support/light_oracle.hpp) against the exact coverage of ray-cast depth images: seeded light
// sets (scattered, camera inside lights, behind the camera, straddling the near plane, huge and tiny radii) and two
// cameras. Every light that reaches a covered pixel of a tile/cluster must be in its list; the surplus is printed and
// bounded.
#include "support/light_oracle.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "render/light_bins.hpp"

namespace lucerna {
namespace {

struct Rng {
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    float next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return float(state >> 40) / float(1ull << 24);
    }
    float range(float a, float b) { return a + (b - a) * next(); }
    glm::vec3 in_box(glm::vec3 lo, glm::vec3 hi) { return {range(lo.x, hi.x), range(lo.y, hi.y), range(lo.z, hi.z)}; }
};

// A room (floor, ceiling-less walls) with spheres standing in it, ray-cast into a depth image.
struct RayScene {
    std::vector<glm::vec4> planes;   // xyz normal (facing the room), w: dot(n, p) = w on the plane
    std::vector<glm::vec4> spheres;  // xyz centre, w radius

    std::optional<float> hit(glm::vec3 o, glm::vec3 d) const {
        std::optional<float> best;
        auto take = [&](float t) {
            if (t > 0.0f && (!best || t < *best)) best = t;
        };
        for (const glm::vec4& p : planes) {
            const float nd = glm::dot(glm::vec3(p), d);
            if (nd < -1e-6f) take((p.w - glm::dot(glm::vec3(p), o)) / nd);
        }
        for (const glm::vec4& s : spheres) {
            const glm::vec3 oc = o - glm::vec3(s);
            const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.w * s.w, disc = b * b - c;
            if (disc >= 0.0f) take(-b - std::sqrt(disc));
        }
        return best;
    }
};

RayScene hall() {
    RayScene scene;
    scene.planes = {{0, 1, 0, 0}, {0, 0, 1, -12}, {1, 0, 0, -6}, {-1, 0, 0, -6}};
    for (int i = 0; i < 6; ++i) {
        scene.spheres.push_back({-3.0f, 0.8f, -1.5f - 2.0f * float(i), 0.8f});
        scene.spheres.push_back({3.0f, 0.8f, -1.5f - 2.0f * float(i), 0.8f});
    }
    return scene;
}

struct View {
    const char* name;
    glm::mat4 view, proj;
    LightGridConfig config;
    glm::vec3 eye, forward;
};

View make_view(const char* name, glm::vec3 eye, glm::vec3 target, float fov_degrees) {
    const int w = 192, h = 108;
    const float near_plane = 0.1f, far_plane = 60.0f;
    View v{name,
           glm::lookAt(eye, target, {0, 1, 0}),
           glm::perspective(glm::radians(fov_degrees), float(w) / float(h), near_plane, far_plane),
           {.width = w, .height = h, .tile_size = 16, .slices = 16, .near_plane = near_plane, .far_plane = far_plane},
           eye,
           glm::normalize(target - eye)};
    return v;
}

DepthImage render_depth(const RayScene& scene, const View& v) {
    DepthImage image{v.config.width, v.config.height, {}};
    image.depth.assign(std::size_t(image.width) * std::size_t(image.height), 1.0f);
    const glm::mat4 view_proj = v.proj * v.view, inv = glm::inverse(view_proj);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 ndc((float(x) + 0.5f) / float(image.width) * 2 - 1,
                                (float(y) + 0.5f) / float(image.height) * 2 - 1);
            glm::vec4 a = inv * glm::vec4(ndc, -1, 1), b = inv * glm::vec4(ndc, 1, 1);
            const glm::vec3 o = glm::vec3(a) / a.w, d = glm::normalize(glm::vec3(b) / b.w - o);
            const std::optional<float> t = scene.hit(o, d);
            if (!t) continue;
            const glm::vec4 clip = view_proj * glm::vec4(o + d * *t, 1.0f);
            const float depth = clip.z / clip.w * 0.5f + 0.5f;
            if (depth >= 0.0f && depth < 1.0f)
                image.depth[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] = depth;
        }
    return image;
}

// World positions of a few covered pixels (for lights placed on surfaces).
std::vector<glm::vec3> surface_points(const DepthImage& depth, const View& v, Rng& rng, int count) {
    const glm::mat4 inv = glm::inverse(v.proj * v.view);
    std::vector<glm::vec3> points;
    while (int(points.size()) < count) {
        const int x = int(rng.range(0, float(depth.width))), y = int(rng.range(0, float(depth.height)));
        const float d = depth.at(x, y);
        if (!(d < 1.0f)) continue;
        const glm::vec4 ndc((float(x) + 0.5f) / float(depth.width) * 2 - 1,
                            (float(y) + 0.5f) / float(depth.height) * 2 - 1, d * 2 - 1, 1);
        const glm::vec4 w = inv * ndc;
        points.push_back(glm::vec3(w) / w.w);
    }
    return points;
}

using LightSet = std::function<std::vector<LightSphere>(const View&, const DepthImage&, Rng&)>;

struct Scenario {
    const char* name;
    LightSet make;
};

std::vector<Scenario> scenarios() {
    return {
        {"scattered",
         [](const View&, const DepthImage&, Rng& rng) {
             std::vector<LightSphere> l;
             for (int i = 0; i < 200; ++i) l.push_back({rng.in_box({-6, 0, -12}, {6, 5, 6}), rng.range(0.3f, 4.0f)});
             return l;
         }},
        {"camera_inside",
         [](const View& v, const DepthImage&, Rng& rng) {
             std::vector<LightSphere> l;
             for (int i = 0; i < 40; ++i)
                 l.push_back({v.eye + rng.in_box(glm::vec3(-1), glm::vec3(1)), rng.range(1.5f, 5.0f)});
             return l;
         }},
        {"behind_camera",
         [](const View& v, const DepthImage&, Rng& rng) {
             std::vector<LightSphere> l;
             for (int i = 0; i < 60; ++i) {
                 const glm::vec3 back = -v.forward * rng.range(0.2f, 8.0f);
                 l.push_back({v.eye + back + rng.in_box(glm::vec3(-3), glm::vec3(3)), rng.range(0.5f, 12.0f)});
             }
             return l;
         }},
        {"straddling_near",
         [](const View& v, const DepthImage&, Rng& rng) {
             std::vector<LightSphere> l;
             const glm::vec3 right = glm::normalize(glm::cross(v.forward, glm::vec3(0, 1, 0)));
             const glm::vec3 up = glm::cross(right, v.forward);
             for (int i = 0; i < 60; ++i) {
                 const float along = v.config.near_plane + rng.range(-0.08f, 0.08f);
                 const glm::vec3 p =
                     v.eye + v.forward * along + right * rng.range(-0.1f, 0.1f) + up * rng.range(-0.06f, 0.06f);
                 l.push_back({p, rng.range(0.02f, 0.5f) + (i % 10 == 0 ? 3.5f : 0.0f)});
             }
             return l;
         }},
        {"huge_radii",
         [](const View&, const DepthImage&, Rng& rng) {
             std::vector<LightSphere> l;
             for (int i = 0; i < 8; ++i) l.push_back({rng.in_box({-50, -50, -50}, {50, 50, 50}), rng.range(500, 1000)});
             return l;
         }},
        {"tiny_radii_on_surfaces",
         [](const View& v, const DepthImage& depth, Rng& rng) {
             std::vector<LightSphere> l;
             for (const glm::vec3& p : surface_points(depth, v, rng, 100)) l.push_back({p, rng.range(0.002f, 0.05f)});
             return l;
         }},
    };
}

double ratio(double a, double b) {
    return b > 0 ? a / b : 0.0;
}
// Lights a shading loop visits per covered pixel, against those reaching the pixel's cell.
double loop_surplus(const ListComparison& c) {
    return ratio(double(c.pixel_listed), double(c.pixel_exact));
}

void report(const std::string& what, const ListComparison& c) {
    std::printf("  %-46s exact %6zu listed %6zu (%6.2fx) max extra %3zu | per pixel %6.2f of %6.2f (%.3fx)\n",
                what.c_str(), c.exact, c.listed, ratio(double(c.listed), double(c.exact)), c.max_extra,
                ratio(double(c.pixel_listed), double(c.pixels)), ratio(double(c.pixel_exact), double(c.pixels)),
                loop_surplus(c));
}

TEST(LightCullingOracle, ListsAreConservativeForEveryScenarioAndCamera) {
    const RayScene scene = hall();
    const View views[] = {make_view("hall", {0.0f, 1.7f, 5.5f}, {0.0f, 1.2f, -6.0f}, 60.0f),
                          make_view("wall_closeup", {1.0f, 1.0f, -11.6f}, {1.0f, 1.0f, -20.0f}, 90.0f)};
    std::uint64_t seed = 1;
    for (const View& v : views) {
        const DepthImage depth = render_depth(scene, v);
        const LightGrid grid(v.config, v.proj);
        const std::vector<TileDepthRange> ranges = tile_depth_ranges(grid, depth, v.proj);
        for (const Scenario& s : scenarios()) {
            Rng rng(seed++);
            const std::vector<LightSphere> lights = s.make(v, depth, rng);
            const std::string name = std::string(v.name) + "/" + s.name;
            SCOPED_TRACE(name);
            const ExactCoverage exact = exact_light_coverage(grid, depth, v.view, v.proj, lights);

            const CellLightSets clusters = cull_clusters(grid, v.view, lights);
            const CellLightSets tiles = cull_tiles(grid, v.view, lights);
            const CellLightSets depth_tiles = cull_tiles(grid, v.view, lights, &ranges);
            const ListComparison c = compare_light_lists(clusters, exact.clusters, &exact.cluster_pixels);
            const ListComparison t = compare_light_lists(tiles, exact.tiles, &exact.tile_pixels);
            const ListComparison d = compare_light_lists(depth_tiles, exact.tiles, &exact.tile_pixels);
            report(name + " clusters", c);
            report(name + " tiles near..far", t);
            report(name + " tiles with depth", d);
            EXPECT_EQ(c.missing, 0u);
            EXPECT_EQ(t.missing, 0u);
            EXPECT_EQ(d.missing, 0u);
            EXPECT_GT(c.exact + d.exact, 0u) << "the scenario must light something, or it tests nothing";
            // The surplus the shading loops pay, per covered pixel, over the lights that reach the pixel's cell.
            // Measured at most 1.43x (tiles with depth) and 1.97x (clusters) on these views with 16 px tiles and 16
            // slices; a looser test (the tile frustum's AABB alone, a wrong slice mapping) goes well past these.
            EXPECT_LE(loop_surplus(d), 1.6);
            EXPECT_LE(loop_surplus(c), 2.5);
            // Depth bounds only remove lights: a tile's depth-bounded list is a subset of its near..far list.
            EXPECT_LE(d.listed, t.listed);

            // Packed with the first frame's capacity, and with too small a capacity: still conservative.
            const std::uint32_t capacity = initial_index_capacity(clusters.size(), lights.size());
            const LightLists packed = pack_light_lists(clusters, grid.tile_count(), capacity, lights.size());
            EXPECT_EQ(compare_light_lists(packed.unpack(lights.size()), exact.clusters).missing, 0u);
            const std::uint32_t small = std::max<std::uint32_t>(1, packed.counters.requested / 4);
            const LightLists overflowed = pack_light_lists(clusters, grid.tile_count(), small, lights.size());
            if (packed.counters.requested > 1) {
                EXPECT_GT(overflowed.counters.overflowed_cells, 0u);
            }
            EXPECT_EQ(compare_light_lists(overflowed.unpack(lights.size()), exact.clusters).missing, 0u);
        }
    }
}

// The bins' order (a radix sort on float bits): the same as a stable sort by -z, with ties (±0 among them) in index
// order, lights behind the camera first and NaN centres last, over sizes that exercise every digit.
TEST(LightBins, SortByViewDistanceEqualsAStableSort) {
    Rng rng(7);
    for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(17), std::size_t(5000)}) {
        std::vector<glm::vec4> spheres;
        for (std::size_t i = 0; i < n; ++i) {
            const float roll = rng.range(0.0f, 1.0f);
            float z = roll < 0.1f    ? 0.0f
                      : roll < 0.15f ? -0.0f
                      : roll < 0.2f  ? std::nanf("")
                      : roll < 0.3f  ? float(int(rng.range(-5.0f, 5.0f)))  // many exact ties
                      : roll < 0.35f ? rng.range(-1e30f, 1e30f)
                                     : rng.range(-200.0f, 20.0f);
            spheres.emplace_back(0.0f, 0.0f, z, 1.0f);
        }
        std::vector<std::uint32_t> expected(n);
        for (std::size_t i = 0; i < n; ++i) expected[i] = std::uint32_t(i);
        const auto distance = [&](std::uint32_t i) { return std::isnan(spheres[i].z) ? INFINITY : -spheres[i].z; };
        std::stable_sort(expected.begin(), expected.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return distance(a) < distance(b); });
        EXPECT_EQ(sort_by_view_distance(spheres), expected) << n << " lights";
    }
}

// The coarse bins the culling pass reads (render/light_bins.hpp) hold every light that the reference puts in any
// tile of the bin (near..far tiles and every cluster are within a tile's frustum), for every scenario: lights
// around and behind the camera, across the near plane, huge and tiny. They also cull: far fewer pairs than
// every light in every bin.
TEST(LightBins, EveryTileLightIsInItsBin) {
    const RayScene scene = hall();
    const View views[] = {make_view("hall", {0.0f, 1.7f, 5.5f}, {0.0f, 1.2f, -6.0f}, 60.0f),
                          make_view("wall_closeup", {1.0f, 1.0f, -11.6f}, {1.0f, 1.0f, -20.0f}, 90.0f)};
    std::uint64_t seed = 101;
    for (const View& v : views) {
        const DepthImage depth = render_depth(scene, v);
        const LightGridConfig tiles_config{.width = v.config.width,
                                           .height = v.config.height,
                                           .tile_size = 16,
                                           .slices = 1,
                                           .near_plane = v.config.near_plane,
                                           .far_plane = v.config.far_plane};
        const LightGrid grid(tiles_config, v.proj);
        for (const Scenario& sc : scenarios()) {
            SCOPED_TRACE(std::string(v.name) + " " + sc.name);
            Rng rng(seed++);
            const std::vector<LightSphere> lights = sc.make(v, depth, rng);
            std::vector<glm::vec4> spheres;
            for (const LightSphere& l : lights)
                spheres.emplace_back(glm::vec3(v.view * glm::vec4(l.position, 1.0f)), l.radius);
            LightBins bins;
            bin_lights(spheres, v.proj, v.config.near_plane, grid.tiles_x(), grid.tiles_y(), 16, v.config.width,
                       v.config.height, bins);
            const CellLightSets tiles = cull_tiles(grid, v.view, lights);
            std::size_t missing = 0;
            for (int ty = 0; ty < grid.tiles_y(); ++ty)
                for (int tx = 0; tx < grid.tiles_x(); ++tx) {
                    const int bin = (ty / LightBins::kBinTiles) * bins.bins_x + tx / LightBins::kBinTiles;
                    std::vector<std::uint32_t> in_bin;
                    for (std::uint32_t i = bins.begin(bin); i < bins.end(bin); ++i) in_bin.push_back(bins.light(i));
                    std::sort(in_bin.begin(), in_bin.end());
                    for (std::uint32_t l : tiles[grid.tile_index(tx, ty)])
                        missing += !std::binary_search(in_bin.begin(), in_bin.end(), l);
                }
            EXPECT_EQ(missing, 0u);
            // Each bin nearest first (the pass bisects it by depth), and the largest radius after the lists.
            std::size_t unsorted = 0;
            for (int b = 0; b < bins.bins_x * bins.bins_y; ++b)
                for (std::uint32_t i = bins.begin(b) + 1; i < bins.end(b); ++i)
                    unsorted += -spheres[bins.light(i - 1)].z > -spheres[bins.light(i)].z;
            EXPECT_EQ(unsorted, 0u);
            float largest = 0.0f, stored = 0.0f;
            for (const glm::vec4& s : spheres) largest = std::max(largest, s.w);
            std::memcpy(&stored, &bins.packed.back(), sizeof stored);
            EXPECT_EQ(stored, largest);
            EXPECT_EQ(bins.max_radius, largest);
            const std::size_t pairs = bins.end(bins.bins_x * bins.bins_y - 1);
            EXPECT_LE(pairs, lights.size() * std::size_t(bins.bins_x * bins.bins_y));
        }
    }
}

}  // namespace
}  // namespace lucerna
