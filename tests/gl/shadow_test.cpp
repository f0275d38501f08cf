// Directional shadows (cascaded shadow maps, docs/shadows.md) against a CPU ray cast: a box above (and a box resting
// on) the lit plane, lit by a directional light at about 45 degrees. The shadowed plane pixels equal the ray cast's
// within a one-pixel border (IoU >= 0.98) in forward and deferred; no acne on a plane with nothing above it (shadows
// on = off within 1/255, also with the light grazing it); the resting box's shadow touches its base (no
// peter-panning); every mode draws the same shadows as forward.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "render/render_modes.hpp"
#include "scene/hall_setup.hpp"
#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"
#include "support/ray_box.hpp"
#include "support/shadow_iou.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 128;
constexpr float kDistance = 6.0f;
constexpr float kFov = 40.0f;

struct BoxScene {
    glm::vec3 box_centre{-0.3f, 0.2f, 0.9f};
    float box_size = 0.8f;
    glm::vec3 to_light = glm::normalize(glm::vec3(0.7f, 0.35f, 1.0f));  // about 45 degrees from the plane's normal

    std::optional<Material> box_material;  // else a matte blue

    Scene scene(const std::string& name, bool shadows_cast = true) const {
        PlaneLights lights;
        lights.point_color = glm::vec3(0.0f);
        lights.sun_direction = to_light;
        lights.sun_color = glm::vec3(0.9f);
        lights.ambient = glm::vec3(0.1f);
        Scene s = lit_plane_scene(name, matte("plane", glm::vec3(0.8f)), 10.0f, lights);
        s.lights[1].casts_shadows = shadows_cast;
        Scene box = single_mesh_scene(
            name + "_box", make_cube(box_size, box_material.value_or(matte("box", glm::vec3(0.3f, 0.5f, 0.9f)))));
        box.objects[0].transform.translation = box_centre;
        s.append(std::move(box));
        return s;
    }
    bool hits_box(glm::dvec3 o, glm::dvec3 d) const {
        return ray_hits_box(glm::dvec3(box_centre) - 0.5 * double(box_size),
                            glm::dvec3(box_centre) + 0.5 * double(box_size), o, d);
    }
    // Per pixel: nullopt where the camera sees the box, else whether the plane point is in the box's shadow.
    std::optional<bool> cpu_shadowed(int x, int y) const {
        const glm::dvec3 p = plane_point(x, y, kSize, kDistance, kFov), eye(0, 0, kDistance);
        if (hits_box(eye, p - eye)) return std::nullopt;
        return hits_box(p, glm::dvec3(to_light));
    }
};

// Shadowed: darker than half-way between the lit and the ambient-only plane (in sRGB bytes).
bool gpu_shadowed(const Image& image, int x, int y, const BoxScene& s) {
    const double ambient = 0.8 * 0.1, lit = ambient + 0.8 * 0.9 * double(s.to_light.z);
    return image.at(x, y)[0] < (to_srgb_byte(ambient) + to_srgb_byte(lit)) / 2;
}

class Shadows : public GlTest {
protected:
    static Image shade(const Scene& scene, const RenderModeInfo& mode = forward_mode(), bool shadows = true) {
        RenderSettings settings;
        apply_mode(mode, settings);
        settings.shadows.enabled = shadows;
        return render(scene, camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
    }
    static double shadow_iou(const Image& image, const BoxScene& s, int* shadowed_count = nullptr) {
        return test::shadow_iou(
            kSize, kSize, [&](int x, int y) { return s.cpu_shadowed(x, y); },
            [&](int x, int y) { return gpu_shadowed(image, x, y, s); }, shadowed_count);
    }
};

TEST_F(Shadows, ABoxShadowEqualsTheCpuRayCastInForwardAndDeferred) {
    const BoxScene s;
    for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
        const Image image = shade(s.scene("shadow_box"), *mode);
        expect_not_blank(std::string("shadow_box_") + mode->name, image, 0.5);
        int shadowed = 0;
        const double iou = shadow_iou(image, s, &shadowed);
        EXPECT_GT(shadowed, 300) << "the shadow is in view";
        EXPECT_GE(iou, 0.98) << mode->name;
        ::testing::Test::RecordProperty(std::string("iou_") + mode->name, std::to_string(iou));
        // Without shadows the same pixels are lit: the test can fail.
        EXPECT_LT(shadow_iou(shade(s.scene("shadow_box"), *mode, false), s), 0.05) << mode->name;
    }
}

TEST_F(Shadows, ARestingBoxShadowTouchesItsBase) {
    BoxScene s;
    s.box_centre = glm::vec3(-0.3f, 0.2f, 0.4f);  // its base on the plane
    const Image image = shade(s.scene("shadow_resting"));
    EXPECT_GE(shadow_iou(image, s), 0.98);
    // Plane pixels next to the box that the ray cast shadows: lit ones there would be peter-panning (a gap).
    int next_to_box = 0, gaps = 0;
    for (int y = 2; y < kSize - 2; ++y)
        for (int x = 2; x < kSize - 2; ++x) {
            const std::optional<bool> c = s.cpu_shadowed(x, y);
            if (!c || !*c) continue;
            bool near_box = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) near_box |= !s.cpu_shadowed(x + dx, y + dy).has_value();
            if (!near_box) continue;
            ++next_to_box;
            gaps += gpu_shadowed(image, x, y, s) ? 0 : 1;
        }
    EXPECT_GT(next_to_box, 10);
    EXPECT_LE(gaps, next_to_box / 20) << gaps << " of " << next_to_box << " contact pixels lit";
}

// Nothing above the plane: shadows on must equal off (no self-shadowing "acne"), facing the light and grazing it.
TEST_F(Shadows, APlaneWithNothingAboveItHasNoAcne) {
    for (float degrees : {30.0f, 70.0f}) {
        PlaneLights lights;
        lights.point_color = glm::vec3(0.4f);  // an unshadowed gradient, so the picture is not one flat colour
        const float a = glm::radians(degrees);
        lights.sun_direction = glm::vec3(std::sin(a), 0.0f, std::cos(a));
        lights.sun_color = glm::vec3(1.0f);
        const Scene scene =
            lit_plane_scene("acne_" + std::to_string(int(degrees)), matte("plane", glm::vec3(0.8f)), 10.0f, lights);
        const Image on = shade(scene), off = shade(scene, forward_mode(), false);
        EXPECT_IMAGES_CLOSE("acne_" + std::to_string(int(degrees)), on, off, 1, 0.0);
        EXPECT_EQ(renderer().stats().shadowed_lights, 0) << "off";
    }
}

// MASK casters cast the shadow of what their cutoff keeps, like their shading shows them (the shadow step draws them
// with an alpha-testing program): wholly cut away, no shadow (the picture equals shadows off); wholly kept, the
// box's; a checker of kept and cut-away texels on every face, about half of it (each shadow ray enters the
// single-sided box through one face, and half of each face is cut away). Forward and deferred.
TEST_F(Shadows, MaskCastersCastWhatTheirCutoffKeeps) {
    Material mask;
    mask.name = "mask";
    mask.shading = ShadingModel::MetallicRoughness;
    mask.base_color = glm::vec4(0.3f, 0.5f, 0.9f, 1.0f);
    mask.roughness = 0.8f;
    mask.alpha_mode = AlphaMode::Mask;
    mask.alpha_cutoff = 0.5f;
    for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
        SCOPED_TRACE(mode->name);
        BoxScene s;
        s.box_material = mask;
        s.box_material->base_color.a = 0.45f;  // below the cutoff: nothing drawn, nothing cast
        const Scene cut_away = s.scene("shadow_mask_cut");
        const Image none = shade(cut_away, *mode);
        // The plane alone, lit evenly: one colour (so not the image macro, which refuses flat pictures).
        EXPECT_GT(none.at(kSize / 2, kSize / 2)[0], 100) << "the lit plane";
        EXPECT_LE(compare_images(none, shade(cut_away, *mode, false), 1).max_difference, 1);

        s.box_material->base_color.a = 0.55f;
        int shadowed = 0;
        EXPECT_GE(shadow_iou(shade(s.scene("shadow_mask_kept"), *mode), s, &shadowed), 0.98);
        EXPECT_GT(shadowed, 300);

        s.box_material->base_color.a = 1.0f;
        s.box_material->diffuse_map = test_texture(assets(), "test:shadow_mask_checker",
                                                   make_checker(64, 4, {255, 255, 255, 255}, {255, 255, 255, 0}), true);
        const Image holes = shade(s.scene("shadow_mask_checker"), *mode);
        int cpu = 0, gpu = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (s.cpu_shadowed(x, y).value_or(false)) {
                    ++cpu;
                    gpu += gpu_shadowed(holes, x, y, s) ? 1 : 0;
                }
        ASSERT_GT(cpu, 300);
        EXPECT_GT(double(gpu) / cpu, 0.3) << gpu << " of " << cpu;
        EXPECT_LT(double(gpu) / cpu, 0.7) << gpu << " of " << cpu;
    }
}

// A rail 43 m long running away from the camera, its shadow a stripe on the plane through all four cascades: the
// shadowed pixels equal a CPU ray cast's within a one-pixel border in every cascade, and no row (no view distance)
// has more than 2 pixels that disagree, so the stripe has no step where one cascade hands over to the next.
TEST_F(Shadows, AShadowThroughEveryCascadeHasNoStepAtTheirBoundaries) {
    constexpr int kW = 192, kH = 128;
    const glm::dvec3 lo(-1.0, -3.0, 1.2), hi(0.0, 40.0, 1.6);  // the rail's box
    const glm::vec3 to_light = glm::normalize(glm::vec3(0.8f, 0.1f, 1.0f));
    PlaneLights lights;
    lights.point_color = glm::vec3(0.0f);
    lights.sun_direction = to_light;
    lights.sun_color = glm::vec3(0.9f);
    lights.ambient = glm::vec3(0.1f);
    Scene scene = lit_plane_scene("shadow_rail", matte("plane", glm::vec3(0.8f)), 90.0f, lights);
    Scene rail = single_mesh_scene("shadow_rail_bar", make_cube(1.0f, matte("rail", glm::vec3(0.3f, 0.5f, 0.9f))));
    rail.objects[0].transform.translation = glm::vec3((lo + hi) * 0.5);
    rail.objects[0].transform.scale = glm::vec3(hi - lo);
    scene.append(std::move(rail));
    Camera camera;
    camera.eye = glm::vec3(-3.5f, -6.0f, 2.2f);  // on the side the shadow falls (the light is towards +x)
    camera.target = glm::vec3(-1.5f, 6.0f, 0.0f);
    camera.up = glm::vec3(0.0f, 0.0f, 1.0f);
    camera.far_plane = 200.0f;

    auto hits_rail = [&](glm::dvec3 o, glm::dvec3 d) { return ray_hits_box(lo, hi, o, d); };
    const glm::dmat4 inv = glm::inverse(glm::dmat4(camera.projection(float(kW) / float(kH)) * camera.view()));
    // nullopt: the rail or no plane in that pixel; else whether the plane point there is in the rail's shadow.
    auto cpu_shadowed = [&](int x, int y) -> std::optional<bool> {
        const double nx = (x + 0.5) / kW * 2.0 - 1.0, ny = (y + 0.5) / kH * 2.0 - 1.0;
        const glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
        const glm::dvec3 eye = glm::dvec3(a) / a.w, dir = glm::dvec3(b) / b.w - eye;
        if (hits_rail(eye, dir) || dir.z >= 0.0) return std::nullopt;
        const glm::dvec3 p = eye - dir * (eye.z / dir.z);
        if (std::abs(p.x) > 44.0 || std::abs(p.y) > 44.0) return std::nullopt;
        return hits_rail(p, glm::dvec3(to_light));
    };
    const Image image = render(scene, camera, {}, kW, kH);
    RenderSettings cascades_view;
    cascades_view.view = ViewMode::Cascades;
    const Image cascade = render(scene, camera, cascades_view, kW, kH);
    ASSERT_EQ(renderer().stats().shadow_cascades, 4);
    const double ambient = 0.8 * 0.1, lit = ambient + 0.8 * 0.9 * double(to_light.z);
    const int threshold = (to_srgb_byte(ambient) + to_srgb_byte(lit)) / 2;

    int inter = 0, uni = 0, worst_row = 0;
    int per_cascade[4] = {0, 0, 0, 0};
    for (int y = 1; y < kH - 1; ++y) {
        int row_misses = 0;
        for (int x = 1; x < kW - 1; ++x) {
            bool any = false, all = true, other = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::optional<bool> c = cpu_shadowed(x + dx, y + dy);
                    if (!c) other = true;
                    any |= c.value_or(false), all &= c.value_or(false);
                }
            if (other || any != all) continue;
            const bool gpu = image.at(x, y)[0] < threshold;
            inter += gpu && all ? 1 : 0;
            uni += gpu || all ? 1 : 0;
            row_misses += gpu != all ? 1 : 0;
            if (all) {  // which cascade shades it (red, green, blue, yellow in the cascade view)
                const int r = cascade.at(x, y)[0], g = cascade.at(x, y)[1], b = cascade.at(x, y)[2];
                const int c = r > b + 20 && g > b + 20   ? 3
                              : r > g + 20 && r > b + 20 ? 0
                              : g > r + 20 && g > b + 20 ? 1
                              : b > r + 20 && b > g + 20 ? 2
                                                         : -1;
                if (c >= 0) ++per_cascade[c];
            }
        }
        worst_row = std::max(worst_row, row_misses);
    }
    for (int c = 0; c < 4; ++c)
        EXPECT_GE(per_cascade[c], 15) << "shadowed pixels in cascade " << c
                                      << save_for_inspection("rail", image, cascade);
    EXPECT_GE(uni > 0 ? double(inter) / uni : 0.0, 0.97);
    EXPECT_LE(worst_row, 2);
    ::testing::Test::RecordProperty("rail", "IoU " + std::to_string(uni > 0 ? double(inter) / uni : 0.0) +
                                                ", worst row " + std::to_string(worst_row) + ", per cascade " +
                                                std::to_string(per_cascade[0]) + "/" + std::to_string(per_cascade[1]) +
                                                "/" + std::to_string(per_cascade[2]) + "/" +
                                                std::to_string(per_cascade[3]));
}

// Each cascade draws only the casters that can reach it: along a row of 24 boxes running 60 m away from a camera
// that looks down it, the near cascades leave the far boxes out, and the counts add up. (That nothing which reaches
// a cascade is left out is ShadowCascades.CasterCullingKeepsEverySphereThatReachesACascade; every picture above is
// drawn with the culling.)
TEST_F(Shadows, CascadesDrawOnlyTheCastersThatReachThem) {
    PlaneLights lights;
    lights.point_color = glm::vec3(0.0f);
    Scene scene = lit_plane_scene("shadow_row", matte("plane", glm::vec3(0.8f)), 140.0f, lights);
    constexpr int kBoxes = 24;
    for (int i = 0; i < kBoxes; ++i) {
        Scene box = single_mesh_scene("shadow_row_box", make_cube(0.8f, matte("box", glm::vec3(0.3f, 0.5f, 0.9f))));
        box.objects[0].transform.translation = glm::vec3(0.0f, 2.5f * float(i), 0.4f);
        scene.append(std::move(box));
    }
    Camera camera;
    camera.eye = glm::vec3(0.0f, -3.0f, 2.0f);
    camera.target = glm::vec3(0.0f, 10.0f, 0.0f);
    camera.up = glm::vec3(0.0f, 0.0f, 1.0f);
    camera.far_plane = 200.0f;
    const Image image = render(scene, camera, {}, 160, 90);
    int box_pixels = 0;  // the boxes are blue, the plane grey
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) box_pixels += image.at(x, y)[2] > image.at(x, y)[0] + 40 ? 1 : 0;
    EXPECT_GT(box_pixels, 100);
    const FrameStats& stats = renderer().stats();
    ASSERT_EQ(stats.shadow_cascades, 4);
    const DrawLists& lists = renderer().draw_lists();
    const int opaque = int(lists.forward_opaque.size() + lists.deferred_opaque.size());
    EXPECT_EQ(opaque, kBoxes + 1);
    EXPECT_EQ(stats.shadow_casters_drawn + stats.shadow_casters_culled, 4 * opaque);
    EXPECT_GT(stats.shadow_casters_culled, opaque) << stats.shadow_casters_drawn << " drawn";
    EXPECT_GE(stats.shadow_casters_drawn, opaque) << "each caster is in at least one cascade here";
    ::testing::Test::RecordProperty("caster_draws",
                                    std::to_string(stats.shadow_casters_drawn) + " of " + std::to_string(4 * opaque));
}

// The shadow cache: a frame like the last draws no cascade (and plans no shadow step) and shows the same picture;
// moving a caster, cutting it away (its MASK material's alpha), or changing the map's size draws every cascade again;
// a camera moved by a fraction of a texel keeps the texel-snapped cascades. Each cached picture equals the one drawn
// without the cache (every cascade drawn).
TEST_F(Shadows, TheCacheDrawsOnlyTheCascadesThatChanged) {
    BoxScene s;
    Material mask;
    mask.name = "mask";
    mask.shading = ShadingModel::MetallicRoughness;
    mask.base_color = glm::vec4(0.3f, 0.5f, 0.9f, 0.55f);
    mask.alpha_mode = AlphaMode::Mask;
    mask.alpha_cutoff = 0.5f;
    s.box_material = mask;
    Scene scene = s.scene("shadow_cache");
    Camera camera = camera_looking_at_origin(kDistance, kFov);
    RenderSettings cached, uncached;
    uncached.shadows.cache = false;
    auto frame = [&](const RenderSettings& settings) { return render(scene, camera, settings, kSize, kSize); };
    auto has_shadow_step_in = [](const FramePlan& plan) {
        for (const PlannedPass& step : plan.steps)
            if (std::string(step.name()) == "shadows") return true;
        return false;
    };
    auto expect_as_uncached = [&](const std::string& name, const Image& image) {
        const Image reference = frame(uncached);
        EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 4) << name;
        EXPECT_EQ(compare_images(image, reference, 0).max_difference, 0) << name;
    };

    const Image first = frame(cached);
    EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 4);
    EXPECT_GT(shadow_iou(first, s), 0.98);
    // Planning a frame draws nothing, so it must not count as drawn (`--print-plan`).
    scene.objects[1].transform.translation.x += 0.3f;
    EXPECT_TRUE(has_shadow_step_in(renderer().plan(scene, camera, cached)));
    scene.objects[1].transform.translation.x -= 0.3f;
    const Image again = frame(cached);
    EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 0);
    EXPECT_FALSE(has_shadow_step_in(renderer().last_plan()));
    EXPECT_EQ(compare_images(again, first, 0).max_difference, 0);

    scene.objects[1].transform.translation.x += 0.3f;  // the box moves
    const Image moved = frame(cached);
    EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 4);
    EXPECT_GT(compare_images(moved, first, 2).fraction_over, 0.01) << "the shadow moved";
    expect_as_uncached("moved", moved);

    scene.materials[scene.objects[1].mesh.materials[0]].desc.base_color.a = 0.45f;  // now cut away: no shadow
    const Image cut = frame(cached);
    EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 4);
    EXPECT_LT(shadow_iou(cut, s), 0.05);
    expect_as_uncached("cut away", cut);

    scene.materials[scene.objects[1].mesh.materials[0]].desc.base_color.a = 0.55f;
    frame(cached);
    camera.eye.x += 1e-4f;  // far less than a texel of the first cascade
    const Image nudged = frame(cached);
    EXPECT_LT(renderer().stats().shadow_cascades_drawn, 4);
    expect_as_uncached("camera nudged", nudged);

    cached.shadows.resolution = 512;
    const Image smaller = frame(cached);
    EXPECT_EQ(renderer().stats().shadow_cascades_drawn, 4) << "a new map";
    uncached.shadows.resolution = 512;
    expect_as_uncached("resolution", smaller);
}

// Only transparent meshes (which cast no shadows): no shadow step, and the picture is the one without shadows (the
// shaders must not read a map nobody drew).
TEST_F(Shadows, OnlyTransparentMeshesDrawNoShadows) {
    Material glass = matte("glass", glm::vec3(0.6f, 0.7f, 0.8f));
    glass.opacity = 0.5f;
    PlaneLights lights;
    lights.sun_direction = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));
    const Scene scene = lit_plane_scene("shadow_transparent", glass, 10.0f, lights);
    const Image on = shade(scene);
    EXPECT_EQ(renderer().stats().shadowed_lights, 0);
    for (const PlannedPass& step : renderer().last_plan().steps) EXPECT_STRNE(step.name(), "shadows");
    EXPECT_IMAGES_CLOSE("shadow_transparent", on, shade(scene, forward_mode(), false), 0, 0.0);
}

TEST_F(Shadows, EveryModeDrawsTheSameShadows) {
    const BoxScene s;
    Scene scene = s.scene("shadow_modes");
    for (int i = 0; i < 4; ++i) {
        Light l;
        l.position = glm::vec3(-1.5f + float(i), 1.0f - 0.5f * float(i), 0.6f);
        l.radius = 2.5f;
        l.color = glm::vec3(0.5f, 0.4f + 0.1f * float(i), 0.3f);
        scene.lights.push_back(l);
    }
    const Image reference = shade(scene);
    EXPECT_EQ(renderer().stats().shadowed_lights, 5) << "the sun and the four point lights";
    EXPECT_EQ(renderer().stats().shadowed_local_lights, 4);
    EXPECT_EQ(renderer().stats().shadow_cascades, 4);
    EXPECT_GT(renderer().stats().shadow_map_bytes, 0u);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        EXPECT_IMAGES_CLOSE(std::string("shadow_modes_") + mode->name, shade(scene, *mode), reference, 2, 0.001);
        bool sampled = false;
        for (const PlannedPass& step : renderer().last_plan().steps)
            sampled |= step.samples_resource(FrameResource::ShadowMap);
        EXPECT_TRUE(sampled) << mode->name;
    }
    // A light that casts no shadows (scene files: "shadows": false) draws none.
    EXPECT_LT(shadow_iou(shade(s.scene("shadow_off_light", false)), s), 0.05);
}

}  // namespace
}  // namespace lucerna::test
