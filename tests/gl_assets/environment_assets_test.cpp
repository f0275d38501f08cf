// Image-based lighting on real files (shared assets; SKIPPED without them): the Nanosuit OBJ and the Khronos
// NormalTangent models under an environment give forward's picture in every mode (docs/environment.md), as
// tests/gl/environment_test.cpp checks on generated scenes. Tolerance: each mode's own (render/render_modes.cpp).
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/scene_environment.hpp"
#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class EnvironmentAssets : public GlTest {
protected:
    void expect_every_mode_matches(const std::string& label, Scene scene, const std::string& environment) {
        Diagnostics diagnostics;
        set_environment(scene, make_environment(environment, diagnostics));
        ASSERT_TRUE(scene.environment.on());
        add_random_point_lights(scene, 8, 5);
        const Camera camera = frame_bounds(scene.bounds(), 45.0f, 160.0f / 180.0f);
        RenderSettings settings;
        settings.mode = ModeOverride::AllForward;
        settings.background = Background::Environment;
        const Image reference = render(scene, camera, settings, 160, 180);
        expect_not_blank(label + "_forward", reference, 0.05);
        for (const RenderModeInfo& m : render_modes()) {
            if (!m.uniform() || &m == &forward_mode()) continue;
            RenderSettings s = settings;
            apply_mode(m, s);
            render(scene, camera, s, 160, 180);  // culled modes: lists grown on the first frame
            EXPECT_IMAGES_CLOSE(label + "_" + m.name, reference, render(scene, camera, s, 160, 180),
                                m.tolerance.channel, m.tolerance.fraction);
        }
    }
};

TEST_F(EnvironmentAssets, NanosuitUnderTheSkyInEveryMode) {
    LUCERNA_REQUIRE_ASSETS();
    expect_every_mode_matches("env_nanosuit", load_scene(assets_or_empty() / "nanosuit" / "nanosuit.obj", assets()),
                              "sky");
}

TEST_F(EnvironmentAssets, KhronosNormalTangentModelsUnderTheStudioInEveryMode) {
    LUCERNA_REQUIRE_ASSETS();
    for (const char* file : {"NormalTangentTest.glb", "NormalTangentMirrorTest.glb"})
        expect_every_mode_matches(std::string("env_") + file, load_scene(assets_or_empty() / "gltf" / file, assets()),
                                  "studio");
}

}  // namespace
}  // namespace lucerna::test
