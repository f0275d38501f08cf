// Forward and deferred give the same image. Tolerance: max channel difference <= 2/255 on >= 99.9% of pixels.
// Why not 0: deferred stores albedo and specular as 8-bit sRGB and the normal as 2x16-bit octahedral, reconstructs
// the position from 32-bit depth, and adds point lights in a 32-bit float target; each moves a channel by at most
// about one step. The 0.1% allowance covers silhouette pixels where derivative-based normals (cotangent frame) differ
// between the 2x2 quads of the two passes' rasterisation of the same triangle.
#include <gtest/gtest.h>

#include "scene/demo_scene.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

constexpr int kTolerance = 2;
constexpr double kFraction = 0.001;

class DeferredParity : public GlTest {
protected:
    static Image render_mode(const Scene& scene, const Camera& camera, ModeOverride mode, RenderSettings settings = {},
                             int w = 160, int h = 90) {
        settings.mode = mode;
        return render(scene, camera, settings, w, h);
    }
};

TEST_F(DeferredParity, DemoScene) {
    Scene scene = make_demo_scene(assets());
    const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward, {}, 320, 180);
    const Image d = render_mode(scene, scene.camera, ModeOverride::AllDeferred, {}, 320, 180);
    EXPECT_IMAGES_CLOSE("demo_forward_vs_deferred", f, d, kTolerance, kFraction);
}

TEST_F(DeferredParity, DemoSceneWithManyLightsAndBothTangentModes) {
    Scene scene = make_demo_scene(assets());
    add_random_point_lights(scene, 64, 7);
    for (TangentMode mode : {TangentMode::Derivative, TangentMode::Vertex}) {
        RenderSettings settings;
        settings.toggles.override_tangents = true;
        settings.toggles.tangents = mode;
        const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward, settings, 320, 180);
        const Image d = render_mode(scene, scene.camera, ModeOverride::AllDeferred, settings, 320, 180);
        EXPECT_IMAGES_CLOSE(mode == TangentMode::Vertex ? "demo64_vertex" : "demo64_derivative", f, d, kTolerance,
                            kFraction);
    }
}

TEST_F(DeferredParity, EveryDebugViewAgrees) {
    Scene scene = make_demo_scene(assets());
    for (ViewMode view : {ViewMode::Albedo, ViewMode::Normal, ViewMode::Specular, ViewMode::Depth, ViewMode::Position,
                          ViewMode::LightCount}) {
        RenderSettings settings;
        settings.view = view;
        const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward, settings);
        const Image d = render_mode(scene, scene.camera, ModeOverride::AllDeferred, settings);
        EXPECT_IMAGES_CLOSE("view_" + std::to_string(int(view)), f, d, kTolerance, kFraction);
    }
}

// A scene mixing modes: each mesh's render_mode decides; the picture equals all-forward.
TEST_F(DeferredParity, MixedSceneEqualsAllForward) {
    Scene scene = make_demo_scene(assets());
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        scene.objects[i].mesh.render_mode = (i % 2) ? RenderMode::Forward : RenderMode::Deferred;
    const Image mixed = render_mode(scene, scene.camera, ModeOverride::Scene);
    const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward);
    EXPECT_IMAGES_CLOSE("mixed_vs_forward", mixed, f, kTolerance, kFraction);
}

// The classic multi-pass forward renderer adds each light into the 8-bit sRGB target, so every pass rounds once:
// with the demo's 6 lights a channel may drift by up to 3/255 (one rounding step per overlapping light, half-step
// each on average). Single-pass forward and deferred sum in float and round once.
TEST_F(DeferredParity, ForwardMultipassMatchesSinglePass) {
    Scene scene = make_demo_scene(assets());
    RenderSettings multipass;
    multipass.forward_multipass = true;
    const Image single = render_mode(scene, scene.camera, ModeOverride::AllForward);
    const Image multi = render_mode(scene, scene.camera, ModeOverride::AllForward, multipass);
    EXPECT_IMAGES_CLOSE("multipass_vs_single", single, multi, 3, kFraction);
}

// Resizing re-creates the targets (G-buffer included) and both paths still agree at the new size.
TEST_F(DeferredParity, ResizeRecreatesTheGBuffer) {
    Scene scene = make_demo_scene(assets());
    for (auto [w, h] : {std::pair{64, 64}, std::pair{120, 40}, std::pair{64, 64}}) {
        const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward, {}, w, h);
        const Image d = render_mode(scene, scene.camera, ModeOverride::AllDeferred, {}, w, h);
        EXPECT_EQ(renderer().gbuffer().width(), w);
        EXPECT_EQ(renderer().gbuffer().height(), h);
        EXPECT_EQ(d.width, w);
        EXPECT_IMAGES_CLOSE("resize_" + std::to_string(w), f, d, kTolerance, kFraction);
    }
}

// Hundreds of lights on one pixel: the light sum must not drift (a 16-bit float accumulation target did, by up to
// 4/255 at ~150 lights per pixel; see docs/gbuffer.md).
TEST_F(DeferredParity, HundredsOfOverlappingLightsDoNotDrift) {
    Scene scene = make_demo_scene(assets());
    scene.lights.erase(std::remove_if(scene.lights.begin(), scene.lights.end(),
                                      [](const Light& l) { return l.type == Light::Type::Point; }),
                       scene.lights.end());
    add_random_point_lights(scene, 1024, 1);
    const Image f = render_mode(scene, scene.camera, ModeOverride::AllForward, {}, 160, 90);
    const Image d = render_mode(scene, scene.camera, ModeOverride::AllDeferred, {}, 160, 90);
    EXPECT_IMAGES_CLOSE("many_lights", f, d, kTolerance, kFraction);
}

}  // namespace
}  // namespace lucerna::test
