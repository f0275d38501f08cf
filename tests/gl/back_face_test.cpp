// Back faces of two-sided, normal-mapped surfaces: the whole tangent frame flips with the normal (glTF's sample
// implementation, three.js). Then the back face seen from -C with every light point-reflected through the origin is the
// front face seen from C, mirrored left-right (a point reflection preserves every dot product the shading takes and
// reverses the screen's handedness). A frame in which only N and B flip (the tangent kept) fails this for any normal
// map tilted along the tangent.
#include <gtest/gtest.h>

#include <cmath>

#include "render/render_modes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 64;

Image mirrored(const Image& image) {
    Image out = image;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c) out.at(x, y)[c] = image.at(image.width - 1 - x, y)[c];
    return out;
}

class BackFace : public GlTest {};

TEST_F(BackFace, BackEqualsMirroredFrontInEveryModelTangentMethodAndMode) {
    const glm::vec3 tilt = glm::normalize(glm::vec3(0.45f, 0.25f, 0.85f));  // along the tangent and the bitangent
    const Image map = make_constant_normal_map(4, tilt);
    const TextureMap normal_map = test_texture(assets(), "test:back_face_tilt", map);
    const glm::vec3 eye(0.6f, 0.4f, 4.0f);
    for (const bool gltf : {false, true}) {
        Material m;
        m.name = gltf ? "back_face_pbr" : "back_face_phong";
        m.normal_map = normal_map;
        if (gltf) {
            m.shading = ShadingModel::MetallicRoughness;
            m.base_color = glm::vec4(0.7f, 0.6f, 0.5f, 1.0f);
            m.metallic = 0.3f;
            m.roughness = 0.35f;
            m.double_sided = true;
        } else {
            m.diffuse = glm::vec3(0.6f, 0.5f, 0.4f);
            m.specular = glm::vec3(0.5f);
            m.shininess = 24.0f;
        }
        PlaneLights front_lights;
        front_lights.point_position = {0.8f, -0.5f, 1.2f};
        front_lights.point_color = {1.0f, 0.9f, 0.8f};
        front_lights.sun_direction = glm::normalize(glm::vec3(-0.5f, 0.4f, 1.0f));
        front_lights.sun_color = {0.4f, 0.45f, 0.6f};
        PlaneLights back_lights = front_lights;
        back_lights.point_position = -front_lights.point_position;
        back_lights.sun_direction = -front_lights.sun_direction;
        const Scene front_scene = lit_plane_scene(m.name + "_front", m, 6.0f, front_lights);
        const Scene back_scene = lit_plane_scene(m.name + "_back", m, 6.0f, back_lights);
        Camera front_camera = camera_looking_at_origin(4.0f, 40.0f);
        front_camera.eye = eye;
        Camera back_camera = front_camera;
        back_camera.eye = -eye;
        back_camera.up = -front_camera.up;
        for (const TangentMode tangents : {TangentMode::Derivative, TangentMode::Vertex})
            for (const char* mode : {"forward", "deferred"}) {
                RenderSettings settings;
                apply_mode(render_mode(mode), settings);
                settings.toggles.override_tangents = true;
                settings.toggles.tangents = tangents;
                const std::string what =
                    m.name + (tangents == TangentMode::Vertex ? "_vertex_" : "_derivative_") + mode;
                const Image front = render(front_scene, front_camera, settings, kSize, kSize);
                const Image back = render(back_scene, back_camera, settings, kSize, kSize);
                EXPECT_IMAGES_CLOSE(what, mirrored(front), back, 2, 0.002);
                // The tilt shows: the front differs from the same plane without the normal map.
                Material flat = m;
                flat.normal_map.reset();
                const Image untilted = render(lit_plane_scene(what + "_flat", flat, 6.0f, front_lights), front_camera,
                                              settings, kSize, kSize);
                EXPECT_GT(compare_images(front, untilted, 2).max_difference, 12) << what;
            }
    }
}

}  // namespace
}  // namespace lucerna::test
