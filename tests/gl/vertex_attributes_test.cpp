// glTF COLOR_0 and TEXCOORD_1 (the second vertex stream, render/geometry.cpp): vertex colours multiply the base
// colour (probed at the corners and an edge's middle against the interpolated value), in forward and deferred alike,
// and a map read through TEXCOORD_1 = 2 x TEXCOORD_0 is the map read through TEXCOORD_0 scaled by 2.
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/gltf_writer.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class VertexAttributes : public GlTest {
protected:
    static Scene load(const std::string& name, const GltfWriter& w) {
        Scene scene = load_written_gltf("vertex_attributes_" + name, w, assets());
        scene.tonemap = "none";
        return scene;
    }
    // Looks at the quad straight on, orthographically, so that it fills the picture exactly.
    static Camera quad_camera(float half_height = 0.5f) {
        Camera c = camera_looking_at_origin(3.0f);
        c.orthographic = true;
        c.ortho_half_height = half_height;
        c.near_plane = 0.1f;
        c.far_plane = 10.0f;
        return c;
    }
    static RenderSettings untoned(const RenderModeInfo& mode) {
        RenderSettings s;
        apply_mode(mode, s);
        s.tonemap = Tonemap::None;
        return s;
    }
};

TEST_F(VertexAttributes, ColoursAreInterpolatedAndMultiplyTheBaseColour) {
    const Scene scene = load("colours", vertex_colour_quad(false));
    ASSERT_TRUE(scene.objects[0].mesh.data->has_colors);
    const int n = 64;
    const Image image = render(scene, quad_camera(), untoned(forward_mode()), n, n);
    // Compared in linear light (sRGB stretches the dark end: the 1/128 of green a red corner pixel gets is 22/255).
    auto expect_rgb = [&](int x, int y, glm::vec3 linear, const char* what) {
        const std::uint8_t* p = image.at(x, y);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(srgb_byte_to_linear(p[c]), linear[c], 0.02) << what << " channel " << c;
    };
    // Pixel centres half a pixel in from the corners: the corner's colour, off by under 1/64 of the way.
    expect_rgb(0, 0, {1, 0, 0}, "bottom-left red");
    expect_rgb(n - 1, 0, {0, 1, 0}, "bottom-right green");
    expect_rgb(n - 1, n - 1, {0, 0, 1}, "top-right blue");
    expect_rgb(0, n - 1, {1, 1, 1}, "top-left white");
    // The bottom edge's middle: half red, half green (linear), as the rasteriser interpolates.
    const Rgb mid = mean_rgb(image, n / 2 - 1, 0, n / 2, 0);
    EXPECT_NEAR(mid.r, to_srgb_byte(0.5), 3);
    EXPECT_NEAR(mid.g, to_srgb_byte(0.5), 3);
    EXPECT_NEAR(mid.b, to_srgb_byte(1.0 / 128.0), 3);  // a pixel centre above the edge: 1/128 of the way to blue
}

TEST_F(VertexAttributes, LitColoursAreTheSameInEveryMode) {
    Scene scene = load("lit", vertex_colour_quad(true));
    add_random_point_lights(scene, 12, 3);
    const Image reference = render(scene, quad_camera(), untoned(forward_mode()), 96, 96);
    expect_not_blank("colours_lit_forward", reference, 0.5);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        const Image image = render(scene, quad_camera(), untoned(*mode), 96, 96);
        EXPECT_IMAGES_CLOSE(std::string("colours_lit_") + mode->name, image, reference, 2, 0.001);
    }
    // The colours are in the picture: the same quad without them is a different picture.
    Scene white = scene;
    auto plain = std::make_shared<MeshData>(*scene.objects[0].mesh.data);
    plain->extras.clear();
    white.objects[0].mesh.data = plain;
    const ImageDiff d = compare_images(render(white, quad_camera(), untoned(forward_mode()), 96, 96), reference, 8);
    EXPECT_GT(d.fraction_over, 0.5);
}

TEST_F(VertexAttributes, TexCoord1IsTexCoord0ScaledByTwo) {
    const Scene second = load("uv1", vertex_colour_quad(false, true, false));
    const Scene scaled = load("scaled", vertex_colour_quad(false, true, true));
    for (const Diagnostic& w : second.diagnostics.items())
        EXPECT_EQ(w.message.find("TEXCOORD_1"), std::string::npos) << w.text();
    // The quad over the middle 80% of the picture (the background shows around it): 4 x 4 cells of 12.8 pixels.
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        const Image a = render(second, quad_camera(0.625f), untoned(*mode), 64, 64);
        const Image b = render(scaled, quad_camera(0.625f), untoned(*mode), 64, 64);
        EXPECT_IMAGES_CLOSE(std::string("texcoord1_") + mode->name, a, b, 1, 0.0);
        EXPECT_NE(int(a.at(10, 10)[0]), int(a.at(23, 10)[0])) << mode->name << ": neighbouring cells differ";
        EXPECT_EQ(int(a.at(10, 10)[0]), int(a.at(23, 23)[0])) << mode->name << ": diagonal cells agree";
    }
}

}  // namespace
}  // namespace lucerna::test
