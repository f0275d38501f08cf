// Tiled and clustered modes (docs/light-culling.md) against single-pass forward, and the lists the light-cull pass
// builds against the CPU reference and the exact per-pixel coverage. Tolerance as deferred_parity_test: <= 2/255 on
// >= 99.9% of pixels. Every compared image is checked not to be blank (two black images are equal too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/light_oracle.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kTolerance = 2;
constexpr double kFraction = 0.001;
constexpr int kW = 160, kH = 90;

// The GPU-culled modes of the render-mode table (render/render_modes.hpp), each drawing every mesh one way (the
// oracle's CPU lists have tests of their own: oracle_test.cpp).
std::vector<const RenderModeInfo*> culled_modes() {
    std::vector<const RenderModeInfo*> modes;
    for (const RenderModeInfo& m : render_modes())
        if (m.uniform() && (m.culling == LightCulling::Tiled || m.culling == LightCulling::Clustered))
            modes.push_back(&m);
    return modes;
}

const RenderModeInfo& culled_forward(LightCulling culling) {
    return render_mode(culling == LightCulling::Tiled ? "tiled-forward" : "clustered-forward");
}

// The cell and index lists the last culling pass wrote, read back from the GPU.
LightLists read_lists(const LightCullPass& pass, std::size_t cell_count) {
    LightLists gpu;
    gpu.cells.resize(cell_count);
    gpu.indices.resize(pass.index_capacity());
    glGetNamedBufferSubData(pass.cells().id(), 0, GLsizeiptr(gpu.cells.size() * sizeof(LightGridCell)),
                            gpu.cells.data());
    glGetNamedBufferSubData(pass.indices().id(), 0, GLsizeiptr(gpu.indices.size() * 4), gpu.indices.data());
    return gpu;
}

Scene with_point_lights(Scene scene, int count, unsigned seed) {
    std::erase_if(scene.lights, [](const Light& l) { return l.type == Light::Type::Point; });
    add_random_point_lights(scene, count, seed);
    return scene;
}

class CulledModes : public GlTest {
protected:
    static Image render_as(const Scene& scene, const RenderModeInfo& m, RenderSettings settings = {}) {
        apply_mode(m, settings);
        return render(scene, scene.camera, settings, kW, kH);
    }
    static Image forward(const Scene& scene, RenderSettings settings = {}) {
        settings.mode = ModeOverride::AllForward;
        return render(scene, scene.camera, settings, kW, kH);
    }
    static void expect_all_modes_match(const std::string& label, const Scene& scene, RenderSettings settings = {},
                                       double min_covered = 0.2) {
        const Image reference = forward(scene, settings);
        expect_not_blank(label + "_forward", reference, min_covered);
        for (const RenderModeInfo* mode : culled_modes()) {
            const RenderModeInfo& m = *mode;
            // The first frame at a light count may overflow its guessed list size (those cells loop over every
            // light: the same picture); the second has grown to the need.
            const Image first = render_as(scene, m, settings);
            EXPECT_IMAGES_CLOSE(label + "_first_" + m.name, reference, first, kTolerance, kFraction);
            const Image image = render_as(scene, m, settings);
            expect_not_blank(label + "_" + m.name, image, min_covered);
            EXPECT_IMAGES_CLOSE(label + "_" + m.name, reference, image, kTolerance, kFraction);
            EXPECT_EQ(renderer().stats().light_list_overflowed_cells, 0u) << label << " " << m.name;
        }
    }
};

TEST_F(CulledModes, DemoAt1_64_1024Lights) {
    const Scene demo = make_demo_scene(assets());
    for (int lights : {1, 64, 1024})
        expect_all_modes_match("demo" + std::to_string(lights), with_point_lights(demo, lights, 3));
}

// No point lights: no culling pass runs (the floor of every culled mode is plain forward's or deferred's), the
// picture is forward's, and the grid views still draw (empty lists: the heat map's black and its legend).
TEST_F(CulledModes, ZeroLightsSkipCulling) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 0, 1);
    const Image reference = forward(demo);
    expect_not_blank("zero_forward", reference);
    for (const RenderModeInfo* mode : culled_modes()) {
        const RenderModeInfo& m = *mode;
        const Image image = render_as(demo, m);
        EXPECT_FALSE(renderer().stats().light_culled) << m.name;
        EXPECT_IMAGES_CLOSE("zero_" + m.name, reference, image, kTolerance, kFraction);
        RenderSettings grid_view;
        grid_view.view = ViewMode::GridLights;
        const Image legend = render_as(demo, m, grid_view);
        const Image unculled = forward(demo, grid_view);  // no grid: the view is black on geometry
        std::size_t differ = 0;
        for (std::size_t i = 0; i < legend.pixels.size(); ++i) differ += legend.pixels[i] != unculled.pixels[i];
        EXPECT_GT(differ, 0u) << m.name << ": the legend bar is drawn";
    }
}

TEST_F(CulledModes, HallAt1_64_1024Lights) {
    const Scene hall = make_hall(assets(), {});
    for (int lights : {1, 64, 1024})
        expect_all_modes_match("hall" + std::to_string(lights), with_point_lights(hall, lights, 5));
}

TEST_F(CulledModes, BothTangentMethods) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 64, 9);
    for (TangentMode t : {TangentMode::Derivative, TangentMode::Vertex}) {
        RenderSettings settings;
        settings.toggles.override_tangents = true;
        settings.toggles.tangents = t;
        expect_all_modes_match(t == TangentMode::Vertex ? "vertex" : "derivative", demo, settings);
    }
}

// The glTF surface views (ids after the light-grid views) show the surface in every mode, not the heat map: the
// demo with its materials made metallic-roughness, each with its own values and an occlusion checker.
TEST_F(CulledModes, SurfaceViewsAgreeWithForward) {
    Scene demo = with_point_lights(make_demo_scene(assets()), 16, 5);
    const TextureMap occlusion =
        test_texture(assets(), "test:culled_occlusion", make_checker(16, 4, {60, 0, 0, 255}, {230, 0, 0, 255}));
    const TextureMap metal_rough =
        test_texture(assets(), "test:culled_metal_rough", make_checker(32, 8, {0, 40, 250, 255}, {0, 230, 30, 255}));
    float value = 0.3f;
    for (SceneMaterial& m : demo.materials) {
        Material desc = m.desc;
        desc.shading = ShadingModel::MetallicRoughness;
        desc.metallic = value;
        desc.roughness = 1.3f - value;
        desc.occlusion_map = occlusion;
        desc.metallic_roughness_map = metal_rough;
        value += 0.15f;
        Diagnostics diagnostics;
        m = make_scene_material(desc, assets().images, diagnostics);
    }
    for (ViewMode view : {ViewMode::BaseColor, ViewMode::Roughness, ViewMode::Metallic, ViewMode::Occlusion}) {
        RenderSettings settings;
        settings.view = view;
        expect_all_modes_match("surface_view" + std::to_string(int(view)), demo, settings);
    }
}

TEST_F(CulledModes, SharedDebugViewsAgree) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 64, 11);
    for (ViewMode view : {ViewMode::Albedo, ViewMode::Normal, ViewMode::Depth, ViewMode::LightCount}) {
        RenderSettings settings;
        settings.view = view;
        expect_all_modes_match("view" + std::to_string(int(view)), demo, settings);
    }
}

// Too small an index buffer: the cells that do not fit loop over every light, and the picture is still right.
TEST_F(CulledModes, OverflowFallsBackToAllLightsWithTheSamePicture) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 256, 13);
    RenderSettings settings;
    settings.light_list_limit = 2000;
    const Image reference = forward(demo);
    for (const RenderModeInfo* mode : culled_modes()) {
        const RenderModeInfo& m = *mode;
        const Image image = render_as(demo, m, settings);
        EXPECT_GT(renderer().stats().light_list_overflowed_cells, 0u) << m.name;
        EXPECT_LE(renderer().stats().light_list_capacity, 2000u) << m.name;
        expect_not_blank("overflow_" + m.name, image);
        EXPECT_IMAGES_CLOSE("overflow_" + m.name, reference, image, kTolerance, kFraction);
    }
}

// Many lights with lists too small for them: the overflowed cells loop over every light and the picture is still
// forward's, in every culled mode; then, without the limit, the grown lists give it too. 65,536 lights at the
// demo's radius for about 4 per pixel at 1280x720 (the bench's), at 32x18, as forward and every overflowed cell loop
// over all of them per pixel. On llvmpipe a shader invocation's loops end after 65,535 iterations of all its loops
// together: this fails (by up to 75/255) where the light loops carry the shadow filter's loops or take one light per
// iteration (common/lighting.glsl, docs/light-culling.md "Many lights, and llvmpipe's loop cap").
TEST_F(CulledModes, OverflowAtManyLightsStillGivesTheRightPicture) {
    constexpr int w = 32, h = 18;
    Scene demo = with_point_lights(make_demo_scene(assets()), 65536, 23);
    for (Light& l : demo.lights)
        if (l.type == Light::Type::Point) l.radius = 0.1878f;
    RenderSettings all_forward;
    all_forward.mode = ModeOverride::AllForward;
    const Image reference = render(demo, demo.camera, all_forward, w, h);
    expect_not_blank("overflow65536_forward", reference);
    for (const RenderModeInfo* mode : culled_modes()) {
        const RenderModeInfo& m = *mode;
        RenderSettings small;
        small.light_list_limit = 1024;
        apply_mode(m, small);
        const Image image = render(demo, demo.camera, small, w, h);
        EXPECT_GT(renderer().stats().light_list_overflowed_cells, 0u) << m.name;
        expect_not_blank("overflow65536_" + m.name, image);
        EXPECT_IMAGES_CLOSE("overflow65536_" + m.name, reference, image, kTolerance, kFraction);
        RenderSettings roomy;
        apply_mode(m, roomy);
        const Image grown = render(demo, demo.camera, roomy, w, h);  // grown from the limited frame's counters
        EXPECT_IMAGES_CLOSE("grown65536_" + m.name, reference, grown, kTolerance, kFraction);
    }
}

// Without a limit, a frame whose lists do not fit still gives the right picture (its overflowed cells loop over
// every light) and the next frame has grown the lists from that frame's counters: nothing overflows any more.
TEST_F(CulledModes, ListsGrowToTheNeed) {
    const Scene hall = with_point_lights(make_hall(assets(), {}), 1024, 17);
    const Image reference = forward(hall);
    for (const RenderModeInfo* mode : culled_modes()) {
        const RenderModeInfo& m = *mode;
        RenderSettings small;
        small.light_list_limit = 64;  // a first frame that overflows, then no limit: the lists must grow
        render_as(hall, m, small);
        EXPECT_GT(renderer().stats().light_list_overflowed_cells, 0u) << m.name;
        const Image first = render_as(hall, m);  // grown from the limited frame's counters
        EXPECT_IMAGES_CLOSE("grow_first_" + m.name, reference, first, kTolerance, kFraction);
        int grown = renderer().stats().light_list_grown;
        const Image second = render_as(hall, m);
        grown += renderer().stats().light_list_grown;
        const FrameStats& s = renderer().stats();
        EXPECT_EQ(s.light_list_overflowed_cells, 0u) << m.name;
        EXPECT_LE(s.light_list_entries, s.light_list_capacity) << m.name;
        EXPECT_GT(s.light_list_max, 0u) << m.name;
        EXPECT_GE(grown, 1) << m.name;  // the limited frame overflowed: the next one grew
        EXPECT_IMAGES_CLOSE("grow_second_" + m.name, reference, second, kTolerance, kFraction);
    }
}

// A frame that overflows (too few entries for its lists, forced below the need by sizing for fewer lights) grows
// the lists for the next frame from its counters, without waiting for them.
TEST_F(CulledModes, OverflowGrowsTheListsForTheNextFrame) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 256, 41);
    const Image reference = forward(demo);
    for (const RenderModeInfo* mode : culled_modes()) {
        const RenderModeInfo& m = *mode;
        RenderSettings tight;
        tight.light_list_limit = 300;
        render_as(demo, m, tight);
        ASSERT_GT(renderer().stats().light_list_overflowed_cells, 0u) << m.name;
        // The limit rises above the need: the next frame's capacity grows to the measured need (not the initial
        // cells x lights sizing), and the frame after it fits.
        RenderSettings roomy;
        roomy.light_list_limit = 1u << 24;
        const Image grown_frame = render_as(demo, m, roomy);
        EXPECT_EQ(renderer().stats().light_list_grown, 1) << m.name;
        EXPECT_IMAGES_CLOSE("regrown_" + m.name, reference, grown_frame, kTolerance, kFraction);
        render_as(demo, m, roomy);
        EXPECT_EQ(renderer().stats().light_list_overflowed_cells, 0u) << m.name;
        EXPECT_EQ(renderer().stats().light_list_grown, 0) << m.name;
    }
}

// Some meshes forward, some deferred, with culled lights: equals all-forward.
TEST_F(CulledModes, MixedPerMeshModes) {
    Scene demo = with_point_lights(make_demo_scene(assets()), 64, 19);
    for (std::size_t i = 0; i < demo.objects.size(); ++i)
        demo.objects[i].mesh.render_mode = (i % 2) ? RenderMode::Forward : RenderMode::Deferred;
    const Image reference = forward(demo);
    for (LightCulling c : {LightCulling::Tiled, LightCulling::Clustered}) {
        const Image image = render_as(demo, scene_mode(c == LightCulling::Tiled ? "tiled" : "clustered"));
        expect_not_blank("mixed", image);
        EXPECT_IMAGES_CLOSE(c == LightCulling::Tiled ? "mixed_tiled" : "mixed_clustered", reference, image, kTolerance,
                            kFraction);
    }
}

// A transparent material over culled lighting (transparent surfaces stay forward: cluster lists, or every light in
// tiled modes, whose tile depth ranges hold only opaque surfaces).
TEST_F(CulledModes, TransparencyOverCulledLighting) {
    Scene demo = with_point_lights(make_demo_scene(assets()), 64, 23);
    demo.material(demo.objects[1], 0).desc.opacity = 0.5f;
    expect_all_modes_match("transparent", demo);
}

// Resizing between frames re-sizes the grid: each size matches forward.
TEST_F(CulledModes, Resizing) {
    const Scene demo = with_point_lights(make_demo_scene(assets()), 64, 29);
    for (auto [w, h] : {std::pair{160, 90}, std::pair{203, 117}, std::pair{96, 160}}) {
        RenderSettings f;
        f.mode = ModeOverride::AllForward;
        const Image reference = render(demo, demo.camera, f, w, h);
        for (const RenderModeInfo* mode : culled_modes()) {
            const RenderModeInfo& m = *mode;
            RenderSettings s;
            apply_mode(m, s);
            const Image image = render(demo, demo.camera, s, w, h);
            EXPECT_IMAGES_CLOSE("resize_" + m.name + std::to_string(w), reference, image, kTolerance, kFraction);
        }
    }
}

// The clustered pass's lists are the CPU reference's, cell by cell (as sets), and cover the exact coverage.
TEST_F(CulledModes, ClusterListsEqualTheCpuReference) {
    const Scene hall = with_point_lights(make_hall(assets(), {}), 1024, 31);
    RenderSettings s;
    s.mode = ModeOverride::AllForward;
    s.culling = LightCulling::Clustered;
    render(hall, hall.camera, s, kW, kH);
    render(hall, hall.camera, s, kW, kH);  // the first frame may overflow its guessed size; this one has grown
    const LightCullPass& pass = renderer().light_cull_pass();
    const glm::mat4 proj = hall.camera.projection(float(kW) / float(kH));
    const LightGrid grid(
        {.width = kW, .height = kH, .near_plane = hall.camera.near_plane, .far_plane = hall.camera.far_plane}, proj);
    const std::vector<LightSphere> lights = culling_lights(hall.lights);
    // Without transparent meshes the pass culls the occupied clusters only, bounded by the pre-pass depth.
    ASSERT_TRUE(renderer().last_plan().facts.tight_clusters);
    const DepthImage depth{kW, kH, renderer().target().read_depth()};
    const std::vector<TileDepthRange> ranges = cluster_depth_ranges(grid, depth, proj);
    const CellLightSets cpu = cull_clusters(grid, hall.camera.view(), lights, &ranges);
    const CellLightSets unpacked = read_lists(pass, grid.cell_count()).unpack(lights.size());
    std::size_t differing = 0;
    for (std::size_t c = 0; c < cpu.size(); ++c) {
        std::vector<std::uint32_t> l = unpacked[c];
        std::sort(l.begin(), l.end());
        differing += l != cpu[c];
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(pass.counters().overflowed_cells, 0u);
}

// Lights around the camera: containing the eye, behind it, straddling the near plane, huge and tiny radii.
void add_lights_around_camera(Scene& scene) {
    const Camera& c = scene.camera;
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    const float radii[] = {0.005f, 0.05f, 0.3f, 2.0f, 40.0f};
    for (int i = 0; i < 60; ++i) {
        const float a = float(i) * 2.399f;
        const glm::vec3 offset(std::cos(a) * 0.3f, std::sin(a * 0.7f) * 0.3f, std::sin(a) * 0.3f);
        const float along = float(i % 6) - 2.0f;  // behind the eye to in front of it
        Light l;
        l.position = c.eye + forward * (along * 0.5f + c.near_plane) + offset * float(i % 4);
        l.radius = radii[i % 5];
        l.color = glm::vec3(0.3f);
        scene.lights.push_back(l);
    }
}

// The lists of the real pass cover every light that reaches a covered pixel of the cell (exact coverage from the
// depth read back); clustered lists also equal the CPU reference. The surplus is reported.
TEST_F(CulledModes, ListsAreConservativeAgainstExactCoverage) {
    Scene hall = with_point_lights(make_hall(assets(), {}), 512, 37);
    add_lights_around_camera(hall);
    const std::vector<LightSphere> lights = culling_lights(hall.lights);
    const glm::mat4 view = hall.camera.view(), proj = hall.camera.projection(float(kW) / float(kH));
    const Image reference = forward(hall);
    double tiled_per_pixel = 0;
    for (LightCulling culling : {LightCulling::Tiled, LightCulling::Clustered}) {
        const bool tiled = culling == LightCulling::Tiled;
        SCOPED_TRACE(tiled ? "tiled" : "clustered");
        render_as(hall, culled_forward(culling));  // may overflow its guessed size: grows
        const Image image = render_as(hall, culled_forward(culling));
        EXPECT_IMAGES_CLOSE(tiled ? "around_camera_tiled" : "around_camera_clustered", reference, image, kTolerance,
                            kFraction);
        DepthImage depth{kW, kH, std::vector<float>(std::size_t(kW) * kH)};
        glGetTextureImage(renderer().target().framebuffer().depth().id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                          GLsizei(depth.depth.size() * 4), depth.depth.data());
        const LightGrid grid({.width = kW,
                              .height = kH,
                              .slices = tiled ? 1 : light_grid::kDefaultSlices,
                              .near_plane = hall.camera.near_plane,
                              .far_plane = hall.camera.far_plane},
                             proj);
        const LightCullPass& pass = renderer().light_cull_pass();
        CellLightSets lists = read_lists(pass, grid.cell_count()).unpack(lights.size());
        for (auto& l : lists) std::sort(l.begin(), l.end());
        const ExactCoverage exact = exact_light_coverage(grid, depth, view, proj, lights);
        const ListComparison cmp = tiled ? compare_light_lists(lists, exact.tiles, &exact.tile_pixels)
                                         : compare_light_lists(lists, exact.clusters, &exact.cluster_pixels);
        EXPECT_EQ(cmp.missing, 0u) << "a light that reaches a pixel is missing from its cell's list";
        EXPECT_GT(cmp.exact, 0u);
        // Bounded surplus: the loops visit at most 4x the lights that reach the cells (pixel-weighted).
        EXPECT_LE(cmp.pixel_listed, 4 * cmp.pixel_exact + cmp.pixels);
        // Tight clusters are never looser than the depth-bounded tile around them: no longer loops per pixel.
        const double per_pixel = double(cmp.pixel_listed) / double(std::max<std::uint64_t>(cmp.pixels, 1));
        if (tiled) {
            tiled_per_pixel = per_pixel;
        } else {
            EXPECT_LE(per_pixel, tiled_per_pixel);
        }
        std::printf("[ %s ] lists %zu pairs, exact %zu, extra %zu; per pixel: %.2f listed vs %.2f reaching\n",
                    tiled ? "tiled" : "clustered", cmp.listed, cmp.exact, cmp.extra,
                    double(cmp.pixel_listed) / double(std::max<std::uint64_t>(cmp.pixels, 1)),
                    double(cmp.pixel_exact) / double(std::max<std::uint64_t>(cmp.pixels, 1)));
        if (!tiled) {
            ASSERT_TRUE(renderer().last_plan().facts.tight_clusters);
            const std::vector<TileDepthRange> ranges = cluster_depth_ranges(grid, depth, proj);
            const CellLightSets cpu = cull_clusters(grid, view, lights, &ranges);
            std::size_t differing = 0;
            for (std::size_t c = 0; c < cpu.size(); ++c) differing += lists[c] != cpu[c];
            EXPECT_EQ(differing, 0u);
        }
    }
}

}  // namespace
}  // namespace lucerna::test
