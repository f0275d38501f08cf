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

namespace lucerna::test {
namespace {

constexpr int kW = 128, kH = 72, kSuper = 4;

// The big picture box-filtered by kSuper in linear light (what an ideal resolve of kSuper^2 samples gives).
Image box_down(const Image& big) {
    Image small(kW, kH, 4);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            for (int c = 0; c < 4; ++c) {
                double sum = 0.0;
                for (int dy = 0; dy < kSuper; ++dy)
                    for (int dx = 0; dx < kSuper; ++dx) {
                        const int v = big.at(x * kSuper + dx, y * kSuper + dy)[c];
                        sum += c < 3 ? srgb_byte_to_linear(v) : v / 255.0;
                    }
                sum /= double(kSuper * kSuper);
                small.at(x, y)[c] = std::uint8_t(c < 3 ? to_srgb_byte(sum) : int(sum * 255.0 + 0.5));
            }
    return small;
}

// The pixels on a silhouette (what anti-aliasing is for): a 4-neighbour's view depth differs by more than 10%, or
// one of the two is background. From the depth buffer of the unfiltered frame (window depth, bottom row first).
std::vector<bool> silhouettes(const std::vector<float>& depth, const Camera& camera) {
    const float n = camera.near_plane, f = camera.far_plane;
    auto view_depth = [&](int x, int y) {
        const float d = depth[std::size_t(y) * kW + std::size_t(x)];
        return d >= 1.0f ? -1.0f : n * f / (f - d * (f - n));
    };
    std::vector<bool> edge(std::size_t(kW) * kH, false);
    for (int y = 1; y < kH - 1; ++y)
        for (int x = 1; x < kW - 1; ++x) {
            const float z = view_depth(x, y);
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const float o = view_depth(x + dx, y + dy);
                if ((z < 0.0f) != (o < 0.0f) || (z > 0.0f && std::abs(z - o) > 0.1f * std::min(z, o)))
                    edge[std::size_t(y) * kW + std::size_t(x)] = true;
            }
        }
    return edge;
}

// Mean absolute RGB difference (bytes) of `image` against `reference` over the edge pixels.
double edge_difference(const Image& image, const Image& reference, const std::vector<bool>& edge) {
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (!edge[std::size_t(y) * kW + std::size_t(x)]) continue;
            ++count;
            for (int c = 0; c < 3; ++c) sum += std::abs(image.at(x, y)[c] - reference.at(x, y)[c]) / 3.0;
        }
    return count > 0 ? sum / count : 0.0;
}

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
            box_down(render(scene, camera, settings(*mode, AntiAliasing::None), kW * kSuper, kH * kSuper));
        const Image plain = render(scene, camera, settings(*mode, AntiAliasing::None), kW, kH);
        const std::vector<bool> edge = silhouettes(renderer().target().read_depth(), camera);
        const Image filtered = render(scene, camera, settings(*mode, AntiAliasing::Fxaa), kW, kH);
        expect_not_blank(std::string("fxaa_box_") + mode->name, filtered, 0.1);
        const double before = edge_difference(plain, reference, edge);
        const double after = edge_difference(filtered, reference, edge);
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
            box_down(render(demo, demo.camera, settings(*mode, AntiAliasing::None), kW * kSuper, kH * kSuper));
        const Image plain = render(demo, demo.camera, settings(*mode, AntiAliasing::None), kW, kH);
        const std::vector<bool> edge = silhouettes(renderer().target().read_depth(), demo.camera);
        const Image filtered = render(demo, demo.camera, settings(*mode, AntiAliasing::Fxaa), kW, kH);
        expect_not_blank(std::string("fxaa_demo_") + mode->name, filtered);
        const double before = edge_difference(plain, reference, edge);
        const double after = edge_difference(filtered, reference, edge);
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
