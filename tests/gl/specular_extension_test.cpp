// KHR_materials_ior and KHR_materials_specular (Material::dielectric_f0, specular_weight and their maps): invariants
// that hold in every mode. A black dielectric shows only its specular lobe, so: weight 0 and F0 0 (ior 1) are black;
// a red F0 tints the highlight red; a map equals the factor it encodes. Such materials are drawn forward in the
// deferred modes (the G-buffer keeps no F0 or weight) and look the same there.
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

class SpecularExtension : public GlTest {
protected:
    static Material black_dielectric(const std::string& name) { return test::black_dielectric(name, 0.35f); }
    static Image shade(const Material& m, const RenderModeInfo& mode = forward_mode()) {
        RenderSettings settings;
        apply_mode(mode, settings);
        return render(lit_plane_scene(m.name, m, 6.0f, specular_lobe_lights(3.0f)), camera_looking_at_origin(3.0f),
                      settings, 96, 96);
    }
    static int max_channel(const Image& image, int channel) {
        int m = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) m = std::max<int>(m, image.at(x, y)[channel]);
        return m;
    }
};

TEST_F(SpecularExtension, WeightZeroAndIorOneLeaveABlackDielectricBlack) {
    const Image lobe = shade(black_dielectric("spec_default"));
    EXPECT_GT(max_channel(lobe, 1), 40) << "the default F0 0.04 shows a highlight";
    Material no_weight = black_dielectric("spec_weight0");
    no_weight.specular_weight = 0.0f;
    Material ior_one = black_dielectric("spec_ior1");
    ior_one.dielectric_f0 = glm::vec3(0.0f);  // ((1 - 1) / (1 + 1))^2
    for (const Material& m : {no_weight, ior_one})
        for (const RenderModeInfo* mode : uniform_render_modes()) {
            const Image image = shade(m, *mode);
            for (int c = 0; c < 3; ++c) EXPECT_LE(max_channel(image, c), 1) << m.name << " " << mode->name;
        }
}

TEST_F(SpecularExtension, ARedF0TintsTheHighlightAndAMapEqualsItsFactor) {
    Material red = black_dielectric("spec_red");
    red.dielectric_f0 = glm::vec3(0.04f, 0.0f, 0.0f);
    const Image tinted = shade(red);
    EXPECT_GT(max_channel(tinted, 0), 30);
    EXPECT_LE(max_channel(tinted, 1), 1);
    EXPECT_LE(max_channel(tinted, 2), 1);
    // The same through specularColorTexture (sRGB red: linear (1, 0, 0)) on the default F0.
    Material mapped = black_dielectric("spec_red_map");
    mapped.specular_color_map = test_texture(assets(), "test:spec_red", make_solid(4, {255, 0, 0, 255}));
    EXPECT_IMAGES_CLOSE("spec_color_map", shade(mapped), tinted, 1, 0.0);
    // specularTexture's alpha scales the weight: alpha 0 is weight 0.
    Material clear = black_dielectric("spec_alpha0_map");
    clear.specular_weight_map = test_texture(assets(), "test:spec_alpha0", make_solid(4, {255, 255, 255, 0}));
    const Image none = shade(clear);
    for (int c = 0; c < 3; ++c) EXPECT_LE(max_channel(none, c), 1);
}

TEST_F(SpecularExtension, DrawnForwardInTheDeferredModesWithTheSamePicture) {
    Material m = black_dielectric("spec_modes");
    m.base_color = glm::vec4(0.3f, 0.5f, 0.2f, 1.0f);
    m.dielectric_f0 = glm::vec3(0.11f, 0.09f, 0.02f);
    m.specular_weight = 0.6f;
    const Image reference = shade(m);
    expect_not_blank("spec_modes_forward", reference, 0.5);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        EXPECT_IMAGES_CLOSE(std::string("spec_modes_") + mode->name, shade(m, *mode), reference, 2, 0.001);
        for (const PlannedPass& step : renderer().last_plan().steps)
            EXPECT_STRNE(step.name(), "gbuffer") << mode->name << ": the material is drawn forward";
    }
}

}  // namespace
}  // namespace lucerna::test
