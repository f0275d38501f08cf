// Point-light falloff against its closed form, in every mode that draws every mesh one way: a matte plane under one
// point light at several heights. Inverse-square lights (glTF's) give Kd · I · cos θ / d² × the range window, window
// lights (the lecture's) Kd · I · cos θ × (1 − (d/r)²)²; both end at the radius. Expected values are written here from
// the formulas, not from the CPU shading twin.
#include <gtest/gtest.h>

#include <cmath>

#include "render/render_modes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 64;
constexpr float kDistance = 5.0f;
constexpr float kFov = 30.0f;
constexpr double kAlbedo = 0.5;

glm::dvec3 plane_point(int px, int py) {
    return test::plane_point(px, py, kSize, kDistance, kFov);
}

struct Case {
    const char* name;
    Light::Falloff falloff;
    double height, intensity, radius;
};

// Linear radiance at a plane point: matte (Ks = 0), so only Kd · cos θ · falloff.
double expected(const Case& c, const glm::dvec3& p) {
    const glm::dvec3 light(0.0, 0.0, c.height);
    const double d = glm::length(light - p), cos_theta = c.height / d, x = d / c.radius;
    const double falloff = c.falloff == Light::Falloff::InverseSquare
                               ? std::clamp(1.0 - x * x * x * x, 0.0, 1.0) / (d * d)
                               : std::pow(std::clamp(1.0 - x * x, 0.0, 1.0), 2.0);
    return kAlbedo * c.intensity * cos_theta * falloff;
}

class LightFalloff : public GlTest {};

TEST_F(LightFalloff, PlaneRadianceFollowsTheFormulaInEveryMode) {
    // Heights 0.5-2 with intensity ∝ height², so the pixel under the light is equally bright in each case and only
    // the fall-off across the plane tells them apart; one radius cuts the plane (the window visible), one does not.
    const Case cases[] = {{"inverse_square_h0.5", Light::Falloff::InverseSquare, 0.5, 0.25 * 1.6, 40.0},
                          {"inverse_square_h1", Light::Falloff::InverseSquare, 1.0, 1.6, 40.0},
                          {"inverse_square_h2", Light::Falloff::InverseSquare, 2.0, 4.0 * 1.6, 40.0},
                          {"inverse_square_range", Light::Falloff::InverseSquare, 1.0, 1.6, 1.6},
                          {"window", Light::Falloff::Window, 1.0, 0.8, 2.5}};
    Material matte;
    matte.name = "matte";
    matte.diffuse = glm::vec3(float(kAlbedo));
    matte.specular = glm::vec3(0.0f);
    for (const Case& c : cases) {
        PlaneLights lights;
        lights.point_position = {0.0f, 0.0f, float(c.height)};
        lights.point_radius = float(c.radius);
        lights.point_intensity = float(c.intensity);
        lights.point_falloff = c.falloff;
        lights.sun_color = glm::vec3(0.0f);
        lights.ambient = glm::vec3(0.0f);
        const Scene scene = lit_plane_scene(c.name, matte, 6.0f, lights);
        for (const RenderModeInfo* mode : uniform_render_modes()) {
            RenderSettings settings;
            apply_mode(*mode, settings);
            const std::string what = std::string(c.name) + " " + mode->name;
            const Image image = render(scene, camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
            int lit = 0, dark = 0, worst = 0;
            for (int py = 1; py < kSize; py += 3)
                for (int px = 1; px < kSize; px += 3) {
                    const int want = to_srgb_byte(expected(c, plane_point(px, py)));
                    const int got = image.at(px, py)[0];
                    worst = std::max(worst, std::abs(got - want));
                    EXPECT_LE(std::abs(got - want), 2) << what << " at (" << px << "," << py << ")";
                    lit += got > 40;
                    dark += got == 0;
                }
            // Not blank, and for the cut radius some pixels beyond it are black.
            EXPECT_GT(lit, 20) << what;
            if (c.radius < 2.0) {
                EXPECT_GT(dark, 20) << what << ": the radius should leave the plane's corners dark";
            }
            ::testing::Test::RecordProperty("worst_" + what, worst);
        }
    }
}

// The same plane and light drawn with the two falloffs differ: a 1/d² light at height 2 with the intensity that
// makes its centre pixel equal to a window light's is dimmer away from the centre.
TEST_F(LightFalloff, InverseSquareIsNotTheWindow) {
    Material matte;
    matte.name = "matte";
    matte.diffuse = glm::vec3(float(kAlbedo));
    matte.specular = glm::vec3(0.0f);
    PlaneLights lights;
    lights.point_position = {0.0f, 0.0f, 2.0f};
    lights.point_radius = 40.0f;
    lights.sun_color = glm::vec3(0.0f);
    lights.ambient = glm::vec3(0.0f);
    lights.point_intensity = 0.9f;
    const Image window = render(lit_plane_scene("window", matte, 6.0f, lights),
                                camera_looking_at_origin(kDistance, kFov), {}, kSize, kSize);
    lights.point_falloff = Light::Falloff::InverseSquare;
    lights.point_intensity = 0.9f * 4.0f;
    const Image inverse = render(lit_plane_scene("inverse", matte, 6.0f, lights),
                                 camera_looking_at_origin(kDistance, kFov), {}, kSize, kSize);
    EXPECT_NEAR(window.at(kSize / 2, kSize / 2)[0], inverse.at(kSize / 2, kSize / 2)[0], 2);
    EXPECT_GT(window.at(2, 2)[0], inverse.at(2, 2)[0] + 20);
}

}  // namespace
}  // namespace lucerna::test
