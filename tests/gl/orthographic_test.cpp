// Orthographic cameras (glTF `orthographic`, Camera::orthographic): the picture's height is exactly 2 ymag whatever
// the distance, the view vector is the one view direction (a lit plane's specular is uniform across it, where a
// perspective camera's varies), and every mode, the culled ones with their light grids of parallel corner lines
// included, draws what forward draws.
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

class Orthographic : public GlTest {};

Camera ortho_camera(float distance, float half_height) {
    Camera c = camera_looking_at_origin(distance);
    c.orthographic = true;
    c.ortho_half_height = half_height;
    c.near_plane = 0.1f;
    c.far_plane = distance + 10.0f;
    return c;
}

// Rows and columns of pixels that differ from the top-left corner's colour (the background).
std::pair<int, int> covered_extent(const Image& image) {
    int rows = 0, cols = 0;
    auto differs = [&](int x, int y) {
        for (int c = 0; c < 3; ++c)
            if (image.at(x, y)[c] != image.at(0, 0)[c]) return true;
        return false;
    };
    for (int y = 0; y < image.height; ++y) {
        bool any = false;
        for (int x = 0; x < image.width; ++x) any |= differs(x, y);
        rows += any;
    }
    for (int x = 0; x < image.width; ++x) {
        bool any = false;
        for (int y = 0; y < image.height; ++y) any |= differs(x, y);
        cols += any;
    }
    return {rows, cols};
}

TEST_F(Orthographic, AUnitQuadCoversExactlyItsShareOfTwoYmagAtAnyDistance) {
    Material m;
    m.name = "ortho_quad";
    m.diffuse = glm::vec3(0.8f);
    PlaneLights lights;
    const Scene scene = lit_plane_scene("ortho_quad", m, 1.0f, lights);  // 1 x 1, centred on the origin
    for (float distance : {2.0f, 9.0f}) {
        // ymag 1: the picture spans 2 units, so the quad covers half its height; 128 x 128 -> 64 rows and columns.
        const Image image = render(scene, ortho_camera(distance, 1.0f), {}, 128, 128);
        const auto [rows, cols] = covered_extent(image);
        EXPECT_EQ(rows, 64) << "distance " << distance;
        EXPECT_EQ(cols, 64) << "distance " << distance;
    }
    // Twice the half height: a quarter.
    const auto [rows, cols] = covered_extent(render(scene, ortho_camera(4.0f, 2.0f), {}, 128, 128));
    EXPECT_EQ(rows, 32);
    EXPECT_EQ(cols, 32);
}

TEST_F(Orthographic, TheViewVectorIsOneDirection) {
    // A shiny plane facing the camera under a directional light and no point light: with one view direction every
    // pixel sees the same half vector, so the picture is one colour; a perspective camera's is not.
    Material m;
    m.name = "ortho_shiny";
    m.diffuse = glm::vec3(0.3f);
    m.specular = glm::vec3(0.8f);
    m.shininess = 20.0f;
    PlaneLights lights;
    lights.point_intensity = 0.0f;
    lights.sun_direction = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f));
    const Scene scene = lit_plane_scene("ortho_shiny", m, 6.0f, lights);
    auto spread = [](const Image& image) {
        int lo = 255, hi = 0;
        for (int y = 16; y < image.height - 16; ++y)
            for (int x = 16; x < image.width - 16; ++x) {
                lo = std::min<int>(lo, image.at(x, y)[1]);
                hi = std::max<int>(hi, image.at(x, y)[1]);
            }
        return hi - lo;
    };
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings settings;
        apply_mode(*mode, settings);
        EXPECT_LE(spread(render(scene, ortho_camera(3.0f, 1.0f), settings, 96, 96)), 1) << mode->name;
    }
    Camera perspective = camera_looking_at_origin(3.0f, 40.0f);
    EXPECT_GE(spread(render(scene, perspective, {}, 96, 96)), 8) << "the perspective picture should vary";
}

TEST_F(Orthographic, EveryModeDrawsWhatForwardDraws) {
    Scene demo = make_demo_scene(assets());
    add_random_point_lights(demo, 96, 4);
    Camera camera = demo.camera;
    camera.orthographic = true;
    camera.ortho_half_height = 0.45f * demo.bounds().radius() * 2.0f;
    camera.near_plane = 0.05f;
    camera.far_plane = glm::length(camera.eye - camera.target) + 3.0f * demo.bounds().radius();
    RenderSettings forward;
    apply_mode(forward_mode(), forward);
    const Image reference = render(demo, camera, forward, 160, 96);
    expect_not_blank("ortho_forward", reference);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings settings;
        apply_mode(*mode, settings);
        // Multipass adds each of the ~100 lights into the 8-bit target, rounding once per light (deferred_parity_test
        // bounds that with the demo's own 6 lights); the view-vector test above covers it.
        if (settings.forward_multipass) continue;
        render(demo, camera, settings, 160, 96);  // the first frame at a light count may overflow (same picture)
        const Image image = render(demo, camera, settings, 160, 96);
        EXPECT_IMAGES_CLOSE(std::string("ortho_") + mode->name, image, reference, 2, 0.001);
        EXPECT_EQ(renderer().stats().light_list_overflowed_cells, 0u) << mode->name;
    }
}

}  // namespace
}  // namespace lucerna::test
