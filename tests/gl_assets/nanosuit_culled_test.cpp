// The Nanosuit (shared assets; SKIPPED without them) in the tiled and clustered modes equals single-pass forward at
// 1, 64 and 1024 lights, both tangent methods. Same tolerance as tests/gl/culled_modes_test.cpp.
#include <gtest/gtest.h>

#include <set>

#include "render/render_modes.hpp"
#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class NanosuitCulled : public GlTest {
protected:
    static Image draw(const Scene& scene, RenderSettings settings) {
        return render(scene, frame_bounds(scene.bounds()), settings, 160, 180);
    }
};

TEST_F(NanosuitCulled, EveryCulledModeEqualsForward) {
    LUCERNA_REQUIRE_ASSETS();
    const Scene base = load_scene(assets_or_empty() / "nanosuit" / "nanosuit.obj", assets());
    for (int lights : {1, 64, 1024}) {
        Scene scene = base;
        add_random_point_lights(scene, lights, 41);
        for (TangentMode tangents : {TangentMode::Derivative, TangentMode::Vertex}) {
            if (lights != 64 && tangents == TangentMode::Vertex) continue;  // both methods once, test time modest
            RenderSettings settings;
            settings.toggles.override_tangents = true;
            settings.toggles.tangents = tangents;
            settings.mode = ModeOverride::AllForward;
            const Image reference = draw(scene, settings);
            const std::string label =
                "nanosuit" + std::to_string(lights) + (tangents == TangentMode::Vertex ? "_vertex" : "_derivative");
            expect_not_blank(label, reference, 0.05);
            for (const RenderModeInfo& mode : render_modes()) {
                if (!mode.uniform() || mode.culling == LightCulling::None) continue;  // the culled modes
                const std::string& name = mode.name;
                RenderSettings s = settings;
                apply_mode(mode, s);
                const Image image = draw(scene, s);
                expect_not_blank(label + "_" + name, image, 0.05);  // the suit covers 5%+
                EXPECT_IMAGES_CLOSE(label + "_" + name, reference, image, 2, 0.001);
            }
        }
    }
}

}  // namespace
}  // namespace lucerna::test
