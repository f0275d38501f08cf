// Invariants of the material model: pairs of renders that must be identical (or within a stated tolerance).
#include <gtest/gtest.h>

#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

class MaterialInvariants : public GlTest {
protected:
    // A 4x4 plane facing the camera, lit by a nearby point light (so the specular highlight is on screen), a
    // directional light and ambient.
    Image render_plane(const Material& material, const RenderSettings& settings = {}) {
        const Scene scene =
            lit_plane_scene(::testing::UnitTest::GetInstance()->current_test_info()->name(), material, 4.0f,
                            {.point_position = {0.4f, 0.3f, 1.2f},
                             .point_radius = 4.0f,
                             .point_color = {1.0f, 0.9f, 0.8f},
                             .point_intensity = 1.2f,
                             .sun_direction = glm::normalize(glm::vec3(-0.3f, 0.5f, 1.0f)),
                             .sun_intensity = 0.4f});
        return render(scene, camera_looking_at_origin(5.0f, 30.0f), settings, 96, 96);
    }
    static TextureMap texture(const std::string& name, Image image) {
        return test_texture(assets(), name, std::move(image));
    }
    static Material base_material() {
        Material m;
        m.name = "test";
        m.diffuse = glm::vec3(0.7f, 0.5f, 0.3f);
        m.specular = glm::vec3(0.8f);
        m.shininess = 40.0f;
        return m;
    }
};

// 128/255 decodes to 0.0039 rather than 0 in x and y, a tilt of 0.32 degrees: inside the specular highlight
// (shininess 40) that moves a pixel by up to 2/255, so the tolerance is 2 on every pixel.
TEST_F(MaterialInvariants, FlatNormalMapEqualsNoNormalMap) {
    Material plain = base_material();
    Material mapped = plain;
    mapped.normal_map = texture("test:flat128", make_solid(8, {128, 128, 255, 255}));
    for (TangentMode mode : {TangentMode::Derivative, TangentMode::Vertex}) {
        RenderSettings settings;
        settings.toggles.override_tangents = true;
        settings.toggles.tangents = mode;
        const Image a = render_plane(plain, settings);
        const Image b = render_plane(mapped, settings);
        EXPECT_IMAGES_CLOSE(mode == TangentMode::Vertex ? "flat_normal_vertex" : "flat_normal_derivative", a, b, 2,
                            0.0);
    }
}

// Normal factor 0 gives exactly the geometric normal: bit-identical images, even with a strong normal map.
TEST_F(MaterialInvariants, NormalFactorZeroEqualsNoNormalMap) {
    Material plain = base_material();
    Material mapped = plain;
    mapped.normal_map = texture("test:bricks_normal_nf0", make_brick_normal({.size = 64, .rows = 4, .columns = 2}));
    mapped.normal_factor = 0.0f;
    EXPECT_IMAGES_CLOSE("normal_factor_zero", render_plane(plain), render_plane(mapped), 0, 0.0);
    // ...and the map does change the picture when the factor is 1 (so the test above could fail).
    mapped.normal_factor = 1.0f;
    EXPECT_GT(compare_images(render_plane(plain), render_plane(mapped), 2).fraction_over, 0.05);
}

// A black specular map multiplies Ks by 0: identical to Ks = 0.
TEST_F(MaterialInvariants, BlackSpecularMapEqualsZeroKs) {
    Material with_map = base_material();
    with_map.specular_map = texture("test:black_spec", make_solid(8, {0, 0, 0, 255}));
    Material zero_ks = base_material();
    zero_ks.specular = glm::vec3(0.0f);
    EXPECT_IMAGES_CLOSE("black_specular_map", render_plane(with_map), render_plane(zero_ks), 0, 0.0);
    // The highlight is really there without the map.
    EXPECT_GT(compare_images(render_plane(base_material()), render_plane(zero_ks), 4).fraction_over, 0.01);
}

// --no-specular-maps ignores the map: same as a white map.
TEST_F(MaterialInvariants, SpecularMapToggleIgnoresMap) {
    Material with_map = base_material();
    with_map.specular_map = texture("test:black_spec_toggle", make_solid(8, {0, 0, 0, 255}));
    RenderSettings off;
    off.toggles.specular_maps = false;
    EXPECT_IMAGES_CLOSE("specular_toggle", render_plane(with_map, off), render_plane(base_material()), 0, 0.0);
}

// UV scale (2,2) on a 2x2 checker equals a 4x4 checker. Both textures are magnified (4 texels per cell, 16 px cells on
// screen), so both sample mip level 0 through the same bilinear footprint; only UV arithmetic rounding differs.
TEST_F(MaterialInvariants, TilingTwiceA2x2CheckerEqualsA4x4Checker) {
    const glm::u8vec4 light{230, 230, 230, 255}, dark{30, 60, 90, 255};
    Material tiled = base_material();
    tiled.diffuse = glm::vec3(1.0f);
    tiled.diffuse_map = texture("test:checker2", make_checker(8, 2, light, dark));
    tiled.uv_scale = glm::vec2(2.0f);
    Material fine = tiled;
    fine.diffuse_map = texture("test:checker4", make_checker(16, 4, light, dark));
    fine.uv_scale = glm::vec2(1.0f);
    EXPECT_IMAGES_CLOSE("tiling_checker", render_plane(tiled), render_plane(fine), 1, 0.001);
    // Tiling changes the picture (the test can fail): scale 1 on the 2x2 checker is different.
    Material untiled = tiled;
    untiled.uv_scale = glm::vec2(1.0f);
    EXPECT_GT(compare_images(render_plane(untiled), render_plane(fine), 8).fraction_over, 0.2);
}

// The UV scale applies to the normal map as well: a tiled normal map equals a pre-tiled one.
TEST_F(MaterialInvariants, TilingAppliesToNormalMaps) {
    Material tiled = base_material();
    tiled.normal_map = texture("test:bricks_n_32", make_brick_normal({.size = 32, .rows = 2, .columns = 1}));
    tiled.uv_scale = glm::vec2(2.0f);
    Material fine = base_material();
    fine.normal_map = texture("test:bricks_n_64", make_brick_normal({.size = 64, .rows = 4, .columns = 2}));
    EXPECT_IMAGES_CLOSE("tiling_normal_map", render_plane(tiled), render_plane(fine), 2, 0.002);
}

// A missing texture renders the magenta placeholder, not black or the diffuse colour.
TEST_F(MaterialInvariants, MissingTextureShowsPlaceholder) {
    Material m = base_material();
    m.diffuse = glm::vec3(1.0f);
    m.diffuse_map = TextureMap{.name = "nope.png", .path = "/nonexistent/nope.png"};
    Scene scene = single_mesh_scene("missing_texture", make_plane(4.0f, 4.0f, m));
    EXPECT_TRUE(scene.diagnostics.contains("nope.png"));
    scene.ambient = glm::vec3(1.0f);
    const Image image = render(scene, camera_looking_at_origin(5.0f), {}, 64, 64);
    int magenta = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const auto* p = image.at(x, y);
            if (p[0] > 200 && p[1] < 40 && p[2] > 200) ++magenta;
        }
    EXPECT_GT(magenta, 64 * 64 / 4);
}

// A grey height map in the bump slot is reported and not shaded as a normal map (it would tilt every normal).
TEST_F(MaterialInvariants, HeightMapInBumpSlotIsReportedAndIgnored) {
    Material m = base_material();
    m.normal_map = texture("test:height_map", make_checker(16, 4, {200, 200, 200, 255}, {60, 60, 60, 255}));
    Diagnostics diagnostics;
    const SceneMaterial resolved = make_scene_material(m, assets().images, diagnostics);
    EXPECT_EQ(resolved.maps.normal, nullptr);
    EXPECT_EQ(resolved.desc.bump_kind, BumpKind::HeightMap);
    EXPECT_TRUE(diagnostics.contains("height map")) << (diagnostics.empty() ? "" : diagnostics.items()[0].text());
    EXPECT_IMAGES_CLOSE("height_map_ignored", render_plane(m), render_plane(base_material()), 0, 0.0);
}

// A material is set once per run of draws that use it: the draw lists are sorted by material, so two objects that
// share their materials (one handle each, in Scene::materials) change material twice for four draws.
TEST_F(MaterialInvariants, MaterialIsSetOncePerMaterialRun) {
    Scene scene = single_mesh_scene("runs", make_two_material_quad(1.0f, base_material(), base_material()));
    render(scene, camera_looking_at_origin(5.0f), {}, 32, 32);
    EXPECT_EQ(renderer().stats().draw_calls, 2);  // two sets, one draw each
    EXPECT_EQ(renderer().stats().material_changes, 2);

    SceneObject twin = scene.objects[0];  // same mesh, same material handles
    twin.transform.translation.x = 0.5f;
    scene.objects.push_back(twin);
    render(scene, camera_looking_at_origin(5.0f), {}, 32, 32);
    EXPECT_EQ(renderer().stats().draw_calls, 4);
    EXPECT_EQ(renderer().stats().material_changes, 2);
}

}  // namespace
}  // namespace lucerna::test
