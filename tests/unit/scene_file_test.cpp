// Scene files parsed without a GL context: transforms, per-set material overrides (by name and by index), render
// modes per object, built-in meshes and textures, lights and camera, and errors that name the file and the place.
#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.hpp"
#include "scene/demo_scene.hpp"
#include "scene/scene_loader.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class SceneFile : public ::testing::Test {
protected:
    void SetUp() override { register_builtin_textures(assets.images); }
    Scene load(const std::string& name, const std::string& json) {
        const auto dir = temp_dir("scene_" + name);
        write_file(dir / (name + ".json"), json);
        return load_scene(dir / (name + ".json"), assets);
    }
    AssetCache assets;
};

TEST_F(SceneFile, MaterialOverridesResolveTheirMaps) {
    const Scene scene = load("bumpy", R"({"objects": [{"mesh": "cube", "material": {
        "diffuse_map": "builtin:bricks_diffuse", "normal_map": "builtin:bricks_normal", "uv_scale": [2, 3],
        "specular": 0.4, "shininess": 32, "tangents": "vertex", "flip_green": true}}]})");
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.objects[0].mesh.materials.size(), 1u);
    const SceneMaterial& m = scene.material(scene.objects[0], 0);
    EXPECT_EQ(m.desc.uv_scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.desc.specular, glm::vec3(0.4f));
    EXPECT_EQ(m.desc.shininess, 32.0f);
    EXPECT_TRUE(m.desc.flip_green);
    EXPECT_EQ(m.tangents, TangentMode::Vertex);
    ASSERT_NE(m.maps.normal, nullptr);
    EXPECT_TRUE(m.maps.normal->loaded);
    EXPECT_EQ(m.maps.normal->bump_kind, BumpKind::NormalMap);
    ASSERT_NE(m.maps.diffuse, nullptr);
    EXPECT_EQ(m.maps.diffuse->name, "builtin:bricks_diffuse");
    EXPECT_TRUE(scene.diagnostics.empty()) << scene.diagnostics.items()[0].text();
}

TEST_F(SceneFile, OverridesBySetIndexTouchOnlyThatSet) {
    const Scene scene = load("by_index", R"({"objects": [{"mesh": "cube", "position": [1, 2, 3], "scale": 2,
        "materials": {"0": {"diffuse": [1, 0, 0]}}}, {"mesh": "cube"}]})");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.material(scene.objects[0], 0).desc.diffuse, glm::vec3(1, 0, 0));
    EXPECT_NE(scene.material(scene.objects[1], 0).desc.diffuse, glm::vec3(1, 0, 0));
    EXPECT_NE(scene.objects[0].mesh.materials[0], scene.objects[1].mesh.materials[0]);  // overrides stay per object
    EXPECT_EQ(scene.objects[0].mesh.data, scene.objects[1].mesh.data);                  // one mesh, read once
    EXPECT_EQ(scene.objects[0].transform.translation, glm::vec3(1, 2, 3));
    EXPECT_EQ(scene.objects[0].transform.scale, glm::vec3(2));
}

TEST_F(SceneFile, RenderModePerObjectIsRead) {
    const Scene scene = load("modes", R"({"objects": [{"mesh": "cube", "render_mode": "deferred"},
                                                      {"mesh": "sphere", "position": [2, 0, 0]}]})");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].mesh.render_mode, RenderMode::Deferred);
    EXPECT_EQ(scene.objects[1].mesh.render_mode, RenderMode::Forward);
    EXPECT_FALSE(scene.lights.empty());  // default rig when the file has no lights
}

// The scene-wide light culling for its own per-mesh modes (render/view `--mode scene`).
TEST_F(SceneFile, LightCullingIsRead) {
    EXPECT_EQ(load("cull_none", R"({"objects": [{"mesh": "cube"}]})").light_culling, "");
    EXPECT_EQ(load("cull_off", R"({"light_culling": "none", "objects": [{"mesh": "cube"}]})").light_culling, "");
    EXPECT_EQ(load("cull_tiled", R"({"light_culling": "tiled", "objects": [{"mesh": "cube"}]})").light_culling,
              "tiled");
    EXPECT_EQ(load("cull_clustered", R"({"light_culling": "clustered", "objects": [{"mesh": "cube"}]})").light_culling,
              "clustered");
    try {
        load("cull_bad", R"({"light_culling": "tiles", "objects": [{"mesh": "cube"}]})");
        ADD_FAILURE() << "no error for light_culling \"tiles\"";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("cull_bad.json"), std::string::npos) << m;
        EXPECT_NE(m.find("light_culling"), std::string::npos) << m;
    }
}

TEST_F(SceneFile, LightsAndCameraAreRead) {
    const Scene scene = load("lights", R"({"objects": [{"mesh": "plane"}], "ambient": 0.1,
        "camera": {"eye": [0, 1, 4], "target": [0, 0, 0], "fov": 60},
        "lights": [{"type": "point", "position": [0, 1, 0], "radius": 3, "color": [1, 0.5, 0.25]},
                   {"type": "directional", "direction": [0, 1, 0], "intensity": 0.5}]})");
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].type, Light::Type::Point);
    EXPECT_EQ(scene.lights[0].radius, 3.0f);
    EXPECT_EQ(scene.lights[0].falloff, Light::Falloff::Window);  // the default
    EXPECT_EQ(scene.lights[1].type, Light::Type::Directional);
    EXPECT_EQ(scene.ambient, glm::vec3(0.1f));
    EXPECT_TRUE(scene.has_camera);
    EXPECT_EQ(scene.camera.eye, glm::vec3(0, 1, 4));
    EXPECT_EQ(scene.camera.fov_y_degrees, 60.0f);
}

TEST_F(SceneFile, PointLightFalloffIsRead) {
    const Scene scene = load("falloff", R"({"objects": [{"mesh": "plane"}],
        "lights": [{"position": [0, 1, 0], "falloff": "inverse-square"}, {"position": [0, 2, 0], "falloff": "window"}]})");
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].falloff, Light::Falloff::InverseSquare);
    EXPECT_EQ(scene.lights[1].falloff, Light::Falloff::Window);
    try {
        load("falloff_bad", R"({"objects": [{"mesh": "plane"}], "lights": [{"falloff": "quadratic"}]})");
        ADD_FAILURE() << "no error for falloff \"quadratic\"";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("falloff_bad.json"), std::string::npos) << m;
        EXPECT_NE(m.find("lights[0].falloff"), std::string::npos) << m;
    }
}

TEST_F(SceneFile, SpotLightsAreRead) {
    const Scene scene = load("spots", R"({"objects": [{"mesh": "plane"}],
        "lights": [{"type": "spot", "position": [0, 3, 0], "direction": [0, -2, 0], "inner_angle": 10,
                    "outer_angle": 30, "radius": 8}, {"type": "spot"}]})");
    ASSERT_EQ(scene.lights.size(), 2u);
    const Light& l = scene.lights[0];
    EXPECT_EQ(l.type, Light::Type::Spot);
    EXPECT_TRUE(l.local());
    EXPECT_EQ(l.spot_axis, glm::vec3(0, -1, 0)) << "normalised: the way it shines";
    EXPECT_FLOAT_EQ(l.inner_cone, glm::radians(10.0f));
    EXPECT_FLOAT_EQ(l.outer_cone, glm::radians(30.0f));
    EXPECT_FLOAT_EQ(scene.lights[1].inner_cone, 0.0f);  // KHR_lights_punctual's defaults
    EXPECT_FLOAT_EQ(scene.lights[1].outer_cone, glm::radians(45.0f));
    EXPECT_EQ(scene.point_light_count(), 2u) << "spots are local lights";
    const std::pair<const char*, const char*> bad[] = {
        {R"({"type": "spot", "outer_angle": 95})", "lights[0].outer_angle"},
        {R"({"type": "spot", "inner_angle": 40, "outer_angle": 30})", "lights[0].inner_angle"},
        {R"({"type": "spot", "direction": [0, 0, 0]})", "lights[0].direction"},
        {R"({"type": "point", "outer_angle": 30})", "lights[0].inner_angle: only spot lights have a cone"}};
    for (const auto& [light, where] : bad) {
        try {
            load("spot_bad", std::string(R"({"objects": [{"mesh": "plane"}], "lights": [)") + light + "]}");
            ADD_FAILURE() << "no error for " << light;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
        }
    }
}

TEST_F(SceneFile, EnvironmentAndBackgroundAreRead) {
    const Scene plain = load("env_name", R"({"objects": [{"mesh": "cube"}], "environment": "sky",
        "background": "environment", "background_blur": 0.25})");
    EXPECT_TRUE(plain.environment.on());
    EXPECT_EQ(plain.environment.name, "sky");
    EXPECT_EQ(plain.background, "environment");
    EXPECT_EQ(plain.background_blur, 0.25f);
    const Scene full = load("env_object", R"({"objects": [{"mesh": "cube"}], "background": [0.5, 0.25, 1],
        "environment": {"source": "studio", "intensity": 2, "rotation": 90}})");
    EXPECT_EQ(full.environment.name, "studio");
    EXPECT_EQ(full.environment.intensity, 2.0f);
    EXPECT_EQ(full.environment.rotation_degrees, 90.0f);
    EXPECT_EQ(full.background.substr(0, 3), "0.5");
    // No environment: none, and a file without lights keeps its default rig (which an environment would replace).
    const Scene none = load("env_none", R"({"objects": [{"mesh": "cube"}], "environment": "none"})");
    EXPECT_FALSE(none.environment.on());
    ASSERT_FALSE(none.lights.empty());
    EXPECT_TRUE(none.lights.front().default_rig);
}

TEST_F(SceneFile, EnvironmentErrorsNameThePlace) {
    auto message = [&](const std::string& name, const std::string& json) {
        try {
            load(name, json);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("env_missing", R"({"objects": [{"mesh": "cube"}], "environment": "nothere.hdr"})")
                  .find("environment: 'nothere.hdr': file not found"),
              std::string::npos);
    EXPECT_NE(message("env_key", R"({"objects": [{"mesh": "cube"}], "environment": {"source": "sky", "spin": 1}})")
                  .find("environment.spin: unknown key"),
              std::string::npos);
    EXPECT_NE(message("env_bg", R"({"objects": [{"mesh": "cube"}], "background": "purple"})").find("background:"),
              std::string::npos);
    EXPECT_NE(message("env_blur", R"({"objects": [{"mesh": "cube"}], "background_blur": 2})").find("background_blur"),
              std::string::npos);
    EXPECT_NE(message("msaa", R"({"objects": [{"mesh": "cube"}], "msaa": 3})").find("msaa: expected 1, 2, 4 or 8"),
              std::string::npos);
    EXPECT_EQ(load("msaa_ok", R"({"objects": [{"mesh": "cube"}], "msaa": 4})").msaa, 4);
    // A file that is there but is no .hdr: a warning and the studio (as a missing texture: load what can be loaded).
    const auto dir = temp_dir("scene_env_text");
    write_file(dir / "text.hdr", "not an image");
    write_file(dir / "s.json", R"({"objects": [{"mesh": "cube"}], "environment": "text.hdr"})");
    const Scene scene = load_scene(dir / "s.json", assets);
    EXPECT_EQ(scene.environment.name, "studio");
    EXPECT_TRUE(scene.diagnostics.contains("lit by the built-in studio instead"));
}

TEST_F(SceneFile, MissingTextureFallsBackToThePlaceholderWithAWarning) {
    const Scene scene = load("missing_map", R"({"objects": [{"mesh": "cube", "material": {
        "diffuse_map": "no_such_texture.png"}}]})");
    const SceneMaterial& m = scene.material(scene.objects[0], 0);
    ASSERT_NE(m.maps.diffuse, nullptr);
    EXPECT_FALSE(m.maps.diffuse->loaded);
    EXPECT_FALSE(m.maps.diffuse->image.empty());  // the visible placeholder
    EXPECT_TRUE(scene.diagnostics.contains("no_such_texture.png"));
}

TEST_F(SceneFile, MtlColoursPerObject) {
    const auto dir = temp_dir("scene_mtl_colors");
    write_file(dir / "grey.obj", "mtllib grey.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl grey\nf 1 2 3\n");
    write_file(dir / "grey.mtl", "newmtl grey\nKd 0.5 0.5 0.5\n");
    write_file(dir / "s.json", R"({"objects": [{"obj": "grey.obj"}, {"obj": "grey.obj", "mtl_colors": "srgb"}]})");
    const Scene scene = load_scene(dir / "s.json", assets);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_FLOAT_EQ(scene.material(scene.objects[0], 0).desc.diffuse.r, 0.5f);
    EXPECT_NEAR(scene.material(scene.objects[1], 0).desc.diffuse.r, 0.214f, 0.001f);  // sRGB 0.5 in linear light
    write_file(dir / "bad.json", R"({"objects": [{"obj": "grey.obj", "mtl_colors": "cmyk"}]})");
    EXPECT_THROW(load_scene(dir / "bad.json", assets), Error);
}

TEST_F(SceneFile, ErrorsNameTheFileAndThePlace) {
    EXPECT_THROW(load("no_objects", R"({"objects": []})"), Error);
    auto message = [this](const std::string& name, const std::string& json) -> std::string {
        try {
            load(name, json);
        } catch (const Error& e) {
            return e.what();
        }
        return "no error";
    };
    std::string m = message("bad_mode", R"({"objects": [{"mesh": "cube", "render_mode": "sideways"}]})");
    EXPECT_NE(m.find("bad_mode.json"), std::string::npos) << m;
    EXPECT_NE(m.find("objects[0].render_mode"), std::string::npos) << m;
    m = message("bad_set", R"({"objects": [{"mesh": "cube", "materials": {"Nope": {"shininess": 3}}}]})");
    EXPECT_NE(m.find("materials.Nope"), std::string::npos) << m;
    m = message("missing_obj", R"({"objects": [{"obj": "missing.obj"}]})");
    EXPECT_NE(m.find("missing.obj"), std::string::npos) << m;
    // A missing file names the key, the value as written and where it was looked for (the scene's folder).
    EXPECT_NE(m.find("missing_obj.json: objects[0].obj: 'missing.obj': file not found (looked for /"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("scene_missing_obj_" + std::to_string(::getpid()) + "/missing.obj)"), std::string::npos) << m;
    m = message("missing_gltf", R"({"objects": [{"mesh": "cube"}, {"gltf": "sub/nope.glb"}]})");
    EXPECT_NE(m.find("objects[1].gltf: 'sub/nope.glb': file not found (looked for "), std::string::npos) << m;
    EXPECT_NE(m.find("/sub/nope.glb)"), std::string::npos) << m;
    m = message("unknown_key", R"({"objects": [{"mesh": "cube", "colour": 1}]})");
    EXPECT_NE(m.find("objects[0].colour"), std::string::npos) << m;
    m = message("bad_json", "{\n\"objects\": [\n}\n");
    EXPECT_NE(m.find("bad_json.json:3"), std::string::npos) << m;
    // Found by fuzz_scene: a literal beyond double's range is the JSON library's out_of_range, not a parse_error.
    m = message("huge_literal", R"({"objects": [{"mesh": "cube", "scale": 666e999}]})");
    EXPECT_NE(m.find("huge_literal.json"), std::string::npos) << m;
    EXPECT_NE(m.find("invalid JSON"), std::string::npos) << m;
    // A double beyond float's range (converting it would be undefined behaviour).
    m = message("beyond_float", R"({"objects": [{"mesh": "cube", "scale": [1, 1e39, 1]}]})");
    EXPECT_NE(m.find("objects[0].scale[1]"), std::string::npos) << m;
    EXPECT_NE(m.find("out of range"), std::string::npos) << m;
    m = message("beyond_float_scalar", R"({"ambient": -1e300, "objects": [{"mesh": "cube"}]})");
    EXPECT_NE(m.find("ambient: number out of range"), std::string::npos) << m;
}

// Cameras that cannot give a picture are refused with the JSON path (they used to render black or garbage).
TEST_F(SceneFile, ImpossibleCamerasAreErrorsNamingThePlace) {
    auto message = [this](const std::string& name, const std::string& camera) -> std::string {
        try {
            load(name, R"({"objects": [{"mesh": "cube"}], "camera": )" + camera + "}");
        } catch (const Error& e) {
            return e.what();
        }
        return "no error";
    };
    std::string m = message("eye_is_target", R"({"eye": [1, 2, 3], "target": [1, 2, 3]})");
    EXPECT_NE(m.find("eye_is_target.json: camera.target: equals camera.eye"), std::string::npos) << m;
    m = message("eye_at_centre", R"({"eye": [0, 0, 0]})");  // the cube's centre, the framed target
    EXPECT_NE(m.find("camera.eye"), std::string::npos) << m;
    m = message("fov_zero", R"({"eye": [0, 0, 5], "fov": 0})");
    EXPECT_NE(m.find("fov_zero.json: camera.fov: expected"), std::string::npos) << m;
    m = message("fov_200", R"({"eye": [0, 0, 5], "fov": 200})");
    EXPECT_NE(m.find("camera.fov"), std::string::npos) << m;
    m = message("fov_negative", R"({"fov": -45})");
    EXPECT_NE(m.find("camera.fov"), std::string::npos) << m;
    m = message("up_zero", R"({"eye": [0, 0, 5], "up": [0, 0, 0]})");
    EXPECT_NE(m.find("camera.up"), std::string::npos) << m;
    // Straight down with the default up is fine (the view picks another up vector), as are 1 and 179 degrees.
    EXPECT_EQ(message("down", R"({"eye": [0, 12, 0], "target": [0, 0, 0], "fov": 1})"), "no error");
    EXPECT_EQ(message("wide", R"({"eye": [0, 0, 5], "fov": 179})"), "no error");
}

}  // namespace
}  // namespace lucerna::test
