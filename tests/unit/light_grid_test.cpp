// Light-grid geometry (common/light_grid_geometry.h through render/light_grid.hpp): slices against a direct
// computation, cell bounds containing their pixels, the sphere test against sampled points, list sizing and the
// overflow policy of the CPU oracle.
#include "render/light_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "support/light_oracle.hpp"

namespace lucerna {
namespace {

// Small deterministic generator (the standard distributions differ between library implementations).
struct Rng {
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    float next() {  // [0, 1)
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return float(state >> 40) / float(1ull << 24);
    }
    float range(float a, float b) { return a + (b - a) * next(); }
};

LightGridConfig config_of(int w, int h, int tile, int slices, float n, float f) {
    return {.width = w, .height = h, .tile_size = tile, .slices = slices, .near_plane = n, .far_plane = f};
}

// View-space point of pixel coordinate (px, py) (any real position inside the viewport) at view distance z.
// The view-space point at view distance z through pixel position (px, py): on the eye's ray, or (orthographic,
// w_clip = 1) straight behind the pixel's near-plane point.
glm::vec3 view_point(const glm::mat4& proj, int w, int h, float px, float py, float z) {
    const glm::vec4 q = glm::inverse(proj) * glm::vec4(px / float(w) * 2 - 1, py / float(h) * 2 - 1, -1, 1);
    const glm::vec3 p = glm::vec3(q) / q.w;
    if (proj[3][3] == 1.0f) return glm::vec3(p.x, p.y, -z);
    return p / -p.z * z;
}

TEST(LightGrid, CountsTilesAndCellsWithPartialEdgeTiles) {
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 100.0f / 50.0f, 0.1f, 50.0f);
    const LightGrid grid(config_of(100, 50, 16, 8, 0.1f, 50.0f), proj);
    EXPECT_EQ(grid.tiles_x(), 7);
    EXPECT_EQ(grid.tiles_y(), 4);
    EXPECT_EQ(grid.tile_count(), 28u);
    EXPECT_EQ(grid.cell_count(), 224u);
    EXPECT_EQ(grid.cell_index(6, 3, 7), 223u);
    EXPECT_EQ(grid.tile_of_pixel(99, 49), glm::ivec2(6, 3));
    EXPECT_EQ(grid.tile_of_pixel(15, 16), glm::ivec2(0, 1));
}

// The slices against an independent computation: z_k = near * (far / near)^(k / S) in double. slice_start(k) is
// z_k, and slice_of (the formula the shaders run, from the uniforms' scale and bias) puts points just above a
// boundary in the slice it starts and points just below it in the slice before.
TEST(LightGrid, SlicesAreExponential) {
    const float n = 0.05f, f = 40.0f;
    const int slices = 16;
    const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, n, f);
    const LightGrid grid(config_of(320, 180, 16, slices, n, f), proj);
    const LightGridUniforms u = grid.uniforms(123);
    EXPECT_EQ(u.dims, glm::uvec4(20, 12, 16, 16));
    EXPECT_EQ(u.counts.x, 123u);
    EXPECT_EQ(u.counts.y, grid.cell_count());
    const auto boundary = [&](int k) { return double(n) * std::pow(double(f) / double(n), double(k) / slices); };
    for (int k = 0; k <= slices; ++k) {
        const double z = boundary(k);
        EXPECT_NEAR(grid.slice_start(k), z, 1e-6 * z) << k;
        if (k > 0) {
            EXPECT_EQ(grid.slice_of(float(z * (1.0 - 1e-4))), k - 1) << "just below boundary " << k;
        }
        if (k < slices) {
            EXPECT_EQ(grid.slice_of(float(z * (1.0 + 1e-4))), k) << "just above boundary " << k;
            EXPECT_EQ(grid.slice_of(float(std::sqrt(z * boundary(k + 1)))), k) << "middle of slice " << k;
        }
    }
    EXPECT_EQ(grid.slice_of(0.0f), 0);
    EXPECT_EQ(grid.slice_of(n * 0.5f), 0);
    EXPECT_EQ(grid.slice_of(std::nanf("")), 0);
    EXPECT_EQ(grid.slice_of(f * 2.0f), slices - 1);
}

TEST(LightGrid, RejectsBadConfigurationsWithAMessage) {
    const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 10.0f);
    auto message = [&](const LightGridConfig& c, const glm::mat4& p) {
        try {
            LightGrid grid(c, p);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(config_of(0, 10, 16, 4, 0.1f, 10), proj).find("viewport 0x10"), std::string::npos);
    EXPECT_NE(message(config_of(10, 10, 0, 4, 0.1f, 10), proj).find("tile size 0"), std::string::npos);
    EXPECT_NE(message(config_of(10, 10, 16, 0, 0.1f, 10), proj).find("slice count 0"), std::string::npos);
    EXPECT_NE(message(config_of(10, 10, 16, 4, 1.0f, 0.5f), proj).find("near < far"), std::string::npos);
    glm::mat4 neither = proj;
    neither[2][3] = 0.5f;  // w from +z: no camera we draw with
    EXPECT_NE(message(config_of(10, 10, 16, 4, 0.1f, 10), neither).find("neither perspective nor orthographic"),
              std::string::npos);
    EXPECT_EQ(message(config_of(10, 10, 16, 4, 0.1f, 10), glm::ortho(-1.f, 1.f, -1.f, 1.f, 0.1f, 10.f)), "no error");
}

// Every point of a cell (any sub-pixel position of the tile, any distance in the slice) is inside its bounds: a
// radius-0 sphere there passes the test. Also for an off-centre frustum and a tile size that does not divide the
// viewport.
TEST(LightGrid, CellBoundsContainEveryPointOfTheirCell) {
    const int w = 203, h = 117;
    const glm::mat4 projs[] = {glm::perspective(glm::radians(70.0f), float(w) / float(h), 0.1f, 80.0f),
                               glm::frustum(-0.02f, 0.09f, -0.03f, 0.05f, 0.1f, 80.0f),
                               glm::ortho(-7.0f, 5.0f, -2.0f, 4.5f, 0.1f, 80.0f)};  // off-centre orthographic
    for (const glm::mat4& proj : projs) {
        const LightGrid grid(config_of(w, h, 16, 12, 0.1f, 80.0f), proj);
        Rng rng(7);
        for (int i = 0; i < 20000; ++i) {
            const float px = rng.range(0.0f, float(w)), py = rng.range(0.0f, float(h));
            const int k = int(rng.range(0.0f, 12.0f));
            const float z = rng.range(grid.slice_start(k), grid.slice_start(k + 1));
            const glm::ivec2 t = grid.tile_of_pixel(std::min(int(px), w - 1), std::min(int(py), h - 1));
            const glm::vec3 p = view_point(proj, w, h, px, py, z);
            ASSERT_TRUE(sphere_overlaps_cell(p, 0.0f, grid.cluster_bounds(t.x, t.y, k)))
                << "pixel " << px << "," << py << " z " << z << " slice " << k;
        }
    }
}

// Conservativeness of the test itself: a sphere that contains any sampled point of a cell passes; spheres clearly
// outside the cell (beside it, behind the eye, past its far end) do not.
TEST(LightGrid, SphereTestKeepsEverySphereTouchingTheCellAndRejectsDistantOnes) {
    const int w = 64, h = 64;
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 20.0f);
    const LightGrid grid(config_of(w, h, 16, 4, 0.1f, 20.0f), proj);
    Rng rng(11);
    int touching = 0;
    for (int i = 0; i < 3000; ++i) {
        const int tx = int(rng.range(0, 4)), ty = int(rng.range(0, 4)), k = int(rng.range(0, 4));
        const CellBounds cell = grid.cluster_bounds(tx, ty, k);
        const glm::vec3 c(rng.range(-8, 8), rng.range(-8, 8), rng.range(-22, 3));
        const float r = rng.range(0.01f, 4.0f);
        bool reaches = false;
        for (int s = 0; s < 400 && !reaches; ++s) {
            const float z = rng.range(grid.slice_start(k), grid.slice_start(k + 1));
            const glm::vec3 p =
                view_point(proj, w, h, float(tx * 16) + rng.range(0, 16), float(ty * 16) + rng.range(0, 16), z);
            reaches = glm::distance(p, c) < r;
        }
        touching += reaches;
        if (reaches) {
            ASSERT_TRUE(sphere_overlaps_cell(c, r, cell)) << "sphere " << i;
        }
    }
    EXPECT_GT(touching, 50);  // the sample exercised the interesting case

    const CellBounds centre_cell = grid.cluster_bounds(1, 1, 2);              // slice 2: z in [1.41, 5.32)
    EXPECT_FALSE(sphere_overlaps_cell({0, 0, 1.0f}, 0.5f, centre_cell));      // behind the eye
    EXPECT_FALSE(sphere_overlaps_cell({0, 0, -15.0f}, 1.0f, centre_cell));    // past the slice
    EXPECT_FALSE(sphere_overlaps_cell({3.0f, 0, -4.0f}, 0.5f, centre_cell));  // beside the tile
    EXPECT_TRUE(sphere_overlaps_cell({0, 0, 1.0f}, 50.0f, centre_cell));      // a huge light behind the eye
}

TEST(LightListSizing, InitialCapacityAndGrowth) {
    EXPECT_EQ(initial_index_capacity(1000, 4), 4000u);
    EXPECT_EQ(initial_index_capacity(1000, 4096), 1000u * light_grid::kInitialEntriesPerCell);
    EXPECT_EQ(initial_index_capacity(1000, 0), 1u);
    EXPECT_EQ(grown_index_capacity(900, 1000, 1000, 64), 1000u);     // fitted: unchanged
    EXPECT_EQ(grown_index_capacity(1500, 1000, 1000, 64), 2048u);    // next power of two
    EXPECT_EQ(grown_index_capacity(60000, 1000, 1000, 64), 64000u);  // no more than cells * lights
    EXPECT_EQ(grown_index_capacity(std::uint64_t(1) << 40, 1000, std::size_t(1) << 20, std::size_t(1) << 20),
              light_grid::kMaxIndexCapacity);
}

// The pass's overflow policy (one reservation per tile, all slices of a tile at once): a tile whose lists do not
// fit falls back to every light in each of its non-empty cells (counted), never to a shorter list; after growing to
// the requested size, the next frame fits and the packed lists equal the input. Two tiles, two slices: cell
// index = slice * 2 + tile.
TEST(LightListSizing, OverflowFallsBackToAllLightsAndGrowthFits) {
    const std::size_t light_count = 10, tiles = 2;
    const CellLightSets lists = {{0, 1, 2}, {3, 4, 5, 6, 7}, {}, {1, 2, 3, 4}};  // tile 0: 3 + 0, tile 1: 5 + 4
    const LightLists small = pack_light_lists(lists, tiles, 6, light_count);
    EXPECT_EQ(small.counters.requested, 12u);
    EXPECT_EQ(small.counters.max_cell_count, 5u);
    EXPECT_EQ(small.counters.overflowed_cells, 2u);  // tile 1's two cells: 3 + 9 entries pass 6
    EXPECT_EQ(small.cells[0], (LightGridCell{0, 3}));
    EXPECT_EQ(small.cells[2], (LightGridCell{0, 0}));  // empty cell of a fitted tile
    EXPECT_EQ(small.cells[1], (LightGridCell{light_grid::kAllLights, 10}));
    EXPECT_EQ(small.cells[3], (LightGridCell{light_grid::kAllLights, 10}));
    EXPECT_EQ(small.lights_of(1, light_count).size(), light_count);
    const ListComparison c = compare_light_lists(small.unpack(light_count), lists);
    EXPECT_EQ(c.missing, 0u);
    EXPECT_GT(c.extra, 0u);
    // Tile 1 first (the GPU's work groups run in any order): it fits, tile 0 does not.
    const std::size_t order[] = {1, 0};
    const LightLists other = pack_light_lists(lists, tiles, 9, light_count, order);
    EXPECT_EQ(other.cells[1], (LightGridCell{0, 5}));
    EXPECT_EQ(other.cells[3], (LightGridCell{5, 4}));
    EXPECT_EQ(other.cells[0], (LightGridCell{light_grid::kAllLights, 10}));
    EXPECT_EQ(other.counters.overflowed_cells, 1u);

    const std::uint32_t grown = grown_index_capacity(small.counters.requested, 6, lists.size(), light_count);
    EXPECT_GE(grown, small.counters.requested);
    const LightLists fits = pack_light_lists(lists, tiles, grown, light_count);
    EXPECT_EQ(fits.counters.overflowed_cells, 0u);
    EXPECT_EQ(fits.unpack(light_count), lists);
}

}  // namespace
}  // namespace lucerna
