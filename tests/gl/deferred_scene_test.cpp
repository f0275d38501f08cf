// Deferred-specific behaviour: occlusion between forward and deferred meshes, transparency over deferred meshes,
// light volumes containing the camera, lights outside the view, and G-buffer probe values.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

class DeferredScene : public GlTest {
protected:
    // A red deferred plane at z = 0 and a green forward plane at `green_z`, both 2x2 but the green one offset right,
    // so their overlap is the middle of the image.
    static Scene two_planes(float green_z, RenderMode green_mode, float green_opacity = 1.0f) {
        Material red{.name = "red", .diffuse = {1, 0, 0}};
        Material green{.name = "green", .diffuse = {0, 1, 0}};
        green.opacity = green_opacity;
        Scene scene = single_mesh_scene("red_plane", make_plane(2.0f, 2.0f, red));
        scene.objects[0].mesh.render_mode = RenderMode::Deferred;
        scene.objects[0].transform.translation = glm::vec3(-0.5f, 0, 0);
        Scene other = single_mesh_scene("green_plane", make_plane(2.0f, 2.0f, green));
        other.objects[0].mesh.render_mode = green_mode;
        other.objects[0].transform.translation = glm::vec3(0.5f, 0, green_z);
        // Handles index the scene's own materials: move the green one over.
        for (MaterialHandle& h : other.objects[0].mesh.materials) h = scene.add_material(other.materials[h]);
        scene.objects.push_back(std::move(other.objects[0]));
        scene.ambient = glm::vec3(1.0f);  // unlit: colour = albedo
        return scene;
    }
    static const std::uint8_t* centre(const Image& image) { return image.at(image.width / 2, image.height / 2); }
};

TEST_F(DeferredScene, ForwardMeshInFrontOfDeferredOccludesIt) {
    const Image image = render(two_planes(0.5f, RenderMode::Forward), camera_looking_at_origin(6.0f), {}, 64, 64);
    EXPECT_GT(centre(image)[1], 250);
    EXPECT_LT(centre(image)[0], 5);
}

TEST_F(DeferredScene, ForwardMeshBehindDeferredIsOccluded) {
    const Image image = render(two_planes(-0.5f, RenderMode::Forward), camera_looking_at_origin(6.0f), {}, 64, 64);
    EXPECT_GT(centre(image)[0], 250);
    EXPECT_LT(centre(image)[1], 5);
    // ...but still visible where nothing covers it (right edge).
    EXPECT_GT(image.at(56, 32)[1], 200);
}

TEST_F(DeferredScene, TransparentQuadOverDeferredMeshBlends) {
    const Image image =
        render(two_planes(0.5f, RenderMode::Deferred, 0.5f), camera_looking_at_origin(6.0f), {}, 64, 64);
    // 50% green over red in linear light: (0.5, 0.5, 0) -> sRGB 188.
    const int expected = to_srgb_byte(0.5);
    EXPECT_NEAR(centre(image)[0], expected, 2);
    EXPECT_NEAR(centre(image)[1], expected, 2);
}

TEST_F(DeferredScene, LightVolumeContainingTheCameraStillLights) {
    Material white{.name = "white", .diffuse = glm::vec3(0.8f)};
    Scene scene = single_mesh_scene("lit_plane_deferred", make_plane(4.0f, 4.0f, white));
    scene.objects[0].mesh.render_mode = RenderMode::Deferred;
    Light light;
    light.position = glm::vec3(0, 0, 2.0f);
    light.radius = 8.0f;  // the camera at z = 4 is inside
    scene.lights = {light};
    RenderSettings settings;
    settings.mode = ModeOverride::AllDeferred;
    const Image deferred = render(scene, camera_looking_at_origin(4.0f), settings, 64, 64);
    settings.mode = ModeOverride::AllForward;
    const Image forward = render(scene, camera_looking_at_origin(4.0f), settings, 64, 64);
    EXPECT_GT(centre(deferred)[0], 100);
    EXPECT_IMAGES_CLOSE("camera_inside_volume", forward, deferred, 2, 0.0);
}

TEST_F(DeferredScene, LightOutsideTheViewChangesNothing) {
    Material white{.name = "white", .diffuse = glm::vec3(0.8f)};
    Scene scene = single_mesh_scene("plane_far_light", make_plane(4.0f, 4.0f, white));
    scene.objects[0].mesh.render_mode = RenderMode::Deferred;
    scene.ambient = glm::vec3(0.2f);
    RenderSettings settings;
    settings.mode = ModeOverride::AllDeferred;
    const Image without = render(scene, camera_looking_at_origin(4.0f), settings, 64, 64);
    Light far_away;
    far_away.position = glm::vec3(50, 0, 0);
    far_away.radius = 3.0f;
    far_away.intensity = 100.0f;
    scene.lights = {far_away};
    const Image with = render(scene, camera_looking_at_origin(4.0f), settings, 64, 64);
    EXPECT_IMAGES_CLOSE("light_outside_view", without, with, 0, 0.0);
}

TEST_F(DeferredScene, GBufferViewsReadExpectedValues) {
    Material m{.name = "probe", .diffuse = {0.25f, 0.5f, 0.75f}, .specular = {0.5f, 0.5f, 0.5f}};
    Scene scene = single_mesh_scene("gbuffer_probe", make_plane(4.0f, 4.0f, m));
    for (ModeOverride mode : {ModeOverride::AllDeferred, ModeOverride::AllForward}) {
        RenderSettings settings;
        settings.mode = mode;
        settings.view = ViewMode::Normal;
        // A plane facing +Z reads normal (0,0,1) -> (128,128,255) within the encoding error (16-bit octahedral
        // normals: < 0.01 degrees, far below one 8-bit step).
        Image image = render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        EXPECT_NEAR(centre(image)[0], 128, 1);
        EXPECT_NEAR(centre(image)[1], 128, 1);
        EXPECT_NEAR(centre(image)[2], 255, 1);
        settings.view = ViewMode::Albedo;
        image = render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        EXPECT_NEAR(centre(image)[0], to_srgb_byte(0.25), 1);
        EXPECT_NEAR(centre(image)[1], to_srgb_byte(0.5), 1);
        EXPECT_NEAR(centre(image)[2], to_srgb_byte(0.75), 1);
        settings.view = ViewMode::Specular;
        image = render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        EXPECT_NEAR(centre(image)[0], to_srgb_byte(0.5), 1);
        settings.view = ViewMode::Depth;  // linear depth 0..1 between the near (0.4) and far (40) planes
        image = render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        EXPECT_NEAR(centre(image)[0], int(std::lround((4.0 - 0.4) / (40.0 - 0.4) * 255.0)), 1);
    }
}

TEST_F(DeferredScene, LightCountViewCountsReachingLights) {
    Material m{.name = "count", .diffuse = glm::vec3(0.5f)};
    Scene scene = single_mesh_scene("light_count", make_plane(4.0f, 4.0f, m));
    scene.objects[0].mesh.render_mode = RenderMode::Deferred;
    for (int i = 0; i < 3; ++i) {
        Light l;
        l.position = glm::vec3(0, 0, 0.5f);
        l.radius = 1.0f;  // covers the centre only
        scene.lights.push_back(l);
    }
    for (ModeOverride mode : {ModeOverride::AllDeferred, ModeOverride::AllForward}) {
        RenderSettings settings;
        settings.mode = mode;
        settings.view = ViewMode::LightCount;
        const Image image = render(scene, camera_looking_at_origin(4.0f), settings, 32, 32);
        // 3 lights -> t = 3/32 on the blue-to-green ramp: blue dominant, green rising; corners 0 lights = black.
        EXPECT_GT(centre(image)[2], 200);
        EXPECT_GT(centre(image)[1], 20);
        EXPECT_LT(image.at(1, 1)[2], 5);
    }
}

}  // namespace
}  // namespace lucerna::test
