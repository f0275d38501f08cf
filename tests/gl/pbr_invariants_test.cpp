// Invariants of glTF metallic-roughness materials: pairs of renders that must agree, forward = deferred, MASK.
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

class PbrInvariants : public GlTest {
protected:
    Image render_plane(const Material& material, const RenderSettings& settings = {}) {
        const Scene scene =
            lit_plane_scene(::testing::UnitTest::GetInstance()->current_test_info()->name(), material, 4.0f,
                            {.point_position = {0.4f, 0.3f, 1.2f},
                             .point_radius = 4.0f,
                             .point_color = {1.0f, 0.9f, 0.8f},
                             .point_intensity = 3.0f,
                             .sun_direction = glm::normalize(glm::vec3(-0.3f, 0.5f, 1.0f)),
                             .sun_intensity = 1.5f});
        return render(scene, camera_looking_at_origin(5.0f, 30.0f), settings, 96, 96);
    }
    static TextureMap texture(const std::string& name, Image image) {
        return test_texture(assets(), name, std::move(image), true);
    }
    static Material base_material() {
        Material m;
        m.name = "pbr";
        m.shading = ShadingModel::MetallicRoughness;
        m.base_color = glm::vec4(0.7f, 0.5f, 0.3f, 1.0f);
        m.metallic = 0.2f;
        m.roughness = 0.5f;
        return m;
    }
    static int lit_pixels(const Image& image) {
        int lit = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) lit += image.at(x, y)[0] + image.at(x, y)[1] > 8 ? 1 : 0;
        return lit;
    }
};

TEST_F(PbrInvariants, NormalScaleZeroEqualsNoNormalMap) {
    Material plain = base_material();
    Material mapped = plain;
    mapped.normal_map =
        texture("test:pbr_tilt", make_constant_normal_map(4, glm::normalize(glm::vec3(0.5f, 0.2f, 1.0f))));
    mapped.normal_factor = 0.0f;
    EXPECT_IMAGES_CLOSE("pbr_normal_scale_zero", render_plane(plain), render_plane(mapped), 0, 0.0);
    // The map does change the picture at scale 1 (the test can fail).
    mapped.normal_factor = 1.0f;
    EXPECT_GT(compare_images(render_plane(plain), render_plane(mapped), 4).fraction_over, 0.2);
}

// KHR_texture_transform scale 2 on a 2x2 checker equals a 4x4 checker (nearest sampling, per-texture transform).
TEST_F(PbrInvariants, TextureTransformScaleTwoOnA2x2CheckerEqualsA4x4Checker) {
    const glm::u8vec4 light{230, 230, 230, 255}, dark{30, 60, 90, 255};
    Material tiled = base_material();
    tiled.base_color = glm::vec4(1.0f);
    tiled.diffuse_map = texture("test:pbr_checker2", make_checker(8, 2, light, dark));
    tiled.diffuse_map->scale = glm::vec2(2.0f);
    tiled.diffuse_map->sampler.mag_filter = TextureFilter::Nearest;
    Material fine = tiled;
    fine.diffuse_map = texture("test:pbr_checker4", make_checker(16, 4, light, dark));
    fine.diffuse_map->sampler.mag_filter = TextureFilter::Nearest;
    EXPECT_IMAGES_CLOSE("pbr_texture_transform", render_plane(tiled), render_plane(fine), 1, 0.01);
    Material untiled = tiled;
    untiled.diffuse_map->scale = glm::vec2(1.0f);
    EXPECT_GT(compare_images(render_plane(untiled), render_plane(fine), 8).fraction_over, 0.2);
}

// MASK: alpha below the cutoff is discarded (nothing drawn), above it drawn opaque; forward and deferred.
TEST_F(PbrInvariants, MaskDiscardsBelowCutoffAndKeepsAbove) {
    for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred}) {
        RenderSettings settings;
        settings.mode = mode;
        Material below = base_material();
        below.alpha_mode = AlphaMode::Mask;
        below.alpha_cutoff = 0.5f;
        below.base_color.a = 0.45f;
        Material above = below;
        above.base_color.a = 0.55f;
        Material opaque = below;
        opaque.alpha_mode = AlphaMode::Opaque;
        EXPECT_EQ(lit_pixels(render_plane(below, settings)), 0) << int(mode);
        const Image kept = render_plane(above, settings);
        EXPECT_GT(lit_pixels(kept), 96 * 96 / 2) << int(mode);
        EXPECT_IMAGES_CLOSE("pbr_mask_above", kept, render_plane(opaque, settings), 0, 0.0);
    }
}

// A MASK quad with a checker of kept and cut-away texels in front of a plane: every mode equals forward without a
// depth pre-pass, so the pre-passes (forward's --depth-prepass, the tiled modes' own) write no depth where the
// texels are cut away and the plane shows through the holes, and the tile depth ranges include it.
TEST_F(PbrInvariants, MaskHolesShowWhatIsBehindInEveryMode) {
    Material back = base_material();
    back.base_color = glm::vec4(0.8f, 0.2f, 0.1f, 1.0f);
    Material front = base_material();
    front.base_color = glm::vec4(0.2f, 0.6f, 0.9f, 1.0f);
    front.alpha_mode = AlphaMode::Mask;
    front.alpha_cutoff = 0.5f;
    front.double_sided = true;
    front.diffuse_map = texture("test:mask_holes", make_checker(64, 4, {255, 255, 255, 255}, {255, 255, 255, 0}));
    front.diffuse_map->sampler.mag_filter = TextureFilter::Nearest;
    PlaneLights lights;
    lights.point_position = glm::vec3(0.4f, 0.3f, 1.5f);
    lights.point_radius = 4.0f;
    Scene scene = lit_plane_scene("mask_holes", back, 4.0f, lights);
    Scene quad = single_mesh_scene("mask_holes_quad", make_plane(2.0f, 2.0f, front));
    quad.objects[0].transform.translation = glm::vec3(0.0f, 0.0f, 0.6f);
    scene.append(std::move(quad));
    const Camera camera = camera_looking_at_origin(5.0f, 30.0f);
    const Image reference = render(scene, camera, {}, 96, 96);
    expect_not_blank("mask_holes", reference, 0.5);
    // Through the holes: the plane's red; on the kept texels: the quad's blue. Both in view.
    int red = 0, blue = 0;
    for (int y = 30; y < 66; ++y)
        for (int x = 30; x < 66; ++x) {
            const std::uint8_t* p = reference.at(x, y);
            red += p[0] > p[2] + 40 ? 1 : 0;
            blue += p[2] > p[0] + 40 ? 1 : 0;
        }
    EXPECT_GT(red, 36 * 36 / 5);
    EXPECT_GT(blue, 36 * 36 / 5);
    RenderSettings prepass;
    prepass.depth_prepass = true;
    EXPECT_IMAGES_CLOSE("mask_holes_prepass", render(scene, camera, prepass, 96, 96), reference, 1, 0.0);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings settings;
        apply_mode(*mode, settings);
        EXPECT_IMAGES_CLOSE(std::string("mask_holes_") + mode->name, render(scene, camera, settings, 96, 96), reference,
                            2, 0.002);
    }
}

// Single-sided materials cull back faces; double-sided ones show them lit with the flipped normal.
TEST_F(PbrInvariants, SingleSidedCullsBackFaces) {
    Material single = base_material();
    Material both = single;
    both.double_sided = true;
    Scene scene = single_mesh_scene("pbr_backface", make_plane(4.0f, 4.0f, single));
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = glm::vec3(0, 0, -1);
    scene.lights = {sun};
    scene.ambient = glm::vec3(0.1f);
    Camera behind = camera_looking_at_origin(5.0f, 30.0f);
    behind.eye = -behind.eye;
    EXPECT_EQ(lit_pixels(render(scene, behind, {}, 64, 64)), 0);
    scene.materials[0].desc.double_sided = true;
    EXPECT_GT(lit_pixels(render(scene, behind, {}, 64, 64)), 64 * 64 / 2);
}

// Forward and deferred give the same picture for glTF materials (maps, metal, MASK), within 3/255 on 0.5 % of
// pixels: the G-buffer's 8-bit metallic/roughness/occlusion and the point light's float accumulation.
TEST_F(PbrInvariants, ForwardEqualsDeferred) {
    Material m = base_material();
    m.diffuse_map = texture("test:pbr_parity_checker", make_checker(16, 4, {230, 200, 150, 255}, {40, 90, 160, 120}));
    m.metallic_roughness_map = texture("test:pbr_parity_mr", make_checker(16, 2, {0, 60, 255, 255}, {0, 200, 30, 255}));
    m.occlusion_map = texture("test:pbr_parity_ao", make_checker(8, 2, {255, 0, 0, 255}, {120, 0, 0, 255}));
    m.metallic = 1.0f;
    m.roughness = 1.0f;
    for (AlphaMode alpha : {AlphaMode::Opaque, AlphaMode::Mask}) {
        m.alpha_mode = alpha;
        RenderSettings forward, deferred;
        forward.mode = ModeOverride::AllForward;
        deferred.mode = ModeOverride::AllDeferred;
        const Image a = render_plane(m, forward), b = render_plane(m, deferred);
        EXPECT_GT(lit_pixels(a), 96 * 96 / 4);
        EXPECT_IMAGES_CLOSE(alpha == AlphaMode::Mask ? "pbr_parity_mask" : "pbr_parity", a, b, 3, 0.005);
    }
}

}  // namespace
}  // namespace lucerna::test
