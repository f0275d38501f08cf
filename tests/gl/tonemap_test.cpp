// Exposure and tone mapping (the last pass): an emissive-only plane shows exactly its emission, so each operator
// can be checked against its formula on the CPU; debug views and the default settings bypass the pass.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

class Tonemapping : public GlTest {
protected:
    static Image emissive_plane(float emission, const RenderSettings& settings) {
        Material m;
        m.name = "glow";
        m.shading = ShadingModel::MetallicRoughness;
        m.base_color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        m.emission = glm::vec3(emission);
        m.double_sided = true;
        Scene scene = single_mesh_scene("tonemap_plane", make_plane(6.0f, 6.0f, m));
        scene.ambient = glm::vec3(0.0f);
        return render(scene, camera_looking_at_origin(5.0f, 30.0f), settings, 32, 32);
    }
    static int centre(const Image& image) { return image.at(16, 16)[0]; }
};

double khronos_neutral(double c) {  // grey input: the desaturation term does not change a grey
    const double x = c;
    const double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    const double start = 0.76, d = 1.0 - start;
    if (c < start) return c;
    return 1.0 - d * d / (c + d - start);
}

TEST_F(Tonemapping, ExposureScalesAndOperatorsFollowTheirFormulas) {
    RenderSettings none;
    EXPECT_NEAR(centre(emissive_plane(0.3f, none)), to_srgb_byte(0.3), 1);
    RenderSettings brighter;
    brighter.exposure = 1.0f;
    EXPECT_NEAR(centre(emissive_plane(0.3f, brighter)), to_srgb_byte(0.6), 1);
    RenderSettings neutral;
    neutral.tonemap = Tonemap::KhronosNeutral;
    for (float e : {0.05f, 0.3f, 0.9f, 4.0f})
        EXPECT_NEAR(centre(emissive_plane(e, neutral)), to_srgb_byte(khronos_neutral(e)), 1) << e;
    RenderSettings aces;
    aces.tonemap = Tonemap::Aces;
    const int a1 = centre(emissive_plane(1.0f, aces)), a4 = centre(emissive_plane(4.0f, aces));
    EXPECT_LT(a1, 255);  // 1.0 is not clipped
    EXPECT_GT(a4, a1);   // and brighter stays brighter
    EXPECT_LT(a4, 256);
}

TEST_F(Tonemapping, DebugViewsBypassIt) {
    RenderSettings plain, mapped;
    plain.view = mapped.view = ViewMode::Normal;  // (128, 128, 255): not black
    mapped.tonemap = Tonemap::Aces;
    mapped.exposure = 2.0f;
    const Image a = emissive_plane(0.5f, plain);
    EXPECT_GT(centre(a), 100);  // the picture check: the plane fills the view with one normal, so it is one colour
    const ImageDiff diff = compare_images(a, emissive_plane(0.5f, mapped), 0);
    EXPECT_EQ(diff.pixels_over, 0u) << "max difference " << diff.max_difference;
}

}  // namespace
}  // namespace lucerna::test
