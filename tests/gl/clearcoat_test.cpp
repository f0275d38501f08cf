// KHR_materials_clearcoat (Material::clearcoat, clearcoat_roughness, their maps and the coat's normal map):
// invariants that hold in every mode. Over a base that reflects nothing (black, KHR_materials_specular weight 0) the
// picture is the coat alone, so: the base's normal map leaves it unchanged (the coat keeps the geometric normal), a
// flat coat normal map equals none, a factor 0 or a black clearcoat map is no coat, and a map equals the factor it
// encodes. Coated materials are drawn forward in the deferred modes with the same picture. The CPU probe of the
// layering is PbrProbe.ClearcoatLayersItsLobeByItsFresnel; its energy, Environment.CoatedWhiteFurnace...
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

class Clearcoat : public GlTest {
protected:
    // Only the coat shows: a black base without a specular lobe.
    static Material coat_only(const std::string& name, float clearcoat = 1.0f, float roughness = 0.2f) {
        Material m = black_dielectric(name, 0.5f);
        m.specular_weight = 0.0f;
        m.clearcoat = clearcoat;
        m.clearcoat_roughness = roughness;
        return m;
    }
    static Image shade(const Material& m, const RenderModeInfo& mode = forward_mode()) {
        RenderSettings settings;
        apply_mode(mode, settings);
        return render(lit_plane_scene(m.name, m, 6.0f, specular_lobe_lights(4.0f)), camera_looking_at_origin(3.0f),
                      settings, 96, 96);
    }
    TextureMap texture(const std::string& name, Image image) { return test_texture(assets(), name, std::move(image)); }
};

TEST_F(Clearcoat, FactorZeroOrABlackMapIsNoCoat) {
    auto visible = [](const std::string& name, float clearcoat) {
        Material m = coat_only(name, clearcoat);
        m.base_color = glm::vec4(0.4f, 0.3f, 0.2f, 1.0f);
        m.specular_weight = 1.0f;
        return m;
    };
    const Image none = shade(visible("coat_none", 0.0f));
    expect_not_blank("coat_none", none, 0.3);
    EXPECT_GT(compare_images(shade(visible("coat_on", 1.0f)), none, 8).fraction_over, 0.05) << "a coat shows";
    Material masked = visible("coat_masked", 1.0f);
    masked.clearcoat_map = texture("test:coat_black", make_solid(4, {0, 0, 0, 255}));
    EXPECT_IMAGES_CLOSE("coat_masked", shade(masked), none, 1, 0.0);
}

TEST_F(Clearcoat, MapsEqualTheFactorsTheyEncode) {
    // clearcoatTexture R and clearcoatRoughnessTexture G, linear: 153/255 = 0.6 and 102/255 = 0.4.
    const Image by_factor = shade(coat_only("coat_factor", 0.6f, 0.4f));
    expect_not_blank("coat_factor", by_factor, 0.3);
    Material mapped = coat_only("coat_mapped", 1.0f, 1.0f);
    mapped.clearcoat_map = texture("test:coat_r153", make_solid(4, {153, 0, 0, 255}));
    mapped.clearcoat_roughness_map = texture("test:coat_g102", make_solid(4, {0, 102, 0, 255}));
    EXPECT_IMAGES_CLOSE("coat_maps", shade(mapped), by_factor, 1, 0.0);
}

// A rough coat (0.5): 128/255 is not exactly 0.5, and a flat map tilts a sharp highlight measurably.
TEST_F(Clearcoat, TheCoatKeepsTheGeometricNormalUnlessItHasItsOwnMap) {
    auto coat = [](const std::string& name) { return coat_only(name, 1.0f, 0.5f); };
    const Image smooth = shade(coat("coat_smooth"));
    // The base's normal map tilts the base, which shows nothing here: the coat must not follow it.
    Material base_bumped = coat("coat_base_bumped");
    base_bumped.normal_map =
        texture("test:coat_tilt", make_constant_normal_map(4, glm::normalize(glm::vec3(0.5f, 0, 1))));
    EXPECT_IMAGES_CLOSE("coat_base_bumped", shade(base_bumped), smooth, 1, 0.0);
    // A flat coat normal map is no map; a tilted one moves the coat's highlight.
    Material flat = coat("coat_flat_map");
    flat.clearcoat_normal_map = texture("test:coat_flat", make_constant_normal_map(4, {0, 0, 1}));
    EXPECT_IMAGES_CLOSE("coat_flat_map", shade(flat), smooth, 2, 0.001);
    Material tilted = coat("coat_tilted_map");
    tilted.clearcoat_normal_map = base_bumped.normal_map;
    const ImageDiff moved = compare_images(shade(tilted), smooth, 8);
    EXPECT_GT(moved.fraction_over, 0.05) << "the coat's own normal map is used";
    // Its scale: 0 flattens it again.
    tilted.name = "coat_tilted_scale0";
    tilted.clearcoat_normal_scale = 0.0f;
    EXPECT_IMAGES_CLOSE("coat_tilted_scale0", shade(tilted), smooth, 2, 0.001);
}

TEST_F(Clearcoat, DrawnForwardInTheDeferredModesWithTheSamePicture) {
    Material m = coat_only("coat_modes", 0.8f, 0.3f);
    m.base_color = glm::vec4(0.3f, 0.5f, 0.2f, 1.0f);
    m.specular_weight = 1.0f;
    const Image reference = shade(m);
    expect_not_blank("coat_modes_forward", reference, 0.5);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        EXPECT_IMAGES_CLOSE(std::string("coat_modes_") + mode->name, shade(m, *mode), reference, 2, 0.001);
        bool coat_program = false;
        for (const PlannedPass& step : renderer().last_plan().steps) {
            EXPECT_STRNE(step.name(), "gbuffer") << mode->name << ": the material is drawn forward";
            for (const std::string& define : step.program.defines)
                if (define == "CLEARCOAT") {
                    coat_program = true;
                    EXPECT_EQ(step.program.fragment, "forward.frag") << step.name();
                }
        }
        EXPECT_TRUE(coat_program) << mode->name;
    }
}

}  // namespace
}  // namespace lucerna::test
