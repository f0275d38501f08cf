// A frame whose materials all use one shading model is drawn with programs built for that model alone
// (ONLY_BLINN_PHONG / ONLY_METALLIC_ROUGHNESS, common/surface.glsl); a frame that mixes them chooses per surface.
// Both must give the same picture: the same plane rendered alone (one model) and with an object of the other model
// behind the camera (mixed, nothing else visible changes).
#include <gtest/gtest.h>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

Material blinn_phong_material() {
    Material m;
    m.name = "blinn-phong";
    m.diffuse = glm::vec3(0.6f, 0.4f, 0.3f);
    m.specular = glm::vec3(0.5f);
    m.shininess = 32.0f;
    return m;
}

Material metallic_roughness_material() {
    Material m;
    m.name = "metallic-roughness";
    m.shading = ShadingModel::MetallicRoughness;
    m.base_color = glm::vec4(0.3f, 0.5f, 0.7f, 1.0f);
    m.metallic = 0.3f;
    m.roughness = 0.4f;
    return m;
}

Scene lit_plane(const std::string& name, const Material& material) {
    Scene scene = single_mesh_scene(name, make_plane(4.0f, 4.0f, material));
    scene.ambient = glm::vec3(0.05f);
    for (int i = 0; i < 3; ++i) {
        Light point;
        point.position = glm::vec3(-0.8f + 0.8f * float(i), 0.3f * float(i), 0.8f);
        point.radius = 3.0f;
        point.color = glm::vec3(1.0f, 0.8f + 0.1f * float(i), 0.7f);
        point.intensity = 2.0f;
        scene.lights.push_back(point);
    }
    return scene;
}

// `scene` plus a plane of `other` material behind the camera (z = +50; the camera looks down -z from z = 5).
Scene with_hidden_plane(Scene scene, const std::string& name, const Material& other) {
    Scene hidden = single_mesh_scene(name, make_plane(1.0f, 1.0f, other));
    hidden.objects.front().transform.translation = glm::vec3(0.0f, 0.0f, 50.0f);
    scene.append(std::move(hidden));
    return scene;
}

class ShadingModelFrames : public GlTest {
protected:
    void expect_mixed_equals_single(const std::string& label, const Material& shown, const Material& hidden) {
        const Scene single = lit_plane("test:sm_" + label, shown);
        const Scene mixed = with_hidden_plane(single, "test:sm_hidden_" + label, hidden);
        const Camera camera = camera_looking_at_origin(5.0f, 30.0f);
        for (ModeOverride mode : {ModeOverride::AllForward, ModeOverride::AllDeferred})
            for (LightCulling culling : {LightCulling::None, LightCulling::Tiled}) {
                RenderSettings settings;
                settings.mode = mode;
                settings.culling = culling;
                const Image a = render(single, camera, settings);
                ASSERT_NE(renderer().resources().shading_model_define(), nullptr);  // one model: constant
                const Image b = render(mixed, camera, settings);
                ASSERT_EQ(renderer().resources().shading_model_define(), nullptr);  // mixed: per surface
                EXPECT_IMAGES_CLOSE(label + (mode == ModeOverride::AllForward ? "_forward" : "_deferred") +
                                        (culling == LightCulling::None ? "" : "_tiled"),
                                    a, b, 0, 0.0);
            }
    }
};

TEST_F(ShadingModelFrames, BlinnPhongAloneEqualsBlinnPhongInAMixedFrame) {
    expect_mixed_equals_single("blinn_phong", blinn_phong_material(), metallic_roughness_material());
}

TEST_F(ShadingModelFrames, MetallicRoughnessAloneEqualsMetallicRoughnessInAMixedFrame) {
    expect_mixed_equals_single("metallic_roughness", metallic_roughness_material(), blinn_phong_material());
}

}  // namespace
}  // namespace lucerna::test
