// Image-based lighting (docs/environment.md): the white furnace, agreement of the render paths, the background.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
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

double srgb_to_linear(std::uint8_t v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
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
    Image furnace(float metallic, float roughness, ModeOverride mode, bool compensation = true) {
        Scene scene = single_mesh_scene("furnace_" + std::to_string(metallic) + "_" + std::to_string(roughness),
                                        make_sphere(1.0f, 48, 24, {white_pbr(metallic, roughness)}));
        scene.environment.name = "uniform";
        scene.environment.map = uniform_;
        scene.environment.intensity = 0.5f;
        RenderSettings settings;
        settings.mode = mode;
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
                    const double ratio = srgb_to_linear(p[c]) / 0.5;
                    r.worst = std::max(r.worst, std::abs(ratio - 1.0));
                    r.mean += ratio;
                }
                ++r.pixels;
            }
        r.mean /= std::max(3 * r.pixels, 1);
        return r;
    }
    std::shared_ptr<const FloatImage> uniform_ = constant_map(glm::vec3(1.0f));
};

// White furnace: a white sphere under a uniform environment disappears into it, whatever its metal and roughness,
// in forward and deferred. Without the multiple-scattering compensation a rough metal loses energy and fails.
TEST_F(Environment, WhiteFurnaceSpheresMatchTheBackgroundInEveryPath) {
    for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred})
        for (float metallic : {0.0f, 1.0f})
            for (float roughness : {0.05f, 0.5f, 1.0f}) {
                const Ratio r = furnace_ratio(furnace(metallic, roughness, mode));
                SCOPED_TRACE(::testing::Message() << "mode " << int(mode) << " metallic " << metallic
                                                  << " roughness " << roughness << " mean " << r.mean);
                std::printf("furnace mode %d metallic %.0f roughness %.2f: worst %.4f mean %.4f\n", int(mode), metallic, roughness, r.worst, r.mean);
                EXPECT_GT(r.pixels, 2000);  // the sphere is there (not a blank picture)
                EXPECT_LT(r.worst, 0.03);
            }
    const Ratio uncompensated = furnace_ratio(furnace(1.0f, 1.0f, ModeOverride::AllForward, false));
    std::printf("uncompensated mean %.4f worst %.4f\n", uncompensated.mean, uncompensated.worst);
    EXPECT_GT(uncompensated.pixels, 2000);
    EXPECT_LT(uncompensated.mean, 0.97) << "without compensation a rough metal must lose energy";
}

}  // namespace
}  // namespace lucerna::test
