// The cascade math of render/shadow_cascades.hpp (no GL): the practical split scheme, every slice of the view inside
// its cascade, a cascade's size independent of where the camera looks, and texel snapping (a camera moved by less
// than a texel moves the shadow map by whole texels only, so the shadow mask does not shimmer).
#include "render/shadow_cascades.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lucerna {
namespace {

// Inside the scene's bounds: the splits start at the near plane (from outside they start where the scene does, which
// depends on the view direction).
Camera test_camera() {
    Camera c;
    c.eye = {0.0f, 2.0f, 6.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.fov_y_degrees = 45.0f;
    c.near_plane = 0.1f;
    c.far_plane = 100.0f;
    return c;
}

const Bounds kScene{{-8.0f, -1.0f, -8.0f}, {8.0f, 4.0f, 8.0f}};
const glm::vec3 kToLight = glm::normalize(glm::vec3(0.4f, 1.0f, 0.3f));

TEST(ShadowCascades, PracticalSplitsBlendUniformAndLogarithmic) {
    const auto uniform = cascade_splits(1.0f, 9.0f, 4, 0.0f);
    EXPECT_FLOAT_EQ(uniform[0], 3.0f);
    EXPECT_FLOAT_EQ(uniform[1], 5.0f);
    EXPECT_FLOAT_EQ(uniform[3], 9.0f);
    const auto logarithmic = cascade_splits(1.0f, 81.0f, 4, 1.0f);
    EXPECT_NEAR(logarithmic[0], 3.0f, 1e-4f);
    EXPECT_NEAR(logarithmic[1], 9.0f, 1e-4f);
    EXPECT_NEAR(logarithmic[2], 27.0f, 1e-3f);
    EXPECT_FLOAT_EQ(logarithmic[3], 81.0f);
    const auto two = cascade_splits(0.5f, 40.0f, 2, 0.5f);
    EXPECT_FLOAT_EQ(two[1], 40.0f);
    EXPECT_FLOAT_EQ(two[3], 40.0f);  // unused entries hold the end
}

TEST(ShadowCascades, EverySliceCornerIsInsideItsCascade) {
    const Camera camera = test_camera();
    const float aspect = 16.0f / 9.0f;
    const auto cascades = fit_cascades(camera, aspect, kToLight, kScene, {.count = 4, .resolution = 1024});
    const glm::mat4 inv = glm::inverse(camera.projection(aspect) * camera.view());
    const glm::vec3 forward = camera.forward();
    float previous_far = camera.near_plane;
    for (int i = 0; i < 4; ++i) {
        const ShadowCascade& c = cascades[std::size_t(i)];
        EXPECT_FLOAT_EQ(c.split_near, previous_far);
        EXPECT_GT(c.split_far, c.split_near);
        previous_far = c.split_far;
        // The slice's 8 corners: through the NDC corners, scaled to the slice's view distances.
        for (float ndc_x : {-1.0f, 1.0f})
            for (float ndc_y : {-1.0f, 1.0f}) {
                const glm::vec4 far_point = inv * glm::vec4(ndc_x, ndc_y, 1.0f, 1.0f);
                const glm::vec3 dir = glm::vec3(far_point) / far_point.w - camera.eye;
                for (float d : {c.split_near, c.split_far}) {
                    const glm::vec3 p = camera.eye + dir * (d / glm::dot(dir, forward));
                    const glm::vec4 q = c.view_proj * glm::vec4(p, 1.0f);
                    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(q[k] / q.w), 1.0001f) << "cascade " << i;
                }
            }
    }
    EXPECT_NEAR(cascades[3].split_far, shadow_distance(camera, kScene, 0.0f), 1e-4f);
    EXPECT_LT(cascades[3].split_far, camera.far_plane) << "shadows end where the scene does";
}

TEST(ShadowCascades, TurningTheCameraKeepsEachCascadesSize) {
    Camera a = test_camera();
    Camera b = a;
    b.target = {3.0f, 0.5f, -2.0f};  // the same eye looking elsewhere
    const auto ca = fit_cascades(a, 1.5f, kToLight, kScene, {});
    const auto cb = fit_cascades(b, 1.5f, kToLight, kScene, {});
    // The splits end where the scene does along the view; with the shadow distance pinned, the radii agree.
    const auto pa = fit_cascades(a, 1.5f, kToLight, kScene, {.max_distance = 12.0f});
    const auto pb = fit_cascades(b, 1.5f, kToLight, kScene, {.max_distance = 12.0f});
    for (int i = 0; i < 4; ++i) {
        EXPECT_FLOAT_EQ(pa[std::size_t(i)].radius, pb[std::size_t(i)].radius) << i;
        EXPECT_GT(ca[std::size_t(i)].texel, 0.0f);
        EXPECT_GT(cb[std::size_t(i)].texel, 0.0f);
    }
}

TEST(ShadowCascades, SmallCameraMovesShiftTheMapByWholeTexels) {
    const Camera a = test_camera();
    for (float step : {0.1f, 0.37f, 1.3f}) {
        Camera b = a;
        const glm::vec3 move(0.013f * step, 0.0f, 0.007f * step);
        b.eye += move;
        b.target += move;
        const CascadeSetup setup{.count = 4, .resolution = 512};  // the default: shadows end with the scene
        const auto ca = fit_cascades(a, 1.0f, kToLight, kScene, setup);
        const auto cb = fit_cascades(b, 1.0f, kToLight, kScene, setup);
        for (int i = 0; i < 4; ++i) {
            // A world point's texel coordinates in both maps differ by a whole number of texels.
            const glm::vec3 p(1.7f, 0.3f, -2.1f);
            const glm::vec4 qa = ca[std::size_t(i)].view_proj * glm::vec4(p, 1.0f);
            const glm::vec4 qb = cb[std::size_t(i)].view_proj * glm::vec4(p, 1.0f);
            for (int k = 0; k < 2; ++k) {
                const float texels = (qa[k] - qb[k]) * 0.5f * float(setup.resolution);
                EXPECT_NEAR(texels, std::round(texels), 2e-3f)
                    << "cascade " << i << " step " << step << ": " << texels << " texels";
            }
        }
    }
    // Far less than a texel: the projections stay exactly as they were (depth range included), but where the move
    // happens to cross a texel's edge; the shadow cache then keeps those layers.
    Camera nudged = a;
    nudged.eye.x += 1e-5f;
    nudged.target.x += 1e-5f;
    const CascadeSetup setup{.count = 4, .resolution = 1024};
    const auto before = fit_cascades(a, 1.0f, kToLight, kScene, setup),
               after = fit_cascades(nudged, 1.0f, kToLight, kScene, setup);
    int same = 0;
    for (int i = 0; i < 4; ++i) same += before[std::size_t(i)].view_proj == after[std::size_t(i)].view_proj ? 1 : 0;
    EXPECT_GE(same, 3);
}

// Caster culling is conservative: a sphere any of whose sampled points lands in a cascade's box (clip x, y in
// [-1, 1], z <= 1) is kept; and it culls: spheres well beside a cascade, or wholly behind its far side, are left out.
TEST(ShadowCascades, CasterCullingKeepsEverySphereThatReachesACascade) {
    const Camera camera = test_camera();
    const auto cascades = fit_cascades(camera, 16.0f / 9.0f, kToLight, kScene, {.count = 4, .resolution = 1024});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> position(-12.0f, 12.0f), size(0.05f, 3.0f), unit(-1.0f, 1.0f);
    int kept = 0, culled = 0;
    for (int n = 0; n < 4000; ++n) {
        const glm::vec3 centre(position(rng), position(rng) * 0.5f + 1.5f, position(rng));
        const float radius = size(rng);
        for (int i = 0; i < 4; ++i) {
            const ShadowCascade& c = cascades[std::size_t(i)];
            bool reaches = false;
            for (int k = 0; k < 200 && !reaches; ++k) {
                glm::vec3 d(unit(rng), unit(rng), unit(rng));
                if (glm::length(d) > 1.0f) continue;
                const glm::vec4 p = c.view_proj * glm::vec4(centre + radius * d, 1.0f);
                reaches = std::abs(p.x) <= 1.0f && std::abs(p.y) <= 1.0f && p.z <= 1.0f;
            }
            const bool in = caster_in_cascade(c, centre, radius);
            if (reaches) {
                EXPECT_TRUE(in) << "cascade " << i << " centre " << centre.x << "," << centre.y << "," << centre.z
                                << " radius " << radius;
            }
            kept += in ? 1 : 0;
            culled += in ? 0 : 1;
        }
    }
    EXPECT_GT(culled, 4000);  // most of this space is outside the small near cascades
    EXPECT_GT(kept, 1000);
    // Beside the first cascade (its projection is 2 radius wide): out; on its centre: in.
    const ShadowCascade& first = cascades[0];
    const glm::vec3 middle = glm::vec3(glm::inverse(first.view_proj) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_TRUE(caster_in_cascade(first, middle, 0.01f));
    const glm::vec3 across = glm::normalize(glm::cross(kToLight, glm::vec3(0.0f, 0.0f, 1.0f)));
    EXPECT_FALSE(caster_in_cascade(first, middle + across * (2.5f * first.radius), 0.1f * first.radius));
    EXPECT_TRUE(caster_in_cascade(first, middle + across * (1.05f * first.radius), 0.1f * first.radius));
    // Behind its far side, as seen from the light: out.
    const glm::vec3 behind = glm::vec3(glm::inverse(first.view_proj) * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_FALSE(caster_in_cascade(first, behind - kToLight * 1.0f, 0.5f));
    EXPECT_TRUE(caster_in_cascade(first, behind - kToLight * 0.4f, 0.5f));
}

}  // namespace
}  // namespace lucerna
