// The Nanosuit (shared assets; SKIPPED without them) in the tiled and clustered modes equals single-pass forward at
// 1, 64 and 1024 lights, both tangent methods. Same tolerance as tests/gl/culled_modes_test.cpp.
#include <gtest/gtest.h>

#include <set>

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

// Not blank: the suit covers part of the frame with many distinct values.
void expect_not_blank(const std::string& name, const Image& image) {
    std::size_t covered = 0;
    std::set<std::uint32_t> values;
    const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* p = &image.pixels[i * 4];
        covered += (p[0] | p[1] | p[2]) != 0;
        if (values.size() < 64) values.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
    EXPECT_GE(double(covered) / double(n), 0.05) << name;
    EXPECT_GT(values.size(), 16u) << name;
}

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
            expect_not_blank(label, reference);
            for (auto [mode, culling, name] :
                 {std::tuple{ModeOverride::AllForward, LightCulling::Tiled, "tiled-forward"},
                  std::tuple{ModeOverride::AllForward, LightCulling::Clustered, "clustered-forward"},
                  std::tuple{ModeOverride::AllDeferred, LightCulling::Tiled, "tiled-deferred"},
                  std::tuple{ModeOverride::AllDeferred, LightCulling::Clustered, "clustered-deferred"}}) {
                RenderSettings s = settings;
                s.mode = mode;
                s.culling = culling;
                const Image image = draw(scene, s);
                expect_not_blank(label + "_" + name, image);
                EXPECT_IMAGES_CLOSE(label + "_" + name, reference, image, 2, 0.001);
            }
        }
    }
}

}  // namespace
}  // namespace lucerna::test
