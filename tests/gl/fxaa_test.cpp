// FXAA (render/passes/fxaa_pass.hpp, shaders/fxaa.frag, docs/antialiasing.md): a smooth picture passes through
// unchanged; on the demo's edges the filtered picture is closer to a supersampled reference (the same frame at 4x
// the size, box-filtered down in linear light) than the unfiltered one, in forward and deferred; the step ends the
// plan of every mode (after the tone map, which then writes the picture target) and debug views have none.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"
#include "support/supersample.hpp"

namespace lucerna::test {
namespace {

constexpr int kW = 128, kH = 72, kSuper = 4;

class Fxaa : public GlTest {
protected:
    static RenderSettings settings(const RenderModeInfo& mode, AntiAliasing aa) {
        RenderSettings s;
        apply_mode(mode, s);
        s.aa = aa;
        return s;
    }
};

TEST_F(Fxaa, ASmoothPicturePassesUnchanged) {
    PlaneLights lights;
    lights.point_position = glm::vec3(0.3f, 0.2f, 0.5f);  // close: a smooth gradient across the picture
    lights.point_radius = 2.5f;
    const Scene scene = lit_plane_scene("fxaa_smooth", Material{}, 40.0f, lights);  // fills the view
    const Camera camera = camera_looking_at_origin(3.0f);
    const Image plain = render(scene, camera, settings(forward_mode(), AntiAliasing::None), kW, kH);
    const Image filtered = render(scene, camera, settings(forward_mode(), AntiAliasing::Fxaa), kW, kH);
    expect_not_blank("fxaa_smooth", plain, 0.9);
    EXPECT_IMAGES_CLOSE("fxaa_smooth", filtered, plain, 1, 0.0);
}

TEST_F(Fxaa, TiltedBoxEdgesComeCloserToASupersampledReference) {
    // A matte box turned against the pixel grid, lit by a sun and ambient light, on black: every silhouette is a
    // staircase without AA.
    Scene scene = single_mesh_scene("fxaa_box", make_cube(1.4f, matte("box", glm::vec3(0.9f, 0.85f, 0.8f))));
    scene.objects[0].transform.rotation = glm::angleAxis(glm::radians(17.0f), glm::vec3(0, 0, 1)) *
                                          glm::angleAxis(glm::radians(28.0f), glm::vec3(0, 1, 0));
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(0.4f, 0.7f, 1.0f));
    scene.lights = {sun};
    scene.ambient = glm::vec3(0.2f);
    const Camera camera = camera_looking_at_origin(4.0f, 40.0f);
    for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
        const Image reference =
            box_down(render(scene, camera, settings(*mode, AntiAliasing::None), kW * kSuper, kH * kSuper), kSuper);
        const Image plain = render(scene, camera, settings(*mode, AntiAliasing::None), kW, kH);
        const std::vector<bool> edge = silhouettes(renderer().target().read_depth(), kW, kH, camera);
        const Image filtered = render(scene, camera, settings(*mode, AntiAliasing::Fxaa), kW, kH);
        expect_not_blank(std::string("fxaa_box_") + mode->name, filtered, 0.1);
        const double before = masked_difference(plain, reference, edge);
        const double after = masked_difference(filtered, reference, edge);
        EXPECT_GT(std::count(edge.begin(), edge.end(), true), 100);
        EXPECT_LT(after, 0.7 * before) << mode->name << ": " << before << " -> " << after;
        ::testing::Test::RecordProperty(std::string("box_edge_mad_") + mode->name,
                                        std::to_string(before) + " -> " + std::to_string(after));
    }
}

// The demo (textures, shadows and highlights that differ between the sizes as well): FXAA still lowers the
// silhouettes' difference from the supersampled frame.
TEST_F(Fxaa, DemoEdgesComeCloserToASupersampledReference) {
    const Scene demo = make_demo_scene(assets());
    for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
        const Image reference =
            box_down(render(demo, demo.camera, settings(*mode, AntiAliasing::None), kW * kSuper, kH * kSuper), kSuper);
        const Image plain = render(demo, demo.camera, settings(*mode, AntiAliasing::None), kW, kH);
        const std::vector<bool> edge = silhouettes(renderer().target().read_depth(), kW, kH, demo.camera);
        const Image filtered = render(demo, demo.camera, settings(*mode, AntiAliasing::Fxaa), kW, kH);
        expect_not_blank(std::string("fxaa_demo_") + mode->name, filtered);
        const double before = masked_difference(plain, reference, edge);
        const double after = masked_difference(filtered, reference, edge);
        EXPECT_GT(std::count(edge.begin(), edge.end(), true), 100) << "the demo has silhouettes";
        EXPECT_LT(after, 0.99 * before) << mode->name << ": " << before << " -> " << after;
        ::testing::Test::RecordProperty(std::string("edge_mad_") + mode->name,
                                        std::to_string(before) + " -> " + std::to_string(after));
    }
}

TEST_F(Fxaa, TheStepEndsEveryModesFrameAndDebugViewsHaveNone) {
    const Scene demo = make_demo_scene(assets());
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings s = settings(*mode, AntiAliasing::Fxaa);
        s.tonemap = Tonemap::Aces;
        render(demo, demo.camera, s, 64, 36);
        const auto& steps = renderer().last_plan().steps;
        ASSERT_FALSE(steps.empty());
        EXPECT_STREQ(steps.back().name(), "fxaa") << mode->name;
        EXPECT_TRUE(steps.back().samples_resource(FrameResource::Picture));
        for (const PlannedPass& step : steps) {
            if (std::string(step.name()) == "tonemap") {
                EXPECT_EQ(step.target, PassTarget::Picture) << mode->name;
            }
        }
        s.view = ViewMode::Normal;
        render(demo, demo.camera, s, 64, 36);
        for (const PlannedPass& step : renderer().last_plan().steps) EXPECT_STRNE(step.name(), "fxaa");
    }
}

}  // namespace
}  // namespace lucerna::test
