// Spot lights (Light::Type::Spot; glTF KHR_lights_punctual spots): a spot above the lit plane against the CPU.
// The lit region equals the CPU cone within a pixel, the spec's smooth falloff (clamp(cos * scale + offset, 0, 1)^2)
// matches CPU probes within 2/255, and every mode (deferred light volumes, tiled and clustered lists built from the
// cone's bounding sphere) draws the same picture as forward.
#include <gtest/gtest.h>

#include <cmath>

#include "render/render_modes.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 96;
constexpr float kDistance = 5.0f;
constexpr float kFov = 40.0f;

// A matte Blinn-Phong plane (no specular): a pixel is albedo x N.L x radiance, simple to compute on the CPU.
Material matte() {
    Material m;
    m.name = "matte";
    m.diffuse = glm::vec3(0.8f);
    m.specular = glm::vec3(0.0f);
    return m;
}

struct Spot {
    glm::vec3 position{0.4f, -0.3f, 2.0f};
    glm::vec3 axis = glm::normalize(glm::vec3(0.15f, 0.1f, -1.0f));
    float inner = glm::radians(12.0f), outer = glm::radians(24.0f);
    float radius = 6.0f;
    glm::vec3 color{1.5f, 1.4f, 1.2f};

    Light light() const {
        Light l;
        l.type = Light::Type::Spot;
        l.position = position;
        l.spot_axis = axis;
        l.inner_cone = inner;
        l.outer_cone = outer;
        l.radius = radius;
        l.color = color;
        return l;
    }
    // KHR_lights_punctual's smooth falloff, in double precision.
    double angular(glm::dvec3 p) const {
        const glm::dvec3 from_light = glm::normalize(p - glm::dvec3(position));
        const double cd = glm::dot(glm::dvec3(axis), from_light);
        const double scale = 1.0 / std::max(std::cos(double(inner)) - std::cos(double(outer)), 1e-3);
        const double a = std::clamp(cd * scale - std::cos(double(outer)) * scale, 0.0, 1.0);
        return a * a;
    }
    // The lecture's window falloff (Light::Falloff::Window) times the cone, on the matte plane.
    glm::dvec3 expected(glm::dvec3 p) const {
        const glm::dvec3 to_light = glm::dvec3(position) - p;
        const double d = glm::length(to_light), x = d / radius, w = std::max(1.0 - x * x, 0.0);
        const double ndl = std::max(to_light.z / d, 0.0);
        return 0.8 * ndl * w * w * angular(p) * glm::dvec3(color);
    }
};

class SpotLight : public GlTest {
protected:
    static Scene scene(const std::vector<Light>& lights, const std::string& name) {
        PlaneLights none;
        none.point_color = glm::vec3(0.0f);
        none.sun_color = glm::vec3(0.0f);
        none.ambient = glm::vec3(0.0f);
        Scene s = lit_plane_scene(name, matte(), 8.0f, none);
        s.lights = lights;
        return s;
    }
    static Image shade(const Scene& s, const RenderModeInfo& mode = forward_mode()) {
        RenderSettings settings;
        apply_mode(mode, settings);
        return render(s, camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
    }
};

TEST_F(SpotLight, LitRegionAndFalloffMatchTheCpuCone) {
    const Spot spot;
    const Image image = shade(scene({spot.light()}, "spot_cone"));
    expect_not_blank("spot_cone", image, 0.1);
    int lit_outside = 0, dark_inside = 0, probes = 0, worst = 0, cone = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::dvec3 p = plane_point(x, y, kSize, kDistance, kFov);
            const std::uint8_t* px = image.at(x, y);
            // The cone's edge: a pixel whose centre is outside it by more than a pixel's width must be black, and
            // one inside by more than a pixel lit. One pixel is about 0.04 world units here.
            double lo = 1.0, hi = 0.0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const double a = spot.angular(plane_point(x + dx, y + dy, kSize, kDistance, kFov));
                    lo = std::min(lo, a), hi = std::max(hi, a);
                }
            if (hi == 0.0 && px[0] > 0) ++lit_outside;
            if (lo > 0.0 && spot.expected(p).r > 0.01 && px[0] == 0) ++dark_inside;
            cone += spot.angular(p) > 0.0 ? 1 : 0;
            // Probes away from the edge: the falloff itself.
            if (lo > 0.0 || hi == 0.0) {
                const glm::dvec3 e = spot.expected(p);
                const int d = std::max({std::abs(px[0] - to_srgb_byte(e.r)), std::abs(px[1] - to_srgb_byte(e.g)),
                                        std::abs(px[2] - to_srgb_byte(e.b))});
                worst = std::max(worst, d);
                ++probes;
            }
        }
    EXPECT_GT(cone, kSize * kSize / 20) << "the cone covers a good part of the picture";
    EXPECT_LT(cone, kSize * kSize / 2) << "and not all of it (its edge is in view)";
    EXPECT_EQ(lit_outside, 0) << "pixels lit outside the cone";
    EXPECT_EQ(dark_inside, 0) << "pixels dark inside the cone";
    EXPECT_LE(worst, 2) << "over " << probes << " probes";
}

// A point light is a spot without a cone: the same light as a spot opening to 90 degrees with its inner angle there
// too lights the half-space in front of it exactly as the point light does (the plane is all in front).
TEST_F(SpotLight, AHemisphereSpotEqualsAPointLight) {
    Spot spot;
    spot.axis = glm::vec3(0, 0, -1);
    spot.inner = spot.outer = glm::radians(90.0f);
    Light point = spot.light();
    point.type = Light::Type::Point;
    const Image as_point = shade(scene({point}, "spot_as_point"));
    expect_not_blank("spot_as_point", as_point, 0.3);
    // cos(90 degrees) is not exactly 0 in float: within one step.
    EXPECT_IMAGES_CLOSE("spot_hemisphere", shade(scene({spot.light()}, "spot_hemisphere")), as_point, 1, 0.0);
}

TEST_F(SpotLight, EveryModeDrawsTheSameSpots) {
    // Narrow and wide spots, overlapping, with a point light among them; the inverse-square falloff as glTF's.
    std::vector<Light> lights;
    for (int i = 0; i < 6; ++i) {
        Spot s;
        s.position = glm::vec3(-1.5f + 0.6f * float(i), 0.8f * std::sin(float(i)), 1.2f + 0.3f * float(i % 3));
        s.axis = glm::normalize(glm::vec3(0.3f * std::cos(float(i)), -0.2f, -1.0f));
        s.inner = glm::radians(5.0f + 8.0f * float(i));
        s.outer = s.inner + glm::radians(4.0f + 6.0f * float(i % 2));
        s.radius = 3.0f + float(i);
        s.color = glm::vec3(0.6f + 0.1f * float(i), 0.8f, 1.2f - 0.1f * float(i));
        Light l = s.light();
        if (i % 2) l.falloff = Light::Falloff::InverseSquare;
        lights.push_back(l);
    }
    Light point;
    point.position = {1.2f, 1.0f, 1.0f};
    point.radius = 2.5f;
    lights.push_back(point);
    const Scene s = scene(lights, "spot_modes");
    const Image reference = shade(s);
    expect_not_blank("spot_modes_forward", reference, 0.2);
    for (const RenderModeInfo* mode : uniform_render_modes())
        EXPECT_IMAGES_CLOSE(std::string("spot_modes_") + mode->name, shade(s, *mode), reference, 2, 0.001);
}

}  // namespace
}  // namespace lucerna::test
