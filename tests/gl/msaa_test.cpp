// MSAA (RenderSettings::msaa, docs/antialiasing.md): the resolved pixel on a black/white edge at a known sub-pixel
// position equals the covered area within 1/(2N), in forward and deferred; HDR is tone mapped per sample; the
// deferred classification marks exactly the pixels whose samples straddle an edge (a CPU count from the driver's
// sample positions); every mode's MSAA picture equals forward's and is closer to a supersampled reference than the
// picture without AA by at least 2x; the plan has the classification, the per-sample steps and the resolve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "gl/limits.hpp"
#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"
#include "support/supersample.hpp"

namespace lucerna::test {
namespace {

constexpr int kEdgeW = 48, kEdgeH = 40;
// Each band of kBandRows rows ends (its right edge) at column kEdgeColumn + its fraction.
constexpr int kBandRows = 6, kEdgeColumn = 30;
constexpr float kFractions[] = {0.2f, 0.45f, 0.6f, 0.8f, 0.95f};

RenderSettings msaa_settings(const RenderModeInfo& mode, int samples) {
    RenderSettings s;
    apply_mode(mode, s);
    s.msaa = samples;
    return s;
}

// The sample counts above 1 the driver offers for a multisampled frame.
std::vector<int> multisample_counts() {
    std::vector<int> counts = gl::msaa_sample_counts();
    counts.erase(counts.begin());
    return counts;
}

// White bands on black, seen by an orthographic camera at one world unit per pixel: band k covers rows
// [2 + k * (kBandRows + 1), + kBandRows) (whole pixels) and columns from beyond the left border to kEdgeColumn +
// kFractions[k]. Lit by ambient `brightness` alone (a matte albedo of 1): the pixel colour is the brightness.
Scene edge_bands(float brightness) {
    const float band_width = 40.0f;
    Scene scene =
        single_mesh_scene("msaa_band", make_plane(band_width, float(kBandRows), matte("white", glm::vec3(1))));
    const SceneObject band = scene.objects[0];
    scene.objects.clear();
    for (int k = 0; k < int(std::size(kFractions)); ++k) {
        SceneObject o = band;
        const float right = float(kEdgeColumn) + kFractions[k] - kEdgeW * 0.5f;  // world x of the edge
        const float bottom = float(2 + k * (kBandRows + 1)) - kEdgeH * 0.5f;
        o.transform.translation = glm::vec3(right - band_width * 0.5f, bottom + kBandRows * 0.5f, 0.0f);
        scene.objects.push_back(o);
    }
    scene.ambient = glm::vec3(brightness);
    return scene;
}

Camera edge_camera() {
    Camera c = camera_looking_at_origin(5.0f);
    c.orthographic = true;
    c.ortho_half_height = kEdgeH * 0.5f;
    return c;
}

// The sample positions (0..1 within the pixel) of the frame just drawn.
std::vector<glm::vec2> sample_positions(const RenderTarget& target) {
    target.draw_framebuffer().bind();
    std::vector<glm::vec2> positions(std::size_t(target.samples()));
    for (int i = 0; i < target.samples(); ++i) glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), &positions[i].x);
    return positions;
}

class Msaa : public GlTest {};

TEST_F(Msaa, AnEdgePixelResolvesToItsCoveredArea) {
    const Scene scene = edge_bands(1.0f);
    const Camera camera = edge_camera();
    for (int samples : multisample_counts())
        for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
            const Image image = render(scene, camera, msaa_settings(*mode, samples), kEdgeW, kEdgeH);
            // Not blank: the bands cover about a third of the picture in white (a few distinct values only).
            const auto white =
                std::count_if(image.pixels.begin(), image.pixels.end(), [](std::uint8_t v) { return v == 255; });
            EXPECT_GT(double(white) / double(image.pixels.size()), 0.35) << mode->name;
            const double tolerance = 1.0 / (2.0 * samples) + 0.004;  // + the 8-bit sRGB output's rounding
            for (int k = 0; k < int(std::size(kFractions)); ++k) {
                const int row = 2 + k * (kBandRows + 1) + kBandRows / 2;
                const double covered = srgb_byte_to_linear(image.at(kEdgeColumn, row)[0]);
                EXPECT_NEAR(covered, kFractions[k], tolerance) << mode->name << " x" << samples << " band " << k;
                // Inside and outside the band: whole pixels.
                EXPECT_EQ(image.at(kEdgeColumn - 1, row)[0], 255) << mode->name;
                EXPECT_EQ(image.at(kEdgeColumn + 1, row)[0], 0) << mode->name;
            }
        }
}

// A bright surface tone mapped per sample: an edge pixel's value is its coverage times the surface's display value
// (averaging the HDR samples first would make it nearly white: ACES of 20 x coverage).
TEST_F(Msaa, HdrIsToneMappedPerSampleBeforeTheAverage) {
    const Scene scene = edge_bands(20.0f);
    for (int samples : multisample_counts()) {
        RenderSettings s = msaa_settings(forward_mode(), samples);
        s.tonemap = Tonemap::Aces;
        const Image image = render(scene, edge_camera(), s, kEdgeW, kEdgeH);
        const double white = srgb_byte_to_linear(image.at(kEdgeColumn - 1, 2 + kBandRows / 2)[0]);
        EXPECT_GT(white, 0.95);
        for (int k = 0; k < int(std::size(kFractions)); ++k) {
            const int row = 2 + k * (kBandRows + 1) + kBandRows / 2;
            EXPECT_NEAR(srgb_byte_to_linear(image.at(kEdgeColumn, row)[0]), kFractions[k] * white,
                        1.0 / (2.0 * samples) + 0.004)
                << "x" << samples << " band " << k;
        }
    }
}

// The classification marks a pixel exactly when its samples lie on both sides of an edge: here the band edges'
// column where the driver's sample positions straddle the edge's fraction (the bands' tops and bottoms lie on
// pixel borders: no sample straddles them).
TEST_F(Msaa, DeferredMarksThePixelsWhoseSamplesStraddleAnEdge) {
    const Scene scene = edge_bands(1.0f);
    for (int samples : multisample_counts()) {
        render(scene, edge_camera(), msaa_settings(render_mode("deferred"), samples), kEdgeW, kEdgeH);
        const std::vector<glm::vec2> positions = sample_positions(renderer().target());
        std::size_t expected = 0;
        for (float f : kFractions) {
            const auto inside = std::count_if(positions.begin(), positions.end(), [f](glm::vec2 p) { return p.x < f; });
            if (inside > 0 && inside < samples) expected += kBandRows;
        }
        const FrameStats& stats = renderer().stats();
        ASSERT_TRUE(stats.msaa_edges_counted);
        EXPECT_EQ(stats.msaa_edge_pixels, expected) << "x" << samples;
        EXPECT_GT(expected, 0u) << "x" << samples;
    }
}

// Every mode's MSAA picture equals forward's (deferred shades per sample where the samples differ, once elsewhere),
// on the demo and the hall with its lights; not blank. The pixels that differ are those deferred shades per sample
// (forward shades each triangle once, at the pixel centre): at 480x270 the hall's distant columns, thinner than a
// pixel, are 13% of the picture at 320x180; at 1280x720, 0.03% of the pixels differ.
TEST_F(Msaa, EveryModeEqualsForwardWithMsaa) {
    const Scene hall = make_hall(assets(), {});
    const Scene demo = make_demo_scene(assets());
    for (const Scene* scene : {&demo, &hall}) {
        const Image reference = render(*scene, scene->camera, msaa_settings(forward_mode(), 4), 480, 270);
        expect_not_blank(scene->name + "_msaa_forward", reference);
        for (const RenderModeInfo* mode : uniform_render_modes()) {
            if (mode->culling == LightCulling::Oracle) continue;  // single-sampled only (its lists are per pixel)
            const Image image = render(*scene, scene->camera, msaa_settings(*mode, 4), 480, 270);
            EXPECT_IMAGES_CLOSE(scene->name + "_msaa_" + mode->name, image, reference, 2, 0.005);
        }
    }
}

// Plain deferred's edge samples loop over their pixel's coarse light bin (EDGE_BINS), not every light: with 1024
// small lights the picture equals forward's at the edge pixels too. The tolerance is a tenth of the edge share, so
// bins that dropped the lights of edge pixels fail.
TEST_F(Msaa, PlainDeferredEdgeSamplesTakeTheirBinsLights) {
    constexpr int kW = 320, kH = 180;
    Scene demo = make_demo_scene(assets());
    std::erase_if(demo.lights, [](const Light& l) { return l.type == Light::Type::Point; });
    add_random_point_lights(demo, 1024, 7);
    for (Light& l : demo.lights)
        if (l.type == Light::Type::Point) l.radius = 0.75f;
    const Image reference = render(demo, demo.camera, msaa_settings(forward_mode(), 4), kW, kH);
    expect_not_blank("bins_msaa_forward", reference);
    const Image image = render(demo, demo.camera, msaa_settings(render_mode("deferred"), 4), kW, kH);
    bool binned = false;
    for (const PlannedPass& step : renderer().last_plan().steps)
        if (std::string(step.name()) == "compose-edges")
            binned = std::find(step.program.defines.begin(), step.program.defines.end(), "EDGE_BINS") !=
                     step.program.defines.end();
    EXPECT_TRUE(binned);
    const double edge_share = double(renderer().stats().msaa_edge_pixels) / (kW * kH);
    EXPECT_GT(edge_share, 0.002);
    EXPECT_IMAGES_CLOSE("bins_msaa_deferred", image, reference, 2, 0.1 * edge_share);
}

// The pixels the demo's silhouettes cross (from the supersampled frame's depth): MSAA 4 is at least twice as close
// to a 4x4-supersampled frame as no AA, in every mode. With its texture maps off: MSAA samples coverage, not
// textures, and the 4x frame's finer mips differ inside every pixel (with the maps on, 25.1 -> 14.3, 1.75x).
TEST_F(Msaa, DemoEdgesComeCloserToASupersampledReference) {
    constexpr int kW = 128, kH = 72, kSuper = 4;
    const Scene demo = make_demo_scene(assets());
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        if (mode->culling == LightCulling::Oracle) continue;  // single-sampled only (its lists are per pixel)
        auto msaa_settings = [](const RenderModeInfo& m, int samples) {
            RenderSettings s = test::msaa_settings(m, samples);
            s.toggles.diffuse_maps = s.toggles.normal_maps = s.toggles.specular_maps = false;
            return s;
        };
        const Image big = render(demo, demo.camera, msaa_settings(*mode, 1), kW * kSuper, kH * kSuper);
        const std::vector<bool> edge =
            straddled_pixels(renderer().target().read_depth(), kW * kSuper, kH * kSuper, kSuper, demo.camera);
        const Image reference = box_down(big, kSuper);
        const Image plain = render(demo, demo.camera, msaa_settings(*mode, 1), kW, kH);
        const Image msaa = render(demo, demo.camera, msaa_settings(*mode, 4), kW, kH);
        expect_not_blank("msaa_demo_" + mode->name, msaa);
        const double before = masked_difference(plain, reference, edge);
        const double after = masked_difference(msaa, reference, edge);
        EXPECT_GT(std::count(edge.begin(), edge.end(), true), 100);
        EXPECT_LE(2.0 * after, before) << mode->name << ": " << before << " -> " << after;
        ::testing::Test::RecordProperty("edge_mad_" + mode->name,
                                        std::to_string(before) + " -> " + std::to_string(after));
    }
}

// Alpha to coverage: a MASK quad whose checker of kept and cut-away texels (bilinear: the alpha ramps across each
// border) lies in front of a red plane. With MSAA the forward steps turn the alpha into coverage, so the holes'
// borders get pixels between the two colours, as geometry edges do (the alpha test alone leaves none); the tiled
// mode's pre-pass gives the same coverage (its picture equals forward's).
TEST_F(Msaa, MaskMaterialsGetAlphaToCoverage) {
    Material back;
    back.name = "a2c_back";
    back.shading = ShadingModel::MetallicRoughness;
    back.base_color = glm::vec4(0.8f, 0.1f, 0.1f, 1.0f);
    back.roughness = 1.0f;
    back.metallic = 0.0f;
    Material front = back;
    front.name = "a2c_front";
    front.base_color = glm::vec4(0.1f, 0.1f, 0.8f, 1.0f);
    front.alpha_mode = AlphaMode::Mask;
    front.alpha_cutoff = 0.5f;
    front.double_sided = true;
    front.diffuse_map =
        test_texture(assets(), "test:a2c_holes", make_checker(8, 4, {255, 255, 255, 255}, {255, 255, 255, 0}), true);
    Scene scene = single_mesh_scene("a2c_back", make_plane(4.0f, 4.0f, back));
    Scene quad = single_mesh_scene("a2c_quad", make_plane(2.0f, 2.0f, front));
    quad.objects[0].transform.translation = glm::vec3(0.0f, 0.0f, 0.5f);
    quad.objects[0].transform.rotation = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 0, 1));
    scene.append(std::move(quad));
    scene.ambient = glm::vec3(1.0f);
    const Camera camera = camera_looking_at_origin(5.0f, 30.0f);
    // Pixels mixing the two colours: both red and blue well above what either surface alone has.
    auto mixed = [](const Image& image) {
        int n = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.at(x, y);
                n += p[0] > 120 && p[2] > 120 ? 1 : 0;
            }
        return n;
    };
    const Image tested = render(scene, camera, msaa_settings(forward_mode(), 1), 96, 96);
    const Image covered = render(scene, camera, msaa_settings(forward_mode(), 4), 96, 96);
    // Not blank: both surfaces in view (flat colours under ambient light alone: few distinct values).
    int red = 0, blue = 0;
    for (int y = 0; y < covered.height; ++y)
        for (int x = 0; x < covered.width; ++x) {
            red += covered.at(x, y)[0] > 200 && covered.at(x, y)[2] < 100 ? 1 : 0;
            blue += covered.at(x, y)[2] > 200 && covered.at(x, y)[0] < 100 ? 1 : 0;
        }
    EXPECT_GT(red, 1000);
    EXPECT_GT(blue, 1000);
    const PlannedPass* forward = nullptr;
    for (const PlannedPass& step : renderer().last_plan().steps)
        if (std::string(step.name()) == "forward") forward = &step;
    ASSERT_NE(forward, nullptr);
    EXPECT_TRUE(forward->state.alpha_to_coverage);
    EXPECT_GT(mixed(covered), 3 * std::max(mixed(tested), 10)) << mixed(tested) << " -> " << mixed(covered);
    const Image tiled = render(scene, camera, msaa_settings(render_mode("tiled-forward"), 4), 96, 96);
    const ImageDiff diff = compare_images(tiled, covered, 2);
    EXPECT_LE(diff.fraction_over, 0.002) << "max " << diff.max_difference;
}

// The plan: deferred meshes get the classification after the G-buffer and a per-sample twin of each shading step;
// forward ones none; the resolve ends the drawing (FXAA after it); the per-sample steps test the stencil.
TEST_F(Msaa, ThePlanClassifiesShadesPerSampleAndResolves) {
    const Scene demo = make_demo_scene(assets());
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        if (mode->culling == LightCulling::Oracle) continue;  // single-sampled only (its lists are per pixel)
        RenderSettings s = msaa_settings(*mode, 4);
        s.aa = AntiAliasing::Fxaa;
        render(demo, demo.camera, s, 64, 36);
        std::vector<std::string> names;
        for (const PlannedPass& step : renderer().last_plan().steps) names.emplace_back(step.name());
        auto has = [&](const char* name) { return std::find(names.begin(), names.end(), name) != names.end(); };
        const bool deferred = mode->meshes == ModeOverride::AllDeferred;
        EXPECT_EQ(has("msaa-edges"), deferred) << mode->name;
        EXPECT_EQ(has("compose-edges"), deferred) << mode->name;
        EXPECT_FALSE(has("lights-edges")) << mode->name;  // plain deferred's edge samples loop over the lights
        ASSERT_GE(names.size(), 2u);
        EXPECT_EQ(names[names.size() - 2], "resolve") << mode->name;
        EXPECT_EQ(names.back(), "fxaa") << mode->name;
        for (const PlannedPass& step : renderer().last_plan().steps) {
            const std::string name = step.name();
            if (name == "compose-edges") {
                EXPECT_EQ(step.draws, PassDraws::EdgePoints) << name;
            }
            if (name == "compose" || name == "lights") {
                EXPECT_EQ(step.state.stencil, gl::Stencil::Unmarked) << name;
            }
        }
        EXPECT_EQ(renderer().stats().msaa_edges_counted, deferred) << mode->name;
        if (deferred) {
            EXPECT_GT(renderer().stats().msaa_edge_pixels, 0u) << mode->name;
        }
    }
}

}  // namespace
}  // namespace lucerna::test
