// Rendering the real Nanosuit (shared assets; SKIPPED without them): forward = deferred with 64 point lights, the two
// tangent methods agree, and the TGA copy renders like the PNG original.
#include <gtest/gtest.h>

#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class NanosuitRender : public GlTest {
protected:
    static Scene nanosuit(const char* folder) {
        return load_scene(assets_or_empty() / folder / "nanosuit.obj", assets());
    }
    static Image draw(const Scene& scene, RenderSettings settings = {}) {
        return render(scene, frame_bounds(scene.bounds()), settings, 240, 270);
    }
};

// Same tolerance and reason as tests/gl/deferred_parity_test.cpp.
TEST_F(NanosuitRender, ForwardEqualsDeferredWith64Lights) {
    LUCERNA_REQUIRE_ASSETS();
    Scene scene = nanosuit("nanosuit");
    add_random_point_lights(scene, 64, 3);
    RenderSettings forward, deferred;
    forward.mode = ModeOverride::AllForward;
    deferred.mode = ModeOverride::AllDeferred;
    EXPECT_IMAGES_CLOSE("nanosuit_forward_vs_deferred", draw(scene, forward), draw(scene, deferred), 2, 0.001);
}

// The derivative frame is per triangle and Lengyel tangents are per vertex, so they differ slightly where UVs are
// stretched or the surface is curved: mean difference under 1/255 and 99% of pixels within 12/255.
TEST_F(NanosuitRender, TangentMethodsAgree) {
    LUCERNA_REQUIRE_ASSETS();
    Scene scene = nanosuit("nanosuit");
    RenderSettings derivative, vertex;
    derivative.toggles.override_tangents = vertex.toggles.override_tangents = true;
    derivative.toggles.tangents = TangentMode::Derivative;
    vertex.toggles.tangents = TangentMode::Vertex;
    const Image a = draw(scene, derivative), b = draw(scene, vertex);
    EXPECT_IMAGES_CLOSE("nanosuit_tangent_methods", a, b, 12, 0.01);
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    EXPECT_LT(sum / double(a.pixels.size()), 1.0);
    // Normal maps matter on this model (so agreement above is not trivial).
    RenderSettings none;
    none.toggles.normal_maps = false;
    EXPECT_GT(compare_images(a, draw(scene, none), 12).fraction_over, 0.02);
}

// The TGA copy (RLE, 512^2) must look like the PNG original (1024^2). Half the texture resolution moves small
// specular highlights and fine normal-map detail, so single pixels differ a lot (max ~130/255) while the picture
// does not: the mean difference (measured 1.7/255 over all bytes) stays under 2.5/255 and 95% of pixels are within
// 24/255. A wrong TGA decode (flipped
// origin, swapped channels) fails both.
TEST_F(NanosuitRender, TgaCopyRendersLikePngOriginal) {
    LUCERNA_REQUIRE_ASSETS();
    Scene png = nanosuit("nanosuit");
    Scene tga = nanosuit("nanosuit_tga");
    EXPECT_FALSE(tga.diagnostics.contains("not found"));
    const Image a = draw(png), b = draw(tga);
    EXPECT_IMAGES_CLOSE("nanosuit_png_vs_tga", a, b, 24, 0.05);
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    EXPECT_LT(sum / double(a.pixels.size()), 2.5);
}

TEST_F(NanosuitRender, SuitCoversTheFrameAndIsLit) {
    LUCERNA_REQUIRE_ASSETS();
    const Image image = draw(nanosuit("nanosuit"));
    int covered = 0, bright = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto* p = image.at(x, y);
            const int m = std::max({p[0], p[1], p[2]});
            covered += m > 0;
            bright += m > 60;
        }
    EXPECT_GT(covered, image.width * image.height / 8);
    EXPECT_GT(bright, covered / 20);
}

}  // namespace
}  // namespace lucerna::test
