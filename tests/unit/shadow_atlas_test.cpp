// Point and spot light shadows on the CPU (render/shadow_atlas.hpp, no GL): which lights are chosen (importance,
// K, ties), their faces' sizes and places in the atlas (no two tiles overlap, every tile inside its layer, the layers
// full), each face's projection (every point of the light's sphere lands inside the border of the face the shaders
// pick for it, a spot's cone inside its one face) and the visibility test of a face against the view.
#include "render/shadow_atlas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/light_shape.hpp"

namespace lucerna {
namespace {

Camera test_camera() {
    Camera c;
    c.eye = {0.0f, 2.0f, 8.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.fov_y_degrees = 50.0f;
    c.near_plane = 0.1f;
    c.far_plane = 100.0f;
    return c;
}

LocalShadowLight point(glm::vec3 p, float radius, float brightness = 1.0f) {
    return {.position = p, .radius = radius, .spot = ls_point_spot(), .brightness = brightness};
}

// The face the shaders pick for direction v from the light (common/shadows.glsl): its major axis.
int cube_face(glm::vec3 v) {
    const glm::vec3 a = glm::abs(v);
    const int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    return axis * 2 + (v[axis] < 0.0f ? 1 : 0);
}

TEST(ShadowAtlas, TheMostImportantLightsAreChosenAndTheRestLeftOut) {
    std::vector<LocalShadowLight> lights;
    for (int i = 0; i < 12; ++i) lights.push_back(point({float(i) - 6.0f, 1.0f, 0.0f}, 2.0f, 1.0f + float(i)));
    lights.push_back(point({0.0f, 1.0f, 40.0f}, 2.0f, 1000.0f));  // behind the camera: importance 0
    lights.push_back(point({0.0f, 1.0f, 0.0f}, 2.0f, 0.0f));      // black
    const LocalShadowPlan plan =
        plan_local_shadows(lights, test_camera(), 16.0f / 9.0f, {.lights = 8, .max_layers = 16});
    ASSERT_EQ(plan.lights.size(), 8u);
    EXPECT_EQ(light_importance(lights[12], test_camera(), 16.0f / 9.0f), 0.0f);
    for (std::size_t i = 1; i < plan.lights.size(); ++i)
        EXPECT_GE(plan.lights[i - 1].importance, plan.lights[i].importance);
    for (const ShadowedLight& s : plan.lights) {
        EXPECT_LT(s.light, 12) << "out of view or black: never shadowed";
        EXPECT_EQ(s.faces, 6);
    }
    EXPECT_EQ(plan.lights.front().size, 512) << "the first light gets the resolution asked for";
    // Equal importance: the lower index first, whatever else is in the list.
    std::vector<LocalShadowLight> twins{point({-1, 1, 0}, 2.0f), point({1, 1, 0}, 2.0f)};
    const LocalShadowPlan tie = plan_local_shadows(twins, test_camera(), 1.0f, {.lights = 1});
    ASSERT_EQ(tie.lights.size(), 1u);
    EXPECT_NEAR(light_importance(twins[0], test_camera(), 1.0f), light_importance(twins[1], test_camera(), 1.0f),
                1e-6f);
    EXPECT_EQ(tie.lights[0].light, 0);
    EXPECT_TRUE(plan_local_shadows(lights, test_camera(), 1.0f, {.lights = 0}).lights.empty());
}

TEST(ShadowAtlas, ABrighterOrLargerLightOnScreenIsMoreImportant) {
    const Camera camera = test_camera();
    const float near_light = light_importance(point({0, 1, 3}, 1.0f), camera, 1.0f);
    const float far_light = light_importance(point({0, 1, -20}, 1.0f), camera, 1.0f);
    EXPECT_GT(near_light, far_light);
    EXPECT_NEAR(light_importance(point({0, 1, 3}, 1.0f, 3.0f), camera, 1.0f), 3.0f * near_light, 1e-5f);
    EXPECT_FLOAT_EQ(light_importance(point(camera.eye, 1.0f, 2.0f), camera, 1.0f), 2.0f) << "around the camera";
    // Inverse-square lights: their brightness a quarter of their range away.
    EXPECT_NEAR(local_shadow_brightness(glm::vec3(16.0f), true, 4.0f), 16.0f, 1e-4f);
    EXPECT_NEAR(local_shadow_brightness(glm::vec3(1.0f), false, 4.0f), 1.0f, 1e-4f);
}

TEST(ShadowAtlas, TilesTileTheLayersWithoutOverlap) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> x(-4.0f, 4.0f), b(0.1f, 10.0f);
    std::vector<LocalShadowLight> lights;
    for (int i = 0; i < 40; ++i) {
        LocalShadowLight l = point({x(rng), 1.0f, x(rng) * 0.5f}, 1.0f + b(rng) * 0.2f, b(rng));
        if (i % 3 == 0) l.spot = spot_record({0, -1, 0.2f}, 0.3f, 0.6f);
        lights.push_back(l);
    }
    for (int k : {1, 8, 32}) {
        const LocalShadowSetup setup{.lights = k, .resolution = 512, .layer_size = 1024, .max_layers = 2};
        const LocalShadowPlan plan = plan_local_shadows(lights, test_camera(), 1.5f, setup);
        ASSERT_EQ(int(plan.lights.size()), k);
        EXPECT_LE(plan.layers, setup.max_layers);
        long long area = 0;
        for (std::size_t i = 0; i < plan.faces.size(); ++i) {
            const ShadowFace& f = plan.faces[i];
            EXPECT_GE(f.size, kMinShadowTile);
            EXPECT_EQ(f.size & (f.size - 1), 0) << "a power of two";
            EXPECT_EQ(f.origin.x % f.size, 0);
            EXPECT_EQ(f.origin.y % f.size, 0);
            EXPECT_LE(f.origin.x + f.size, setup.layer_size);
            EXPECT_LE(f.origin.y + f.size, setup.layer_size);
            EXPECT_LT(f.layer, plan.layers);
            area += (long long)f.size * f.size;
            for (std::size_t j = 0; j < i; ++j) {
                const ShadowFace& g = plan.faces[j];
                const bool apart = f.layer != g.layer || f.origin.x >= g.origin.x + g.size ||
                                   g.origin.x >= f.origin.x + f.size || f.origin.y >= g.origin.y + g.size ||
                                   g.origin.y >= f.origin.y + f.size;
                EXPECT_TRUE(apart) << "faces " << i << " and " << j;
            }
        }
        EXPECT_GT(area, (long long)(plan.layers - 1) * 1024 * 1024) << "no layer more than needed";
        for (const ShadowedLight& s : plan.lights) EXPECT_LE(s.size, plan.lights.front().size);
    }
}

TEST(ShadowAtlas, TooManyFacesAreHalvedUntilTheyFit) {
    std::vector<LocalShadowLight> lights;
    for (int i = 0; i < 8; ++i) lights.push_back(point({float(i) - 4.0f, 1.0f, 0.0f}, 3.0f));  // alike: all 512
    const LocalShadowPlan roomy = plan_local_shadows(lights, test_camera(), 1.0f, {.max_layers = 16});
    const LocalShadowPlan tight = plan_local_shadows(lights, test_camera(), 1.0f, {.max_layers = 1});
    ASSERT_EQ(roomy.lights.size(), 8u);
    ASSERT_EQ(tight.lights.size(), 8u);
    EXPECT_EQ(tight.layers, 1);
    EXPECT_GT(roomy.layers, 1);
    EXPECT_LT(tight.lights[0].size, roomy.lights[0].size);
}

TEST(ShadowAtlas, FacesAreNoFinerThanTheLightsDiscOnTheScreen) {
    const LocalShadowLight around = point(test_camera().eye, 3.0f);       // the whole screen
    const LocalShadowLight far_away = point({0.0f, 1.0f, -30.0f}, 1.0f);  // a few pixels
    const std::vector<LocalShadowLight> lights{around, far_away};
    const LocalShadowPlan big = plan_local_shadows(lights, test_camera(), 16.0f / 9.0f, {.screen_pixels = 1280 * 720});
    const LocalShadowPlan small = plan_local_shadows(lights, test_camera(), 16.0f / 9.0f, {.screen_pixels = 96 * 54});
    ASSERT_EQ(big.lights.size(), 2u);
    ASSERT_EQ(small.lights.size(), 2u);
    EXPECT_EQ(big.lights[0].size, 512) << "1280x720: the light around the camera gets all it asks";
    EXPECT_EQ(small.lights[0].size, 128) << "96x54: a disc of 81 pixels, up to a power of two";
    EXPECT_EQ(big.lights[1].size, kMinShadowTile);
    EXPECT_GT(big.lights[1].share, 0.0f);
    EXPECT_LT(big.lights[1].share, 0.01f);
}

TEST(ShadowAtlas, EveryPointOfAPointLightsSphereLandsInsideItsFacesBorder) {
    const LocalShadowLight light = point({0.5f, 1.0f, -0.5f}, 4.0f);
    const LocalShadowPlan plan = plan_local_shadows(std::span(&light, 1), test_camera(), 1.0f, {.resolution = 256});
    ASSERT_EQ(plan.lights.size(), 1u);
    ASSERT_EQ(plan.faces.size(), 6u);
    const float inner = 1.0f - 2.0f * float(kShadowFaceBorder) / float(plan.faces[0].size);  // of the NDC square
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), len(0.05f, 0.999f);
    for (int i = 0; i < 5000; ++i) {
        const glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-4f);
        const glm::vec3 p = light.position + d * len(rng) * light.radius;
        const ShadowFace& f = plan.faces[std::size_t(cube_face(p - light.position))];
        const glm::vec4 clip = f.view_proj * glm::vec4(p, 1.0f);
        ASSERT_GT(clip.w, 0.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        EXPECT_LE(std::abs(ndc.x), inner + 1e-4f) << i;
        EXPECT_LE(std::abs(ndc.y), inner + 1e-4f) << i;
        EXPECT_LT(ndc.z, 1.0f);
        EXPECT_GT(ndc.z, -1.0f);
    }
    // The world size of a texel one unit away: a face spans 2 x tan(45 degrees) over its inner texels.
    EXPECT_NEAR(plan.lights[0].texel_scale * float(plan.faces[0].size - 2 * kShadowFaceBorder), 2.0f, 1e-4f);
}

TEST(ShadowAtlas, ASpotHasOneFaceHoldingItsCone) {
    LocalShadowLight light = point({0.0f, 3.0f, 0.0f}, 6.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    light.spot = spot_record(axis, 0.4f, 0.7f);  // radians
    const LocalShadowPlan plan = plan_local_shadows(std::span(&light, 1), test_camera(), 1.0f, {.resolution = 256});
    ASSERT_EQ(plan.faces.size(), 1u);
    const float inner = 1.0f - 2.0f * float(kShadowFaceBorder) / float(plan.faces[0].size);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), len(0.05f, 0.999f);
    int inside = 0;
    for (int i = 0; i < 20000 && inside < 2000; ++i) {
        const glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-4f);
        if (ls_spot_attenuation(light.spot, -d) <= 0.0f) continue;  // outside the cone: unlit, never sampled
        ++inside;
        const glm::vec4 clip = plan.faces[0].view_proj * glm::vec4(light.position + d * len(rng) * light.radius, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        EXPECT_LE(std::abs(ndc.x), inner + 1e-4f);
        EXPECT_LE(std::abs(ndc.y), inner + 1e-4f);
    }
    EXPECT_GT(inside, 500);
    // Wider than 60 degrees from the axis: a cube, as a point light.
    light.spot = spot_record(axis, 0.5f, 1.2f);
    EXPECT_EQ(plan_local_shadows(std::span(&light, 1), test_camera(), 1.0f, {}).faces.size(), 6u);
}

TEST(ShadowAtlas, AFaceIsVisibleUnlessItsFrustumIsWhollyOutsideTheView) {
    const Camera camera = test_camera();
    const auto planes = frustum_planes(camera.projection(1.0f) * camera.view());
    // A light just in front of the camera: the face looking away from the scene (+Z, towards and past the camera) is
    // seen only if it reaches into the view; the one looking at the scene (-Z) always is.
    const LocalShadowLight light = point({0.0f, 2.0f, 14.0f}, 3.0f);  // 6 units behind the camera
    const LocalShadowPlan plan = plan_local_shadows(std::span(&light, 1), camera, 1.0f, {});
    // Behind the camera the light's sphere is out of view: importance 0, no plan. Test the faces directly.
    EXPECT_TRUE(plan.lights.empty());
    const LocalShadowLight seen = point({0.0f, 2.0f, 7.0f}, 3.0f);  // 1 unit in front, its sphere around the camera
    const LocalShadowPlan near_plan = plan_local_shadows(std::span(&seen, 1), camera, 1.0f, {});
    ASSERT_EQ(near_plan.faces.size(), 6u);
    EXPECT_TRUE(face_visible(near_plan.faces[5], planes, 0.0f)) << "-Z looks at the scene";
    // A light far to the side: the face turned away from the view (+X) cannot be seen, the one facing it (-X) can.
    const LocalShadowLight side = point({9.0f, 1.0f, 0.0f}, 6.0f);
    const LocalShadowPlan side_plan = plan_local_shadows(std::span(&side, 1), camera, 1.0f, {});
    ASSERT_EQ(side_plan.faces.size(), 6u);
    EXPECT_FALSE(face_visible(side_plan.faces[0], planes, 0.0f));
    EXPECT_TRUE(face_visible(side_plan.faces[1], planes, 0.0f));
}

}  // namespace
}  // namespace lucerna
