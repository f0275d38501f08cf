// Point and spot light shadows (the atlas, docs/shadows.md) against a CPU ray cast: a box between the lit plane and
// one point light (then one spot): the plane pixels the GPU draws in shadow equal those whose segment to the light
// hits the box, within a one-pixel border (IoU >= 0.98), in forward and deferred (light volumes); every mode draws the
// same shadows as forward; among 1024 lights every mode shadows the same K; the cache keeps faces of a still frame
// and every cached picture equals the uncached one; a light without shadows casts none.
#include <gtest/gtest.h>

#include <optional>

#include "core/srgb.hpp"
#include "render/render_modes.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/procedural_meshes.hpp"
#include "support/blinn_phong.hpp"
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
constexpr double kAlbedo = 0.8, kAmbient = 0.08;

struct LocalBoxScene {
    glm::vec3 light{0.8f, 0.5f, 2.6f};
    float radius = 8.0f;
    glm::vec3 box_centre{0.1f, 0.0f, 1.0f};
    float box_size = 0.7f;
    bool spot = false;
    glm::vec3 spot_axis = glm::normalize(glm::vec3(-0.15f, -0.1f, -1.0f));
    float inner = 0.45f, outer = 0.6f;

    Scene scene(const std::string& name, bool casts = true) const {
        PlaneLights lights;
        lights.point_position = light;
        lights.point_radius = radius;
        lights.point_color = glm::vec3(1.0f);
        lights.sun_intensity = 0.0f;  // the point light alone (and ambient)
        lights.ambient = glm::vec3(float(kAmbient));
        Scene s = lit_plane_scene(name, matte("plane", glm::vec3(float(kAlbedo))), 10.0f, lights);
        Light& l = s.lights[0];
        l.casts_shadows = casts;
        if (spot) {
            l.type = Light::Type::Spot;
            l.spot_axis = spot_axis;
            l.inner_cone = inner;
            l.outer_cone = outer;
        }
        Scene box = single_mesh_scene(name + "_box", make_cube(box_size, matte("box", glm::vec3(0.3f, 0.5f, 0.9f))));
        box.objects[0].transform.translation = box_centre;
        s.append(std::move(box));
        return s;
    }
    bool hits_box(glm::dvec3 o, glm::dvec3 d, double t_max) const {
        const glm::dvec3 half(0.5 * double(box_size));
        return ray_hits_box(glm::dvec3(box_centre) - half, glm::dvec3(box_centre) + half, o, d, t_max);
    }
    // The plane's colour at p lit and unlit by the light (sRGB bytes).
    std::pair<int, int> lit_and_dark(glm::dvec3 p) const {
        const CpuSurface s{.position = p, .normal = {0, 0, 1}, .albedo = glm::dvec3(kAlbedo), .specular = {}};
        glm::dvec3 c = cpu_point_light(s, glm::dvec3(light), double(radius), glm::dvec3(1.0), {0, 0, kDistance});
        if (spot) {  // KHR_lights_punctual's smooth cone
            const glm::dvec3 to_light = glm::normalize(glm::dvec3(light) - p);
            const double cos_o = std::cos(double(outer)), cos_i = std::cos(double(inner));
            const double t =
                std::clamp((glm::dot(glm::dvec3(spot_axis), -to_light) - cos_o) / (cos_i - cos_o), 0.0, 1.0);
            c *= t * t;
        }
        const double dark = kAmbient * kAlbedo;
        return {to_srgb_byte(dark + c.x), to_srgb_byte(dark)};
    }
    // Per pixel: nullopt where the camera sees the box or the light is too faint to tell, else whether the plane
    // point's segment to the light hits the box.
    std::optional<bool> cpu_shadowed(int x, int y) const {
        const glm::dvec3 p = plane_point(x, y, kSize, kDistance, kFov), eye(0, 0, kDistance);
        if (hits_box(eye, p - eye, 1.0)) return std::nullopt;
        const auto [lit, dark] = lit_and_dark(p);
        if (lit - dark < 24) return std::nullopt;
        return hits_box(p, glm::dvec3(light) - p, 1.0);
    }
    bool gpu_shadowed(const Image& image, int x, int y) const {
        const auto [lit, dark] = lit_and_dark(plane_point(x, y, kSize, kDistance, kFov));
        return image.at(x, y)[0] < (lit + dark) / 2;
    }
};

class LocalShadows : public GlTest {
protected:
    static Image shade(const Scene& scene, const RenderModeInfo& mode = forward_mode(), RenderSettings settings = {}) {
        apply_mode(mode, settings);
        return render(scene, camera_looking_at_origin(kDistance, kFov), settings, kSize, kSize);
    }
    static double shadow_iou(const Image& image, const LocalBoxScene& s, int* shadowed_count = nullptr) {
        return test::shadow_iou(
            kSize, kSize, [&](int x, int y) { return s.cpu_shadowed(x, y); },
            [&](int x, int y) { return s.gpu_shadowed(image, x, y); }, shadowed_count);
    }
    static void expect_ray_cast(const LocalBoxScene& s, const char* what) {
        for (const RenderModeInfo* mode : {&forward_mode(), &render_mode("deferred")}) {
            const Image image = shade(s.scene(what), *mode);
            expect_not_blank(std::string(what) + "_" + mode->name, image, 0.5);
            EXPECT_EQ(renderer().stats().shadowed_local_lights, 1) << mode->name;
            int shadowed = 0;
            const double iou = shadow_iou(image, s, &shadowed);
            EXPECT_GT(shadowed, 300) << "the shadow is in view";
            EXPECT_GE(iou, 0.98) << what << " " << mode->name;
            ::testing::Test::RecordProperty(std::string(what) + "_iou_" + mode->name, std::to_string(iou));
            // Without shadows (the light's own switch, then --shadows off) those pixels are lit: the test can fail.
            EXPECT_LT(shadow_iou(shade(s.scene(what, false), *mode), s), 0.05) << mode->name;
            RenderSettings off;
            off.shadows.local_lights = 0;
            EXPECT_LT(shadow_iou(shade(s.scene(what), *mode, off), s), 0.05) << mode->name;
            EXPECT_EQ(renderer().stats().shadowed_local_lights, 0);
        }
    }
};

TEST_F(LocalShadows, APointLightsBoxShadowEqualsTheCpuRayCastInForwardAndDeferred) {
    expect_ray_cast(LocalBoxScene{}, "point_shadow");
    EXPECT_EQ(renderer().stats().shadow_faces, 0);
    shade(LocalBoxScene{}.scene("point_shadow"));
    EXPECT_EQ(renderer().stats().shadow_faces, 6);
}

TEST_F(LocalShadows, ASpotsBoxShadowEqualsTheCpuRayCastInForwardAndDeferred) {
    LocalBoxScene s;
    s.spot = true;
    s.light = glm::vec3(0.3f, 0.4f, 3.0f);
    s.box_centre = glm::vec3(0.0f, 0.1f, 1.2f);
    s.box_size = 0.6f;
    expect_ray_cast(s, "spot_shadow");
    shade(s.scene("spot_shadow"));
    EXPECT_EQ(renderer().stats().shadow_faces, 1) << "a spot within 60 degrees has one face";
}

// A box resting on the plane: its shadow from a point light touches its base (no peter-panning) and a plane with
// nothing between it and the light has no acne (shadows on = off within 1/255).
TEST_F(LocalShadows, NoAcneAndNoPeterPanning) {
    LocalBoxScene s;
    s.box_centre = glm::vec3(1.4f, 0.0f, 10.0f);  // out of the way: the plane alone
    const Image on = shade(s.scene("local_acne"));
    expect_not_blank("local_acne", on, 0.5);
    EXPECT_EQ(renderer().stats().shadowed_local_lights, 1);
    EXPECT_IMAGES_CLOSE("local_acne", on, shade(s.scene("local_acne", false)), 1, 0.0);
    s.box_centre = glm::vec3(0.1f, 0.0f, 0.35f);  // resting on the plane
    const Image resting = shade(s.scene("local_resting"));
    EXPECT_GE(shadow_iou(resting, s), 0.98);
}

// Several point lights and a spot among them with shadows, the sun's too: every mode equals forward within 2/255 on
// 99.9% of the pixels, and every shading step of each mode samples the shadow texture.
TEST_F(LocalShadows, EveryModeDrawsTheSameShadows) {
    LocalBoxScene s;
    Scene scene = s.scene("local_modes");
    scene.lights[1].intensity = 0.6f;  // the sun back on
    for (int i = 0; i < 5; ++i) {
        Light l;
        l.position = glm::vec3(-1.5f + 0.8f * float(i), 1.0f - 0.4f * float(i), 1.6f + 0.1f * float(i));
        l.radius = 3.0f;
        l.color = glm::vec3(0.5f, 0.4f + 0.1f * float(i), 0.3f);
        if (i == 2) {
            l.type = Light::Type::Spot;
            l.spot_axis = glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f));
            l.outer_cone = 0.7f;
            l.inner_cone = 0.3f;
        }
        scene.lights.push_back(l);
    }
    const Image reference = shade(scene);
    expect_not_blank("local_modes", reference, 0.5);
    EXPECT_EQ(renderer().stats().shadowed_local_lights, 6);
    EXPECT_EQ(renderer().stats().shadowed_lights, 7);
    const std::vector<int> chosen = renderer().shadows().shadowed_local_lights();
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        EXPECT_IMAGES_CLOSE(std::string("local_modes_") + mode->name, shade(scene, *mode), reference, 2, 0.001);
        EXPECT_EQ(renderer().shadows().shadowed_local_lights(), chosen) << mode->name;
        for (const PlannedPass& step : renderer().last_plan().steps) {
            const std::string name = step.name();
            if (name == "lights" || name == "compose" || name == "forward") {
                EXPECT_TRUE(step.samples_resource(FrameResource::ShadowMap)) << mode->name << " " << name;
            }
        }
    }
}

// 1024 lights in the hall: every mode shadows the same K = 8, the most important first, and the stats say so.
TEST_F(LocalShadows, AmongManyLightsEveryModeShadowsTheSameK) {
    Scene hall = make_hall(assets(), {});
    std::erase_if(hall.lights, [](const Light& l) { return l.type == Light::Type::Point; });
    add_random_point_lights(hall, 1024, 17);
    std::vector<int> chosen;
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings settings;
        apply_mode(*mode, settings);
        expect_not_blank(std::string("hall_k_") + mode->name, render(hall, hall.camera, settings, 96, 54));
        const FrameStats& stats = renderer().stats();
        EXPECT_EQ(stats.shadowed_local_lights, 8) << mode->name;
        EXPECT_GT(stats.shadow_faces, 0);
        if (chosen.empty()) chosen = renderer().shadows().shadowed_local_lights();
        EXPECT_EQ(renderer().shadows().shadowed_local_lights(), chosen) << mode->name;
    }
    ASSERT_EQ(chosen.size(), 8u);
    const auto& lights = renderer().shadows().local().lights;
    for (std::size_t i = 1; i < lights.size(); ++i) EXPECT_GE(lights[i - 1].importance, lights[i].importance);
}

// A still frame draws no face again; a moved light redraws its faces only; a moved box all that see it; each cached
// picture equals the one drawn without the cache.
TEST_F(LocalShadows, TheCacheDrawsOnlyTheFacesThatChanged) {
    LocalBoxScene s;
    Scene scene = s.scene("local_cache");
    Light second;
    second.position = glm::vec3(-1.2f, -0.6f, 2.0f);
    second.radius = 5.0f;
    second.color = glm::vec3(0.4f);
    scene.lights.push_back(second);
    RenderSettings uncached;
    uncached.shadows.cache = false;
    auto frame = [&](const Scene& sc) {
        const Image image = shade(sc);
        return std::pair{image, renderer().stats().shadow_faces_drawn};
    };
    auto [first, drawn_first] = frame(scene);
    EXPECT_GT(drawn_first, 0);
    auto [still, drawn_still] = frame(scene);
    EXPECT_EQ(drawn_still, 0) << "nothing changed";
    for (const PlannedPass& step : renderer().last_plan().steps) EXPECT_STRNE(step.name(), "shadows");
    EXPECT_IMAGES_CLOSE("local_cache_still", still, shade(scene, forward_mode(), uncached), 0, 0.0);
    // The second light moves: only its faces.
    scene.lights.back().position.x += 0.3f;
    auto [moved, drawn_moved] = frame(scene);
    EXPECT_GT(drawn_moved, 0);
    EXPECT_LE(drawn_moved, 6);
    EXPECT_IMAGES_CLOSE("local_cache_light", moved, shade(scene, forward_mode(), uncached), 0, 0.0);
    // The box moves: every visible face again.
    frame(scene);
    scene.objects.back().transform.translation.x += 0.2f;
    auto [box, drawn_box] = frame(scene);
    EXPECT_EQ(drawn_box, renderer().stats().shadow_faces - renderer().stats().shadow_faces_hidden);
    EXPECT_IMAGES_CLOSE("local_cache_box", box, shade(scene, forward_mode(), uncached), 0, 0.0);
}

}  // namespace
}  // namespace lucerna::test
