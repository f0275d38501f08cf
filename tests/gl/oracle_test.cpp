// The oracle mode (render/passes/oracle_lists_pass.hpp): exact per-pixel light lists built on the CPU. It shades the
// same lights as forward, so its picture equals forward's; its lists hold exactly the lights that reach each pixel
// (the bench's "exact/px"), which every GPU-culled mode's lists contain (their tested/px is at least as long); it
// builds them once for a still frame; and it refuses MSAA.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/light_coverage.hpp"
#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

constexpr int kW = 320, kH = 180;

Scene demo_with_lights(AssetCache& assets, int count) {
    Scene scene = make_demo_scene(assets);
    std::erase_if(scene.lights, [](const Light& l) { return l.local(); });
    add_random_point_lights(scene, count, 7);
    return scene;
}

RenderSettings mode_settings(const std::string& name) {
    RenderSettings s;
    apply_mode(render_mode(name), s);
    return s;
}

class Oracle : public GlTest {};

TEST_F(Oracle, PictureEqualsForwardWithManyLights) {
    const Scene scene = demo_with_lights(assets(), 256);
    const Image reference = render(scene, scene.camera, mode_settings("forward"), kW, kH);
    const Image oracle = render(scene, scene.camera, mode_settings("oracle"), kW, kH);
    expect_not_blank("oracle_forward", reference);
    expect_not_blank("oracle", oracle);
    EXPECT_IMAGES_CLOSE("oracle_vs_forward", reference, oracle, 2, 0.001);
    // Its plan: a depth pre-pass, the CPU lists, forward shading from them; no culling dispatch.
    std::vector<std::string> steps;
    for (const PlannedPass& step : renderer().last_plan().steps) steps.emplace_back(step.name());
    EXPECT_NE(std::find(steps.begin(), steps.end(), "depth-prepass"), steps.end());
    EXPECT_NE(std::find(steps.begin(), steps.end(), "oracle-lists"), steps.end());
    EXPECT_EQ(std::find(steps.begin(), steps.end(), "light-cull"), steps.end());
}

// The lists against an independent CPU count (render/light_coverage over the depth read back): the same lights per
// pixel on average (the lists' radius slack adds a few), and no culled mode tests fewer.
TEST_F(Oracle, ListsHoldExactlyTheLightsThatReachAndCulledListsContainThem) {
    const Scene scene = demo_with_lights(assets(), 512);
    render(scene, scene.camera, mode_settings("oracle"), kW, kH);
    const DepthImage depth{kW, kH, renderer().target().read_depth()};
    const double oracle = renderer().lights_tested_per_pixel(depth);
    const FrameStats stats = renderer().stats();

    std::vector<LightSphere> lights;
    for (const Light& l : scene.lights)
        if (l.local()) lights.push_back({l.position, l.radius});
    const glm::mat4 inv_view_proj = glm::inverse(scene.camera.projection(float(kW) / float(kH)) * scene.camera.view());
    const LightsPerPixel exact = lights_per_pixel(surface_from_depth(depth, inv_view_proj), lights);
    ASSERT_GT(exact.stats.average, 1.0);  // enough lights per pixel for the comparison to mean something
    EXPECT_GE(oracle, exact.stats.average * 0.999);
    EXPECT_LE(oracle, exact.stats.average * 1.01);
    EXPECT_GE(int(stats.light_list_max), exact.stats.max);
    EXPECT_EQ(stats.light_list_overflowed_cells, 0u);

    for (const char* name : {"tiled-forward", "clustered-forward", "tiled-deferred", "clustered-deferred"}) {
        render(scene, scene.camera, mode_settings(name), kW, kH);
        const double tested = renderer().lights_tested_per_pixel(depth);
        EXPECT_GE(tested, oracle * 0.99) << name;  // conservative lists: no light that reaches is missing
        EXPECT_GT(tested, 0.0) << name;
    }
}

TEST_F(Oracle, AStillFrameBuildsItsListsOnce) {
    Scene scene = demo_with_lights(assets(), 64);
    const RenderSettings s = mode_settings("oracle");
    render(scene, scene.camera, s, kW, kH);
    const int builds = renderer().oracle_lists_pass().builds();
    const Image first = render(scene, scene.camera, s, kW, kH);
    EXPECT_EQ(renderer().oracle_lists_pass().builds(), builds);  // same camera, lights and geometry
    for (Light& l : scene.lights)
        if (l.local()) {
            l.position.x += 0.25f;
            break;
        }
    const Image moved = render(scene, scene.camera, s, kW, kH);
    EXPECT_EQ(renderer().oracle_lists_pass().builds(), builds + 1);
    EXPECT_IMAGES_CLOSE("oracle_moved_light", render(scene, scene.camera, mode_settings("forward"), kW, kH), moved, 2,
                        0.001);
    expect_not_blank("oracle_still", first);
}

TEST_F(Oracle, IsSingleSampledOnly) {
    const Scene scene = demo_with_lights(assets(), 16);
    RenderSettings s = mode_settings("oracle");
    s.msaa = 4;
    EXPECT_THROW(render(scene, scene.camera, s, kW, kH), Error);
}

}  // namespace
}  // namespace lucerna::test
