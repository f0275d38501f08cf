// Image-based lighting (docs/environment.md): the white furnace, agreement of the render paths, the background.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/environment_source.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/ibl_reference.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

std::shared_ptr<const FloatImage> constant_map(glm::vec3 radiance, int width = 64) {
    auto map = std::make_shared<FloatImage>();
    map->width = width;
    map->height = width / 2;
    map->rgb.resize(std::size_t(map->width) * map->height * 3);
    for (std::size_t i = 0; i < map->rgb.size(); i += 3) {
        map->rgb[i] = radiance.r;
        map->rgb[i + 1] = radiance.g;
        map->rgb[i + 2] = radiance.b;
    }
    return map;
}

Material white_pbr(float metallic, float roughness) {
    Material m;
    m.name = "furnace";
    m.shading = ShadingModel::MetallicRoughness;
    m.base_color = glm::vec4(1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    return m;
}

class Environment : public GlTest {
protected:
    // A white sphere under a uniform environment of radiance 0.5 (so that 8-bit sRGB resolves +-3% around it, and
    // a too bright sphere does not clip at 1), transparent background: alpha marks the sphere.
    // clearcoat: KHR_materials_clearcoat's factor, with a smooth coat (roughness 0.05).
    Image furnace(float metallic, float roughness, const RenderModeInfo& mode, bool compensation = true,
                  float clearcoat = 0.0f) {
        Material material = white_pbr(metallic, roughness);
        material.clearcoat = clearcoat;
        material.clearcoat_roughness = 0.05f;
        Scene scene = single_mesh_scene(
            "furnace_" + std::to_string(metallic) + "_" + std::to_string(roughness) + "_" + std::to_string(clearcoat),
            make_sphere(1.0f, 48, 24, {material}));
        scene.environment.name = "uniform";
        scene.environment.map = uniform_;
        scene.environment.intensity = 0.5f;
        RenderSettings settings;
        apply_mode(mode, settings);
        settings.background = Background::Transparent;
        settings.energy_compensation = compensation;
        return render(scene, camera_looking_at_origin(4.0f, 40.0f), settings, 96, 96);
    }
    // Every covered pixel's linear value divided by the background's (0.5): worst and mean.
    struct Ratio {
        double worst = 0.0, mean = 0.0;
        int pixels = 0;
    };
    static Ratio furnace_ratio(const Image& image) {
        Ratio r;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.at(x, y);
                if (p[3] != 255) continue;
                for (int c = 0; c < 3; ++c) {
                    const double ratio = srgb_byte_to_linear(p[c]) / 0.5;
                    r.worst = std::max(r.worst, std::abs(ratio - 1.0));
                    r.mean += ratio;
                }
                ++r.pixels;
            }
        r.mean /= std::max(3 * r.pixels, 1);
        return r;
    }
    std::shared_ptr<const FloatImage> uniform_ = constant_map(glm::vec3(1.0f));

    // Makes the GPU maps of `map` (a frame with an empty scene is enough) and returns the renderer's.
    static const EnvironmentMaps& maps_of(const std::shared_ptr<const FloatImage>& map) {
        Scene scene = single_mesh_scene("env_probe", make_sphere(0.1f, 8, 4));
        scene.environment.map = map;
        render(scene, camera_looking_at_origin(4.0f), {}, 8, 8);
        return renderer().environment();
    }
};

// The test maps, made once: the built-in sky (coarse, for speed), one bright texel, and a smooth two-colour gradient.
std::shared_ptr<const FloatImage> sky_map() {
    static const auto map = std::make_shared<const FloatImage>(make_builtin_environment(BuiltinEnvironment::Sky, 256));
    return map;
}
std::shared_ptr<const FloatImage> bright_texel_map() {
    static const auto map = [] {
        auto m = std::make_shared<FloatImage>(*constant_map(glm::vec3(0.0f), 128));
        const std::size_t texel = (std::size_t(20) * 128 + 40) * 3;  // above the horizon, off every axis
        m->rgb[texel] = 500.0f;
        m->rgb[texel + 1] = 300.0f;
        m->rgb[texel + 2] = 100.0f;
        return std::shared_ptr<const FloatImage>(std::move(m));
    }();
    return map;
}
std::shared_ptr<const FloatImage> gradient_map() {
    static const auto map = [] {
        auto m = std::make_shared<FloatImage>(*constant_map(glm::vec3(0.0f), 256));
        for (int y = 0; y < m->height; ++y)
            for (int x = 0; x < m->width; ++x) {
                const glm::vec3 d = equirect_direction({(x + 0.5f) / m->width, (y + 0.5f) / m->height});
                const glm::vec3 c =
                    glm::vec3(0.2f, 0.4f, 1.0f) * (1.2f + d.y) + glm::vec3(0.8f, 0.3f, 0.0f) * (1.0f + d.x);
                for (int k = 0; k < 3; ++k) m->rgb[(std::size_t(y) * m->width + x) * 3 + k] = c[k];
            }
        return std::shared_ptr<const FloatImage>(std::move(m));
    }();
    return map;
}

// The direction through the centre of texel t of a size x size cube face, as the env_*.comp shaders' cube_direction
// gives it (OpenGL's face orientation).
glm::vec3 cube_texel_direction(int face, glm::ivec2 t, int size) {
    const glm::vec2 c = (glm::vec2(t) + 0.5f) / float(size) * 2.0f - 1.0f;
    const glm::vec3 dirs[6] = {{1, -c.y, -c.x}, {-1, -c.y, c.x}, {c.x, 1, c.y},
                               {c.x, -1, -c.y}, {c.x, -c.y, 1},  {-c.x, -c.y, -1}};
    return glm::normalize(dirs[face]);
}

// The unit normal of the sphere of radius 1 at the origin seen through the centre of pixel (x, y) of a size x size
// picture from `camera`; nullopt off the sphere.
std::optional<std::pair<glm::vec3, glm::vec3>> sphere_hit(const Camera& camera, int x, int y, int size) {
    const glm::mat4 inv = glm::inverse(camera.projection(1.0f) * camera.view());
    const glm::vec4 far = inv * glm::vec4((x + 0.5f) / size * 2 - 1, (y + 0.5f) / size * 2 - 1, 1, 1);
    const glm::vec3 ray = glm::normalize(glm::vec3(far) / far.w - camera.eye);
    const float b = glm::dot(camera.eye, ray), disc = b * b - (glm::dot(camera.eye, camera.eye) - 1.0f);
    if (disc < 0.0f) return std::nullopt;
    return std::pair{glm::normalize(camera.eye + ray * (-b - std::sqrt(disc))), ray};  // normal, view ray
}

// White furnace: a white sphere under a uniform environment disappears into it, whatever its metal and roughness,
// in every mode. Without the multiple-scattering compensation a rough metal loses energy and fails.
TEST_F(Environment, WhiteFurnaceSpheresMatchTheBackgroundInEveryMode) {
    for (const RenderModeInfo& mode : render_modes()) {
        if (!mode.uniform()) continue;
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.05f, 0.5f, 1.0f}) {
                const Ratio r = furnace_ratio(furnace(metallic, roughness, mode));
                SCOPED_TRACE(::testing::Message() << mode.name << " metallic " << metallic << " roughness " << roughness
                                                  << " mean " << r.mean);
                EXPECT_GT(r.pixels, 2000);  // the sphere is there (not a blank picture)
                EXPECT_LT(r.worst, 0.03);
            }
    }
    const Ratio uncompensated = furnace_ratio(furnace(1.0f, 1.0f, forward_mode(), false));
    EXPECT_GT(uncompensated.pixels, 2000);
    EXPECT_LT(uncompensated.mean, 0.97) << "without compensation a rough metal must lose energy";
}

// A smooth clearcoat (KHR_materials_clearcoat) reflects what it takes from the layer beneath: mix(base, coat,
// clearcoat x Fresnel) of two furnace-white layers is white, in every mode (the material is drawn forward in the
// deferred ones). A coat that added its reflection on top, or darkened the base without reflecting, fails.
TEST_F(Environment, CoatedWhiteFurnaceSpheresMatchTheBackground) {
    for (const RenderModeInfo& mode : render_modes()) {
        if (!mode.uniform()) continue;
        for (float metallic : {0.0f, 1.0f}) {
            const Ratio r = furnace_ratio(furnace(metallic, 0.5f, mode, true, 1.0f));
            SCOPED_TRACE(::testing::Message() << mode.name << " metallic " << metallic << " mean " << r.mean);
            EXPECT_GT(r.pixels, 2000);
            EXPECT_LT(r.worst, 0.03);
        }
    }
}

// The irradiance cube equals the brute-force integral over every texel of the full map (tests/support/
// ibl_reference.hpp) at its texels' centres: uniform (1 everywhere), the sky with its sun, and one bright texel (a
// point light, the hardest case: the cube conversion's 2 x 2 lookups per texel catch its energy within 1.4%), within
// 2% of the peak; and nearer it than 9 spherical harmonics (what the
// renderer used before: Ramamoorthi & Hanrahan's band limit is off by up to 7% of the peak on the sky).
TEST_F(Environment, IrradianceCubeEqualsTheCpuIntegral) {
    constexpr int n = EnvironmentMaps::kIrradianceSize;
    for (const auto& map : {uniform_, sky_map(), bright_texel_map()}) {
        const EnvironmentMaps& maps = maps_of(map);
        std::vector<std::vector<glm::vec4>> faces;
        for (int face = 0; face < 6; ++face) faces.push_back(maps.read_irradiance(face));
        const std::array<glm::vec3, 9> sh = sh9_project(*map);
        float peak = 0.0f, worst = 0.0f, worst_sh = 0.0f;
        for (int face = 0; face < 6; ++face)
            for (int y = 1; y < n; y += 5)
                for (int x = 2; x < n; x += 5)
                    peak =
                        std::max(peak, glm::length(irradiance_integral(*map, cube_texel_direction(face, {x, y}, n))));
        ASSERT_GT(peak, 0.0f);
        for (int face = 0; face < 6; ++face)
            for (int y = 1; y < n; y += 5)
                for (int x = 2; x < n; x += 5) {
                    const glm::vec3 d = cube_texel_direction(face, {x, y}, n);
                    const glm::vec3 cpu = irradiance_integral(*map, d);
                    const glm::vec3 gpu = faces[std::size_t(face)][std::size_t(y) * n + x];
                    worst = std::max(worst, glm::length(gpu - cpu) / peak);
                    worst_sh = std::max(worst_sh, glm::length(sh9_irradiance(sh, d) - cpu) / peak);
                    EXPECT_LT(glm::length(gpu - cpu), 0.02f * peak)
                        << "map " << map->width << " face " << face << " texel " << x << "," << y << ": gpu " << gpu.r
                        << "," << gpu.g << "," << gpu.b << " cpu " << cpu.r << "," << cpu.g << "," << cpu.b;
                }
        std::printf("irradiance vs the integral, map %d wide: cube worst %.2f%% of the peak (%.3f), SH9 %.2f%%\n",
                    map->width, 100.0f * worst, peak, 100.0f * worst_sh);
        if (map == uniform_)
            EXPECT_NEAR(peak, std::sqrt(3.0f), 0.005f);
        else
            EXPECT_LT(worst, 0.5f * worst_sh);
    }
}

// The DFG table against a CPU integral of the same terms (4096 samples against the GPU's 2048).
TEST_F(Environment, DfgTableEqualsTheCpuIntegral) {
    const std::vector<glm::vec2> dfg = maps_of(uniform_).read_dfg();
    const int n = EnvironmentMaps::kDfgSize;
    for (int j : {0, 8, 21, 40, 63})
        for (int i : {0, 5, 31, 63}) {
            const float ndv = (i + 0.5f) / n, roughness = (j + 0.5f) / n;
            const glm::vec2 cpu = dfg_reference(ndv, roughness);
            const glm::vec2 gpu = dfg[std::size_t(j) * n + i];
            EXPECT_NEAR(gpu.x, cpu.x, 0.01f) << "ndv " << ndv << " roughness " << roughness;
            EXPECT_NEAR(gpu.y, cpu.y, 0.01f) << "ndv " << ndv << " roughness " << roughness;
            EXPECT_GT(gpu.y, 0.3f);
        }
}

// Pre-filtered texels against a CPU Monte-Carlo GGX integral of the map (no mip selection, 65536 samples), for a
// few directions and every roughness mip, on a smooth map (where 256 filtered samples must converge): within 2%
// (0.8% measured).
TEST_F(Environment, PrefilteredTexelsEqualACpuGgxIntegral) {
    const EnvironmentMaps& maps = maps_of(gradient_map());
    ASSERT_EQ(maps.prefiltered_size(), 64);  // a 256-wide map: 64-texel source faces
    for (int level = 0; level < maps.prefiltered_mips(); ++level) {
        const float roughness = float(level) / float(maps.prefiltered_mips() - 1);
        const int size = std::max(maps.prefiltered_size() >> level, 1);
        for (int face : {0, 2, 3, 5}) {
            const std::vector<glm::vec4> texels = maps.read_prefiltered(level, face);
            for (glm::ivec2 t : {glm::ivec2(size / 2, size / 2), glm::ivec2(size / 5, size - 1 - size / 4)}) {
                const glm::vec3 R = cube_texel_direction(face, t, size);
                const glm::vec3 cpu = prefiltered_reference(*gradient_map(), R, roughness, 16384);
                const glm::vec3 gpu = texels[std::size_t(t.y) * size + t.x];
                EXPECT_LT(glm::length(gpu - cpu), 0.02f * glm::length(cpu))
                    << "level " << level << " face " << face << ": gpu " << gpu.r << "," << gpu.g << "," << gpu.b
                    << " cpu " << cpu.r << "," << cpu.g << "," << cpu.b;
            }
        }
    }
}

// Orientation: a diffuse sphere under the sky is bright on top and dark underneath (irradiance view, rotation-free
// along Y); a mirror sphere shows the sun where the CPU reflects it, and turning the environment 90 degrees about +Y
// moves the highlight to where the CPU says.
TEST_F(Environment, SkyIsAboveAndTheSunHighlightFollowsTheRotation) {
    Material grey;
    grey.name = "grey";
    grey.diffuse = glm::vec3(0.5f);
    grey.specular = glm::vec3(0.0f);
    Scene diffuse = single_mesh_scene("env_diffuse_sphere", make_sphere(1.0f, 48, 24, {grey}));
    diffuse.environment.map = sky_map();
    diffuse.environment.intensity = 0.5f;  // the top stays below 1 (no clipping)
    RenderSettings irradiance;
    irradiance.view = ViewMode::Irradiance;
    const Camera camera = camera_looking_at_origin(4.0f, 40.0f);
    const Image view = render(diffuse, camera, irradiance, 96, 96);
    double top = 0, bottom = 0;
    for (int y : {18, 30, 48, 66, 78}) {  // bottom to top through the centre column
        const auto hit = sphere_hit(camera, 48, y, 96);
        ASSERT_TRUE(hit);
        const glm::vec3 expected = 0.5f * irradiance_integral(*sky_map(), hit->first);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(view.at(48, y)[c], to_srgb_byte(expected[c]), 3) << "row " << y << " channel " << c;
        (y < 48 ? bottom : top) += srgb_byte_to_linear(view.at(48, y)[2]);
    }
    EXPECT_GT(top, 2.0 * bottom);  // the sky is above

    Scene mirror = single_mesh_scene("env_mirror_sphere", make_sphere(1.0f, 96, 48, {white_pbr(1.0f, 0.05f)}));
    mirror.environment.map = sky_map();
    constexpr int kSize = 128;
    for (float rotation : {0.0f, 90.0f}) {
        mirror.environment.rotation_degrees = rotation;
        const Image image = render(mirror, camera, {}, kSize, kSize);
        // The highlight: the centroid of the saturated pixels.
        glm::dvec2 sum(0.0);
        int count = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (image.at(x, y)[0] == 255 && image.at(x, y)[1] == 255 && image.at(x, y)[2] == 255) {
                    sum += glm::dvec2(x, y);
                    ++count;
                }
        ASSERT_GT(count, 0) << "rotation " << rotation << ": no sun highlight";
        // The CPU: the sun turned by the rotation about +Y, and the sphere pixel whose mirror direction is nearest.
        const float t = glm::radians(rotation);
        const glm::vec3 s = builtin_sky_sun_direction();
        const glm::vec3 sun(std::cos(t) * s.x + std::sin(t) * s.z, s.y, -std::sin(t) * s.x + std::cos(t) * s.z);
        double best = -2.0;
        glm::dvec2 expected(0.0);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (const auto hit = sphere_hit(camera, x, y, kSize)) {
                    const double along = glm::dot(glm::reflect(hit->second, hit->first), sun);
                    if (along > best) best = along, expected = glm::dvec2(x, y);
                }
        const glm::dvec2 seen = sum / double(count);
        EXPECT_LT(glm::length(seen - expected), 3.0) << "rotation " << rotation << ": highlight at " << seen.x << ","
                                                     << seen.y << ", the CPU says " << expected.x << "," << expected.y;
    }
}

// Every mode gives forward's picture with an environment on (Blinn-Phong demo with point lights, and glTF spheres
// of every metal and roughness), not blank.
TEST_F(Environment, EveryModeMatchesForward) {
    Scene demo = make_demo_scene(assets());  // its own point lights: multipass rounds once per light
    demo.environment.map = sky_map();
    std::vector<Material> materials;
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.1f, 0.5f, 0.9f}) materials.push_back(white_pbr(metallic, roughness));
    Scene spheres = single_mesh_scene("env_spheres", make_sphere(1.0f, 48, 24, materials));
    spheres.environment.map = sky_map();
    spheres.environment.rotation_degrees = 30.0f;
    const Camera sphere_camera = camera_looking_at_origin(4.0f, 40.0f);
    for (const auto& [name, scene, camera] :
         {std::tuple{"demo", &demo, demo.camera}, std::tuple{"spheres", &spheres, sphere_camera}}) {
        RenderSettings settings;
        settings.mode = ModeOverride::AllForward;
        settings.background = Background::Environment;
        const Image reference = render(*scene, camera, settings, 160, 90);
        expect_not_blank(std::string(name) + "_forward", reference, 0.2);
        for (const RenderModeInfo& m : render_modes()) {
            if (!m.uniform() || &m == &forward_mode()) continue;
            RenderSettings s = settings;
            apply_mode(m, s);
            render(*scene, camera, s, 160, 90);  // culled modes: the second frame has its lists grown
            EXPECT_IMAGES_CLOSE(std::string(name) + "_" + m.name, reference, render(*scene, camera, s, 160, 90),
                                m.tolerance.channel, m.tolerance.fraction);
        }
    }
}

// Transparent background: alpha 0 exactly where nothing is drawn, 1 on opaque surfaces, forward and deferred; the
// environment background covers exactly the pixels geometry does not.
TEST_F(Environment, TransparentAndEnvironmentBackgrounds) {
    Scene scene = single_mesh_scene("env_background_sphere", make_sphere(1.0f, 48, 24, {white_pbr(0.0f, 0.5f)}));
    scene.environment.map = uniform_;
    scene.environment.intensity = 0.5f;
    const Camera camera = camera_looking_at_origin(4.0f, 40.0f);
    for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred}) {
        RenderSettings settings;
        settings.mode = mode;
        settings.background = Background::Transparent;
        const Image transparent = render(scene, camera, settings, 96, 96);
        settings.background = Background::Environment;
        const Image environment = render(scene, camera, settings, 96, 96);
        settings.background = Background::Color;
        settings.clear_color = glm::vec3(1.0f, 0.0f, 0.0f);
        const Image red = render(scene, camera, settings, 96, 96);
        int covered = 0, uncovered = 0;
        for (int y = 0; y < 96; ++y)
            for (int x = 0; x < 96; ++x) {
                const std::uint8_t a = transparent.at(x, y)[3];
                ASSERT_TRUE(a == 0 || a == 255) << x << "," << y << ": alpha " << int(a);
                const bool drawn = red.at(x, y)[0] != 255 || red.at(x, y)[1] != 0;  // not the red clear
                EXPECT_EQ(a == 255, drawn) << x << "," << y;
                (a == 255 ? covered : uncovered)++;
                if (a == 0) {  // the uniform background: 0.5 linear, sRGB 188
                    EXPECT_NEAR(environment.at(x, y)[1], 188, 1) << x << "," << y;
                    EXPECT_EQ(environment.at(x, y)[3], 255);
                }
            }
        EXPECT_GT(covered, 2000);
        EXPECT_GT(uncovered, 2000);
    }
}

}  // namespace
}  // namespace lucerna::test
