// Probe pixels of a lit plane against Blinn-Phong computed on the CPU (tests/support/blinn_phong.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>

#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/blinn_phong.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 64;
constexpr float kDistance = 5.0f;
constexpr float kFov = 30.0f;

glm::dvec3 plane_point(int px, int py) {
    return test::plane_point(px, py, kSize, kDistance, kFov);
}

struct LitPlane {
    Material material;
    glm::dvec3 normal{0, 0, 1};  // the shading normal the CPU should use
    PlaneLights lights{
        .point_color = {1.0f, 0.85f, 0.7f}, .sun_color = {0.3f, 0.35f, 0.5f}, .ambient = {0.04f, 0.05f, 0.06f}};

    Scene scene(const std::string& name) const { return lit_plane_scene(name, material, 6.0f, lights); }
    glm::dvec3 expected(int px, int py) const {
        CpuSurface s;
        s.position = plane_point(px, py);
        s.normal = glm::normalize(normal);
        s.albedo = glm::dvec3(material.diffuse);
        s.specular = glm::dvec3(material.specular);
        s.shininess = material.shininess;
        const glm::dvec3 eye(0, 0, kDistance);
        glm::dvec3 c = glm::dvec3(lights.ambient) * s.albedo;
        c += cpu_blinn_phong(s, glm::dvec3(lights.sun_direction), glm::dvec3(lights.sun_color), eye);
        c += cpu_point_light(s, glm::dvec3(lights.point_position), lights.point_radius, glm::dvec3(lights.point_color),
                             eye);
        return c;
    }
};

// Checks a grid of probe pixels; tolerance 2/255: float vs double arithmetic, interpolated positions and the sRGB
// encoder's rounding each move a value by at most about one step.
void expect_probes_match(const Image& image, const LitPlane& plane, int tolerance, const std::string& what) {
    int checked = 0, worst = 0;
    for (int py = 4; py < kSize; py += 7)
        for (int px = 4; px < kSize; px += 7) {
            const glm::dvec3 e = plane.expected(px, py);
            const std::uint8_t* p = image.at(px, py);
            const int d = std::max({std::abs(p[0] - to_srgb_byte(e.r)), std::abs(p[1] - to_srgb_byte(e.g)),
                                    std::abs(p[2] - to_srgb_byte(e.b))});
            worst = std::max(worst, d);
            EXPECT_LE(d, tolerance) << what << " at pixel (" << px << "," << py << "): got (" << int(p[0]) << ","
                                    << int(p[1]) << "," << int(p[2]) << ") expected (" << to_srgb_byte(e.r) << ","
                                    << to_srgb_byte(e.g) << "," << to_srgb_byte(e.b) << ")";
            ++checked;
        }
    EXPECT_GT(checked, 50);
    ::testing::Test::RecordProperty("worst_difference_" + what, worst);
}

class LightingProbe : public GlTest {
protected:
    static TextureMap texture(const std::string& name, Image image) {
        return test_texture(assets(), name, std::move(image));
    }
};

TEST_F(LightingProbe, LitPlaneMatchesCpuBlinnPhong) {
    LitPlane plane;
    plane.material.diffuse = glm::vec3(0.6f, 0.45f, 0.3f);
    plane.material.specular = glm::vec3(0.5f);
    plane.material.shininess = 24.0f;
    const Image image = render(plane.scene("probe_plain"), camera_looking_at_origin(kDistance, kFov), {}, kSize, kSize);
    expect_probes_match(image, plane, 2, "plain");
}

// The light's radius bounds its reach: pixels beyond it get ambient + directional only.
TEST_F(LightingProbe, PointLightReachesNothingBeyondItsRadius) {
    LitPlane plane;
    plane.material.diffuse = glm::vec3(0.8f);
    plane.material.specular = glm::vec3(0.3f);
    plane.lights.point_radius = 1.6f;  // the plane corner is ~1.9 from the light: some pixels out of reach
    const Image image =
        render(plane.scene("probe_radius"), camera_looking_at_origin(kDistance, kFov), {}, kSize, kSize);
    expect_probes_match(image, plane, 2, "radius");
}

// A constant tilted normal map shades like the analytically tilted normal, with either tangent frame. Tilts about
// both axes catch a wrong tangent and a wrong bitangent (handedness); the green flip negates the Y tilt.
TEST_F(LightingProbe, TiltedNormalMapShadesLikeTiltedNormal) {
    const double angle = glm::radians(25.0);
    struct Case {
        const char* name;
        glm::dvec3 tangent_space;
        bool flip_green;
        glm::dvec3 world;
    };
    const Case cases[] = {
        {"tilt_x", {std::sin(angle), 0, std::cos(angle)}, false, {std::sin(angle), 0, std::cos(angle)}},
        {"tilt_y", {0, std::sin(angle), std::cos(angle)}, false, {0, std::sin(angle), std::cos(angle)}},
        {"tilt_y_flipped", {0, std::sin(angle), std::cos(angle)}, true, {0, -std::sin(angle), std::cos(angle)}},
    };
    for (const Case& c : cases) {
        // Decode what the 8-bit texel really holds, so quantisation is not part of the error budget.
        const Image map = make_constant_normal_map(4, glm::vec3(c.tangent_space));
        glm::dvec3 decoded(map.pixels[0] / 255.0 * 2 - 1, map.pixels[1] / 255.0 * 2 - 1, map.pixels[2] / 255.0 * 2 - 1);
        if (c.flip_green) decoded.y = -decoded.y;
        for (TangentMode mode : {TangentMode::Derivative, TangentMode::Vertex}) {
            LitPlane plane;
            plane.material.diffuse = glm::vec3(0.7f);
            plane.material.specular = glm::vec3(0.6f);
            plane.material.shininess = 16.0f;
            plane.material.flip_green = c.flip_green;
            plane.material.normal_map = texture(std::string("test:tilt_") + c.name, map);
            plane.normal = decoded;  // the plane's tangent is +X and bitangent +Y, so tangent space = world space
            RenderSettings settings;
            settings.toggles.override_tangents = true;
            settings.toggles.tangents = mode;
            const std::string what = std::string(c.name) + (mode == TangentMode::Vertex ? "_vertex" : "_derivative");
            const Image image =
                render(plane.scene(what), camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
            expect_probes_match(image, plane, 2, what);
            // The tilt is visible: the untilted expectation is far off somewhere.
            LitPlane flat = plane;
            flat.normal = glm::dvec3(0, 0, 1);
            int largest = 0;
            for (int py = 4; py < kSize; py += 7)
                for (int px = 4; px < kSize; px += 7) {
                    const glm::dvec3 e = flat.expected(px, py);
                    largest = std::max(largest, std::abs(image.at(px, py)[0] - to_srgb_byte(e.r)));
                }
            EXPECT_GT(largest, 10) << what;
        }
    }
}

}  // namespace
}  // namespace lucerna::test
