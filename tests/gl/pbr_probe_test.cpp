// Probe pixels of a lit plane with glTF metallic-roughness materials against the BRDF computed on the CPU
// (tests/support/gltf_brdf.hpp), forward and deferred; a white-furnace-style bound; the debug views.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/gltf_brdf.hpp"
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

Image uniform_image(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
    Image image(4, 4, 4);
    for (int i = 0; i < 16; ++i) {
        image.pixels[std::size_t(i) * 4 + 0] = r;
        image.pixels[std::size_t(i) * 4 + 1] = g;
        image.pixels[std::size_t(i) * 4 + 2] = b;
        image.pixels[std::size_t(i) * 4 + 3] = a;
    }
    return image;
}

Material pbr_material(glm::vec3 base, float metallic, float roughness) {
    Material m;
    m.name = "pbr";
    m.shading = ShadingModel::MetallicRoughness;
    m.base_color = glm::vec4(base, 1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    m.double_sided = true;
    return m;
}

struct PbrPlane {
    Material material;
    CpuPbrSurface surface;  // what the CPU shades (maps already applied)
    PlaneLights lights{
        .point_color = {2.0f, 1.7f, 1.4f}, .sun_color = {0.9f, 1.0f, 1.5f}, .ambient = {0.04f, 0.05f, 0.06f}};

    Scene scene(const std::string& name) const { return lit_plane_scene(name, material, 6.0f, lights); }
    glm::dvec3 expected(int px, int py) const {
        CpuPbrSurface s = surface;
        s.position = plane_point(px, py);
        s.normal = glm::dvec3(0, 0, 1);
        const glm::dvec3 eye(0, 0, kDistance);
        glm::dvec3 c = glm::dvec3(lights.ambient) * s.base_color * s.occlusion + s.emission;
        // A coat reflects the flat ambient light as a uniform environment of that radiance, over what is beneath.
        c = glm::mix(c, glm::dvec3(lights.ambient) * s.occlusion, cpu_clearcoat_weight(s, eye));
        c += cpu_gltf_brdf(s, glm::dvec3(lights.sun_direction), glm::dvec3(lights.sun_color), eye);
        c += cpu_gltf_point_light(s, glm::dvec3(lights.point_position), lights.point_radius,
                                  glm::dvec3(lights.point_color), eye);
        return c;
    }
};

// Tolerance 2/255, as for Blinn-Phong: float vs double, interpolation, the sRGB encoder's rounding.
void expect_probes_match(const Image& image, const PbrPlane& plane, int tolerance, const std::string& what) {
    int checked = 0, worst = 0, lit = 0;
    for (int py = 4; py < kSize; py += 7)
        for (int px = 4; px < kSize; px += 7) {
            const glm::dvec3 e = plane.expected(px, py);
            const std::uint8_t* p = image.at(px, py);
            const int d = std::max({std::abs(p[0] - to_srgb_byte(e.r)), std::abs(p[1] - to_srgb_byte(e.g)),
                                    std::abs(p[2] - to_srgb_byte(e.b))});
            worst = std::max(worst, d);
            lit += p[0] + p[1] + p[2] > 30 ? 1 : 0;
            EXPECT_LE(d, tolerance) << what << " at pixel (" << px << "," << py << "): got (" << int(p[0]) << ","
                                    << int(p[1]) << "," << int(p[2]) << ") expected (" << to_srgb_byte(e.r) << ","
                                    << to_srgb_byte(e.g) << "," << to_srgb_byte(e.b) << ")";
            ++checked;
        }
    EXPECT_GT(checked, 50);
    EXPECT_GT(lit, checked / 2) << what << ": the picture is mostly dark";
    ::testing::Test::RecordProperty("worst_difference_" + what, worst);
}

class PbrProbe : public GlTest {
protected:
    static TextureMap texture(const std::string& name, Image image) {
        return test_texture(assets(), name, std::move(image));
    }
    void check(const PbrPlane& plane, const std::string& what) {
        for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred}) {
            RenderSettings settings;
            settings.mode = mode;
            const std::string name = what + (mode == ModeOverride::AllForward ? "_forward" : "_deferred");
            const Image image =
                render(plane.scene(name), camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
            // The deferred path stores metallic/roughness/occlusion in 8-bit sRGB channels: one more step.
            expect_probes_match(image, plane, mode == ModeOverride::AllForward ? 2 : 3, name);
        }
    }
};

TEST_F(PbrProbe, DielectricAndMetalRoughAndSmoothMatchCpuBrdf) {
    struct Case {
        const char* name;
        glm::vec3 base;
        float metallic, roughness;
    };
    const Case cases[] = {{"dielectric_rough", {0.6f, 0.45f, 0.3f}, 0.0f, 0.9f},
                          {"dielectric_smooth", {0.2f, 0.5f, 0.7f}, 0.0f, 0.35f},
                          {"metal_rough", {0.95f, 0.64f, 0.54f}, 1.0f, 0.7f},
                          {"metal_smooth", {0.91f, 0.92f, 0.92f}, 1.0f, 0.4f},
                          {"half_metal", {0.8f, 0.8f, 0.3f}, 0.5f, 0.5f}};
    for (const Case& c : cases) {
        PbrPlane plane;
        plane.material = pbr_material(c.base, c.metallic, c.roughness);
        plane.surface.base_color = glm::dvec3(c.base);
        plane.surface.metallic = c.metallic;
        plane.surface.roughness = c.roughness;
        check(plane, c.name);
    }
}

// Base colour, metallic-roughness and occlusion maps (uniform, so the expectation is exact up to 8 bits).
TEST_F(PbrProbe, MapsMultiplyTheFactors) {
    PbrPlane plane;
    plane.material = pbr_material({0.9f, 0.8f, 0.7f}, 1.0f, 1.0f);
    plane.material.occlusion_strength = 0.5f;
    plane.material.diffuse_map = texture("test:pbr_base", uniform_image(200, 150, 90));
    plane.material.metallic_roughness_map = texture("test:pbr_mr", uniform_image(0, 140, 77));
    plane.material.occlusion_map = texture("test:pbr_ao", uniform_image(64, 0, 0));
    plane.surface.base_color = glm::dvec3(0.9, 0.8, 0.7) *
                               glm::dvec3(srgb_byte_to_linear(200), srgb_byte_to_linear(150), srgb_byte_to_linear(90));
    plane.surface.roughness = 140.0 / 255.0;
    plane.surface.metallic = 77.0 / 255.0;
    plane.surface.occlusion = 1.0 + 0.5 * (64.0 / 255.0 - 1.0);
    plane.lights.ambient = glm::vec3(0.5f);  // make occlusion visible
    check(plane, "maps");
}

// Emissive factor x strength x emissive map adds on top.
TEST_F(PbrProbe, EmissiveTimesStrength) {
    PbrPlane plane;
    plane.material = pbr_material({0.3f, 0.3f, 0.3f}, 0.0f, 0.8f);
    plane.material.emission = glm::vec3(0.1f, 0.05f, 0.0f);
    plane.material.emissive_strength = 2.0f;
    plane.surface.base_color = glm::dvec3(0.3);
    plane.surface.metallic = 0.0;
    plane.surface.roughness = 0.8;
    plane.surface.emission = glm::dvec3(0.2, 0.1, 0.0);
    check(plane, "emissive");
}

// KHR_materials_clearcoat over a rough dielectric and over a smooth metal: every light's lobe and the flat ambient
// term mixed with the coat's GGX lobe by clearcoat x Fresnel(N.V); drawn forward in the deferred mode.
TEST_F(PbrProbe, ClearcoatLayersItsLobeByItsFresnel) {
    struct Case {
        const char* name;
        glm::vec3 base;
        float metallic, roughness, clearcoat, clearcoat_roughness;
    };
    const Case cases[] = {{"coat_dielectric", {0.5f, 0.02f, 0.01f}, 0.0f, 0.6f, 1.0f, 0.05f},
                          {"coat_metal_half", {0.9f, 0.7f, 0.4f}, 1.0f, 0.3f, 0.5f, 0.4f}};
    for (const Case& c : cases) {
        PbrPlane plane;
        plane.material = pbr_material(c.base, c.metallic, c.roughness);
        plane.material.clearcoat = c.clearcoat;
        plane.material.clearcoat_roughness = c.clearcoat_roughness;
        plane.surface.base_color = glm::dvec3(c.base);
        plane.surface.metallic = c.metallic;
        plane.surface.roughness = c.roughness;
        plane.surface.clearcoat = c.clearcoat;
        plane.surface.clearcoat_roughness = c.clearcoat_roughness;
        plane.lights.ambient = glm::vec3(0.2f);
        check(plane, c.name);
    }
}

// Furnace-style bound: a white sphere under one directional light of radiance E, no ambient. No pixel may be
// brighter than E times the BRDF's peak over every normal the sphere shows (computed on the CPU), and the rough
// dielectric, whose reflectance is at most one, reflects no more than E.
TEST_F(PbrProbe, NoPixelBrighterThanTheEnergyAllowed) {
    const glm::dvec3 L = glm::normalize(glm::dvec3(0.2, 0.3, 1.0));
    const double E = 0.8;
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.3f, 0.6f, 1.0f}) {
            const std::string name =
                "furnace_" + std::to_string(int(metallic)) + "_" + std::to_string(int(roughness * 10));
            Scene scene = single_mesh_scene(
                name, make_sphere(1.0f, 64, 32, {pbr_material(glm::vec3(1.0f), metallic, roughness)}));
            scene.ambient = glm::vec3(0.0f);
            Light d;
            d.type = Light::Type::Directional;
            d.direction = glm::vec3(L);
            d.color = glm::vec3(float(E));
            scene.lights = {d};
            const Image image = render(scene, camera_looking_at_origin(4.0f, 40.0f), {}, kSize, kSize);
            double peak = 0.0;
            CpuPbrSurface s;
            s.base_color = glm::dvec3(1.0);
            s.metallic = metallic;
            s.roughness = roughness;
            for (int i = 0; i <= 200; ++i)
                for (int j = 0; j <= 200; ++j) {
                    const double x = i / 100.0 - 1.0, y = j / 100.0 - 1.0;
                    if (x * x + y * y > 1.0) continue;
                    s.normal = glm::dvec3(x, y, std::sqrt(1.0 - x * x - y * y));
                    s.position = s.normal;
                    peak = std::max(peak, cpu_gltf_brdf(s, L, glm::dvec3(E), glm::dvec3(0, 0, 4)).r);
                }
            int brightest = 0, lit = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x) {
                    const std::uint8_t* p = image.at(x, y);
                    brightest = std::max({brightest, int(p[0]), int(p[1]), int(p[2])});
                    lit += p[0] > 10 ? 1 : 0;
                }
            EXPECT_LE(brightest, to_srgb_byte(peak) + 2) << name;
            if (metallic == 0.0f && roughness == 1.0f) {
                EXPECT_LE(brightest, to_srgb_byte(E) + 1) << name;
            }
            EXPECT_GT(lit, kSize * kSize / 8) << name << ": the sphere is not drawn";
        }
}

// Debug views: roughness and metallic show the raw values (the views undo the sRGB encoding).
TEST_F(PbrProbe, DebugViewsShowRoughnessMetallicOcclusion) {
    PbrPlane plane;
    plane.material = pbr_material({0.5f, 0.5f, 0.5f}, 0.25f, 0.75f);
    struct View {
        ViewMode view;
        int expected;
    };
    for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred})
        for (View v : {View{ViewMode::Roughness, 191}, View{ViewMode::Metallic, 64}, View{ViewMode::Occlusion, 255}}) {
            RenderSettings settings;
            settings.mode = mode;
            settings.view = v.view;
            const Image image =
                render(plane.scene("views"), camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
            EXPECT_NEAR(image.at(kSize / 2, kSize / 2)[0], v.expected, 2) << "view " << int(v.view);
        }
}

}  // namespace
}  // namespace lucerna::test
