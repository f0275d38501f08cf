// Scene files rendered: per-set material overrides really reach the shader (checked with the same invariants as the
// material tests) and a deferred object from a file equals its forward twin. Parsing alone is tested without a GL
// context in tests/unit/scene_file_test.cpp.
#include <gtest/gtest.h>

#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class SceneFile : public GlTest {
protected:
    Scene load(const std::string& name, const std::string& json) {
        const auto dir = temp_dir("scene_" + name);
        write_file(dir / (name + ".json"), json);
        return load_scene(dir / (name + ".json"), assets());
    }
    static std::string cube_scene(const std::string& material, const std::string& mode = "forward") {
        return R"({"camera": {"eye": [1.5, 1.2, 2.5], "target": [0, 0, 0]}, "ambient": 0.05,
                   "lights": [{"type": "point", "position": [1, 1.5, 1.5], "radius": 6, "intensity": 1.5}],
                   "objects": [{"mesh": "cube", "render_mode": ")" +
               mode + R"(", "material": )" + material + "}]}";
    }
};

TEST_F(SceneFile, BrickNormalMapOnACubeChangesThePicture) {
    const Scene plain = load("plain_cube", cube_scene(R"({"diffuse_map": "builtin:bricks_diffuse"})"));
    const Scene bumpy = load("bumpy_cube", cube_scene(R"({"diffuse_map": "builtin:bricks_diffuse",
        "normal_map": "builtin:bricks_normal", "uv_scale": [2, 2], "specular": 0.4, "shininess": 32})"));
    ASSERT_EQ(bumpy.objects.size(), 1u);
    EXPECT_GT(compare_images(render(plain, plain.camera), render(bumpy, bumpy.camera), 4).fraction_over, 0.05);
}

TEST_F(SceneFile, NormalFactorZeroOverrideEqualsNoNormalMap) {
    const Scene plain = load("nf_plain", cube_scene(R"({"specular": 0.4})"));
    const Scene zero = load("nf_zero", cube_scene(R"({"specular": 0.4, "normal_map": "builtin:bricks_normal",
        "normal_factor": 0})"));
    EXPECT_IMAGES_CLOSE("scene_nf_zero", render(plain, plain.camera), render(zero, zero.camera), 0, 0.0);
}

TEST_F(SceneFile, DeferredCubeFromFileEqualsForward) {
    const Scene f =
        load("cube_f", cube_scene(R"({"normal_map": "builtin:bricks_normal", "specular": 0.5})", "forward"));
    const Scene d =
        load("cube_d", cube_scene(R"({"normal_map": "builtin:bricks_normal", "specular": 0.5})", "deferred"));
    EXPECT_IMAGES_CLOSE("scene_cube_modes", render(f, f.camera), render(d, d.camera), 2, 0.001);
}

}  // namespace
}  // namespace lucerna::test
