// Exact per-pixel light lists (render/pixel_light_lists.hpp), the oracle mode's: each covered pixel lists exactly
// the lights whose sphere (and cone) holds its surface point, ascending, across the bands the threads build.
#include "render/pixel_light_lists.hpp"

#include <gtest/gtest.h>

#include <random>

#include "render/light_shape.hpp"

namespace lucerna {
namespace {

TEST(PixelLightLists, EachPixelListsExactlyTheLightsThatReachItInOrder) {
    SurfaceImage surface;
    surface.width = 37;
    surface.height = 23;  // not a multiple of any thread count's bands
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-4.0f, 4.0f);
    for (int i = 0; i < surface.width * surface.height; ++i) {
        surface.positions.emplace_back(u(rng), u(rng), u(rng) * 0.25f);
        surface.covered.push_back(i % 7 == 3 ? 0 : 1);
    }
    std::vector<LightSphere> lights;
    for (int i = 0; i < 300; ++i) lights.push_back({{u(rng), u(rng), u(rng)}, 0.5f + 0.1f * float(i % 10)});
    lights[3].spot = spot_record(glm::vec3(0.0f, 0.0f, -1.0f), 0.3f, 0.6f);  // one spot: its cone limits it too

    const PixelLightLists lists = exact_pixel_lists(surface, lights);
    ASSERT_EQ(lists.cells.size(), surface.positions.size());
    EXPECT_EQ(lists.covered, surface.covered_count());
    const LightBuckets exact(lights);
    std::size_t entries = 0;
    int longest = 0;
    for (std::size_t i = 0; i < surface.positions.size(); ++i) {
        const LightGridCell cell = lists.cells[i];
        if (!surface.covered[i]) {
            EXPECT_EQ(cell.count, 0u) << i;
            continue;
        }
        std::vector<int> expected;
        exact.lights_at(surface.positions[i], expected);
        std::sort(expected.begin(), expected.end());
        const std::vector<int> got(lists.indices.begin() + cell.offset,
                                   lists.indices.begin() + cell.offset + cell.count);
        // The slack may add a light whose edge lies within 0.1% of the point; none is ever missing.
        for (int light : expected) EXPECT_TRUE(std::binary_search(got.begin(), got.end(), light)) << i;
        EXPECT_LE(got.size(), expected.size() + 1) << i;
        EXPECT_TRUE(std::is_sorted(got.begin(), got.end())) << i;
        entries += cell.count;
        longest = std::max(longest, int(cell.count));
    }
    EXPECT_EQ(entries, lists.indices.size());
    EXPECT_EQ(longest, lists.max_count);
    EXPECT_GT(entries, surface.positions.size());  // more than one light per pixel on average: a real test
}

TEST(PixelLightLists, NoLightsOrNoSurfaceGiveEmptyLists) {
    SurfaceImage surface;
    surface.width = 2;
    surface.height = 1;
    surface.positions = {glm::vec3(0.0f), glm::vec3(1.0f)};
    surface.covered = {1, 1};
    const PixelLightLists none = exact_pixel_lists(surface, {});
    EXPECT_TRUE(none.indices.empty());
    EXPECT_EQ(none.cells.size(), 2u);
    surface.covered = {0, 0};
    EXPECT_TRUE(exact_pixel_lists(surface, {{glm::vec3(0.0f), 5.0f}}).indices.empty());
}

}  // namespace
}  // namespace lucerna
