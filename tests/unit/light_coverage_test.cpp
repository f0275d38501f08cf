// render/light_coverage, the CPU reference for light culling: position reconstruction inverts the projection,
// the grid gives exactly what a brute-force loop over every light gives (radii from tiny to larger than the scene),
// and a rectangle's light set is the union of its pixels' sets.
#include "render/light_coverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <set>

namespace lucerna {
namespace {

constexpr int kWidth = 48, kHeight = 32;

glm::mat4 view_proj() {
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), float(kWidth) / float(kHeight), 0.1f, 100.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(1.0f, 2.0f, 6.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    return proj * view;
}

// Window coordinates and depth of a world point, as GL computes them (viewport 0,0,w,h; depth range [0, 1]).
glm::vec3 project(const glm::mat4& vp, glm::vec3 p) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * kWidth, (ndc.y * 0.5f + 0.5f) * kHeight, ndc.z * 0.5f + 0.5f};
}

// A depth image of the plane y = 0 seen by view_proj(), computed by intersecting each pixel's ray with the plane
// (independently of reconstruct_position); pixels whose ray misses the plane keep the clear value 1.
std::vector<float> plane_depth(const glm::mat4& vp) {
    const glm::mat4 inv = glm::inverse(vp);
    std::vector<float> depth(std::size_t(kWidth * kHeight), 1.0f);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec2 ndc((x + 0.5f) / kWidth * 2 - 1, (y + 0.5f) / kHeight * 2 - 1);
            glm::vec4 a = inv * glm::vec4(ndc, -1, 1), b = inv * glm::vec4(ndc, 1, 1);
            const glm::vec3 near = glm::vec3(a) / a.w, far = glm::vec3(b) / b.w;
            if (near.y * far.y >= 0) continue;  // does not cross y = 0 between the planes
            const glm::vec3 hit = near + (far - near) * (near.y / (near.y - far.y));
            if (std::abs(hit.x) > 3.0f || std::abs(hit.z) > 3.0f) continue;  // a 6 x 6 floor, background around it
            depth[std::size_t(y * kWidth + x)] = project(vp, hit).z;
        }
    return depth;
}

std::vector<LightSphere> random_lights(unsigned seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-4.0f, 4.0f);
    std::uniform_real_distribution<float> log_radius(-3.0f, 1.2f);  // 0.001 to 16: tiny to covering everything
    std::vector<LightSphere> lights;
    for (int i = 0; i < count; ++i)
        lights.push_back({{pos(rng), pos(rng) * 0.5f, pos(rng)}, std::pow(10.0f, log_radius(rng))});
    lights.push_back({{0.0f, 0.0f, 6.5f}, 0.8f});   // around the camera (behind the near plane too)
    lights.push_back({{0.0f, 3.0f, 12.0f}, 2.0f});  // behind the camera: reaches nothing visible
    return lights;
}

std::vector<int> brute_force(const std::vector<LightSphere>& lights, glm::vec3 p) {
    std::vector<int> out;
    for (std::size_t i = 0; i < lights.size(); ++i)
        if (glm::distance(lights[i].position, p) < lights[i].radius) out.push_back(int(i));
    return out;
}

TEST(LightCoverage, ReconstructPositionInvertsTheProjection) {
    const glm::mat4 vp = view_proj();
    for (const glm::vec3 p : {glm::vec3(0.0f), glm::vec3(1.5f, -0.5f, 2.0f), glm::vec3(-2.0f, 1.0f, -3.0f)}) {
        const glm::vec3 w = project(vp, p);
        const glm::vec3 back = reconstruct_position({w.x, w.y}, w.z, {kWidth, kHeight}, glm::inverse(vp));
        EXPECT_NEAR(glm::distance(back, p), 0.0f, 2e-3f) << p.x << "," << p.y << "," << p.z;
    }
}

TEST(LightCoverage, SurfaceFromDepthKeepsCoverageAndRebuildsThePlane) {
    const glm::mat4 vp = view_proj();
    const std::vector<float> depth = plane_depth(vp);
    const SurfaceImage surface = surface_from_depth({kWidth, kHeight, depth}, glm::inverse(vp));
    ASSERT_EQ(surface.positions.size(), depth.size());
    const std::size_t expected = std::size_t(std::count_if(depth.begin(), depth.end(), [](float d) { return d < 1; }));
    EXPECT_EQ(surface.covered_count(), expected);
    EXPECT_GT(expected, depth.size() / 8);  // the floor fills a good part of the view (about a fifth)...
    EXPECT_LT(expected, depth.size());      // ...and there is background
    for (std::size_t i = 0; i < depth.size(); ++i) {
        EXPECT_EQ(surface.covered[i], depth[i] < 1.0f ? 1 : 0) << i;
        if (surface.covered[i]) {
            EXPECT_NEAR(surface.positions[i].y, 0.0f, 5e-3f) << i;  // on the plane
        }
    }
    EXPECT_EQ(surface.covered_positions().size(), expected);
    // Too short a depth buffer: nothing covered rather than a read past its end.
    EXPECT_EQ(surface_from_depth({kWidth, kHeight, {0.5f}}, glm::inverse(vp)).covered_count(), 0u);
}

TEST(LightCoverage, GridEqualsBruteForceForEveryRadius) {
    const std::vector<LightSphere> lights = random_lights(7, 300);
    const LightBuckets grid(lights);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> pos(-6.0f, 6.0f);  // also outside the lights' bounds
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p(pos(rng), pos(rng), pos(rng));
        const std::vector<int> expected = brute_force(lights, p);
        std::vector<int> found;
        grid.lights_at(p, found);
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, expected) << "at " << p.x << "," << p.y << "," << p.z;
        ASSERT_EQ(grid.count_at(p), int(expected.size()));
    }
}

TEST(LightCoverage, DistanceEqualToTheRadiusDoesNotReach) {
    const LightBuckets grid({{{0, 0, 0}, 2.0f}, {{10, 0, 0}, 1.0f}});
    EXPECT_EQ(grid.count_at({2.0f, 0, 0}), 0);  // as the shaders' cut-off: distance < radius
    EXPECT_EQ(grid.count_at({1.999f, 0, 0}), 1);
    EXPECT_EQ(grid.count_at({9.5f, 0, 0}), 1);
    EXPECT_EQ(LightBuckets({}).count_at({0, 0, 0}), 0);
}

TEST(LightCoverage, LightsPerPixelCountsEveryCoveredPixelExactly) {
    const glm::mat4 vp = view_proj();
    const SurfaceImage surface = surface_from_depth({kWidth, kHeight, plane_depth(vp)}, glm::inverse(vp));
    const std::vector<LightSphere> lights = random_lights(3, 120);
    const LightsPerPixel counts = lights_per_pixel(surface, lights);
    ASSERT_EQ(counts.counts.size(), surface.positions.size());
    long total = 0;
    int most = 0;
    for (std::size_t i = 0; i < surface.positions.size(); ++i) {
        const int expected = surface.covered[i] ? int(brute_force(lights, surface.positions[i]).size()) : 0;
        ASSERT_EQ(counts.counts[i], expected) << "pixel " << i;
        total += expected;
        most = std::max(most, expected);
    }
    EXPECT_EQ(counts.stats.pixels, surface.covered_count());
    EXPECT_DOUBLE_EQ(counts.stats.average, double(total) / double(surface.covered_count()));
    EXPECT_EQ(counts.stats.max, most);
    EXPECT_GT(most, 0);
    // count_lights over the covered positions gives the same summary.
    const CoverageStats flat = count_lights(surface.covered_positions(), lights);
    EXPECT_EQ(flat.pixels, counts.stats.pixels);
    EXPECT_DOUBLE_EQ(flat.average, counts.stats.average);
    EXPECT_EQ(flat.max, counts.stats.max);
}

TEST(LightCoverage, OneLightOnTheFloorCoversItsDisc) {
    // Orthographic, straight down onto y = 0: each pixel is 0.25 x 0.25 world units; a light of radius 2 at the
    // floor's centre reaches the pixels whose centre lies within 2, about pi * 4 / 0.0625 ~ 201 of them.
    const int w = 64, h = 64;
    const glm::mat4 proj = glm::ortho(-8.0f, 8.0f, -8.0f, 8.0f, 0.1f, 20.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    const glm::mat4 vp = proj * view;
    const float floor_depth = (vp * glm::vec4(0, 0, 0, 1)).z * 0.5f + 0.5f;  // w = 1 for orthographic
    const SurfaceImage surface =
        surface_from_depth({w, h, std::vector<float>(std::size_t(w * h), floor_depth)}, glm::inverse(vp));
    const LightsPerPixel counts = lights_per_pixel(surface, {{{0, 0, 0}, 2.0f}});
    long reached = 0;
    for (int c : counts.counts) reached += c;
    EXPECT_NEAR(double(reached), 3.14159 * 4.0 / 0.0625, 12.0);
    EXPECT_EQ(counts.stats.max, 1);
}

TEST(LightCoverage, RectangleGetsTheUnionOfItsPixelsLights) {
    const glm::mat4 vp = view_proj();
    const SurfaceImage surface = surface_from_depth({kWidth, kHeight, plane_depth(vp)}, glm::inverse(vp));
    const std::vector<LightSphere> lights = random_lights(5, 200);
    const LightBuckets grid(lights);
    const int tile = 16;
    std::set<int> all;
    for (int ty = 0; ty < kHeight; ty += tile)
        for (int tx = 0; tx < kWidth; tx += tile) {
            std::set<int> expected;
            for (int y = ty; y < ty + tile; ++y)
                for (int x = tx; x < tx + tile; ++x) {
                    const std::size_t i = surface.index(x, y);
                    if (!surface.covered[i]) continue;
                    for (int l : brute_force(lights, surface.positions[i])) expected.insert(l);
                }
            const std::vector<int> found = lights_reaching_rect(surface, grid, {tx, ty, tile, tile});
            EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
            EXPECT_EQ(std::set<int>(found.begin(), found.end()), expected) << "tile " << tx << "," << ty;
            EXPECT_EQ(found.size(), expected.size()) << "no duplicates";
            all.insert(found.begin(), found.end());
        }
    EXPECT_FALSE(all.empty());
    EXPECT_EQ(all.count(int(lights.size()) - 1), 0u) << "the light behind the camera reaches no visible pixel";
    // Rectangles are clipped to the image: the whole image as one oversized rectangle is the union of the tiles.
    const std::vector<int> whole = lights_reaching_rect(surface, grid, {-5, -5, kWidth + 10, kHeight + 10});
    EXPECT_EQ(std::set<int>(whole.begin(), whole.end()), all);
    EXPECT_TRUE(lights_reaching_rect(surface, grid, {kWidth, 0, 8, 8}).empty());  // entirely outside
}

}  // namespace
}  // namespace lucerna
