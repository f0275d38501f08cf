// glTF files into the Scene (src/scene/gltf_import): objects per mesh instance with world transforms, materials with
// their images registered in the ImageLibrary, cameras and lights, scene files placing a glTF model. No GL.
#include <gtest/gtest.h>

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "scene/gltf_import.hpp"
#include "scene/scene_loader.hpp"
#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

bool near(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(a[c][r] - b[c][r]) > 1e-5f) return false;
    return true;
}

TEST(GltfScene, QuadBecomesOneObjectWithTwoMetallicRoughnessMaterials) {
    const auto dir = temp_dir("gltf_scene_quad");
    write_file(dir / "quad.gltf", two_primitive_quad().gltf_embedded());
    AssetCache assets;
    const Scene scene = load_scene(dir / "quad.gltf", assets);
    ASSERT_EQ(scene.objects.size(), 1u);
    const SceneObject& object = scene.objects[0];
    ASSERT_EQ(object.mesh.materials.size(), 2u);
    const SceneMaterial& m0 = scene.material(object, 0);
    const SceneMaterial& m1 = scene.material(object, 1);
    EXPECT_EQ(m0.desc.shading, ShadingModel::MetallicRoughness);
    ASSERT_TRUE(m0.maps.diffuse);
    EXPECT_TRUE(m0.maps.diffuse->loaded);
    EXPECT_NE(m0.maps.diffuse->name.find("quad.gltf#image"), std::string::npos) << m0.maps.diffuse->name;
    EXPECT_TRUE(m0.maps.normal);
    EXPECT_EQ(m0.tangents, TangentMode::Vertex);
    EXPECT_TRUE(m1.maps.occlusion);
    EXPECT_TRUE(m1.maps.metallic_roughness);
    EXPECT_EQ(m1.desc.alpha_mode, AlphaMode::Mask);
    EXPECT_TRUE(m1.desc.double_sided);
    EXPECT_EQ(scene.tonemap, "khronos-neutral");
    EXPECT_FALSE(scene.lights.empty());  // the default rig
    // Loading again reads the file once: the same geometry.
    const Scene again = load_scene(dir / "quad.gltf", assets);
    EXPECT_EQ(again.objects[0].mesh.data, object.mesh.data);
}

// A file's point lights are physical (1/d², candela); the default rig of a file without lights keeps the window.
TEST(GltfScene, FileLightsFallOffAsInverseSquare) {
    const auto dir = temp_dir("gltf_scene_lights");
    GltfWriter w = node_hierarchy();
    w.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    w.doc()["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 4.0}, {"range", 3.0}}};
    w.doc()["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"] = 0;
    write_file(dir / "lit.gltf", w.gltf_embedded());
    write_file(dir / "unlit.gltf", node_hierarchy().gltf_embedded());
    AssetCache assets;
    const Scene lit = load_scene(dir / "lit.gltf", assets);
    ASSERT_EQ(lit.lights.size(), 1u);
    EXPECT_EQ(lit.lights[0].falloff, Light::Falloff::InverseSquare);
    EXPECT_FLOAT_EQ(lit.lights[0].radius, 3.0f);
    EXPECT_FLOAT_EQ(lit.lights[0].intensity, 4.0f);
    const Scene unlit = load_scene(dir / "unlit.gltf", assets);
    ASSERT_FALSE(unlit.lights.empty());
    for (const Light& l : unlit.lights) EXPECT_EQ(l.falloff, Light::Falloff::Window);
}

// KHR_lights_punctual spots: a spot shines along its node's -Z (here turned 90 degrees about +X: along +Y), with the
// file's cone angles.
TEST(GltfScene, SpotLightsShineAlongTheirNodesMinusZ) {
    const auto dir = temp_dir("gltf_scene_spot");
    GltfWriter w = node_hierarchy();
    w.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    w.doc()["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"}, {"range", 4.0}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}}};
    w.doc()["nodes"][2]["matrix"] = {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 5, 6, 7, 1};
    w.doc()["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"] = 0;
    write_file(dir / "spot.gltf", w.gltf_embedded());
    AssetCache assets;
    const Scene scene = load_scene(dir / "spot.gltf", assets);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& l = scene.lights[0];
    EXPECT_EQ(l.type, Light::Type::Spot);
    EXPECT_EQ(l.falloff, Light::Falloff::InverseSquare);
    EXPECT_NEAR(glm::distance(l.spot_axis, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(l.position, glm::vec3(5, 6, 7)), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(l.inner_cone, 0.2f);
    EXPECT_FLOAT_EQ(l.outer_cone, 0.4f);
    EXPECT_FALSE(scene.diagnostics.contains("spot")) << "no warning: spots are spots";
}

// Orthographic cameras become orthographic scene cameras: ymag the half height, the near and far planes the file's.
TEST(GltfScene, OrthographicCameraIsOrthographic) {
    const auto dir = temp_dir("gltf_scene_ortho");
    GltfWriter w = node_hierarchy();
    w.doc()["cameras"] = {
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 3.0}, {"ymag", 2.0}, {"znear", 0.1}, {"zfar", 50.0}}}}};
    w.doc()["nodes"][0]["camera"] = 0;
    write_file(dir / "ortho.gltf", w.gltf_embedded());
    AssetCache assets;
    const Scene scene = load_scene(dir / "ortho.gltf", assets);
    EXPECT_TRUE(scene.has_camera);
    EXPECT_TRUE(scene.camera.orthographic);
    EXPECT_FLOAT_EQ(scene.camera.ortho_half_height, 2.0f);
    EXPECT_FLOAT_EQ(scene.camera.near_plane, 0.1f);
    EXPECT_FLOAT_EQ(scene.camera.far_plane, 50.0f);
    EXPECT_FALSE(scene.diagnostics.contains("orthographic"));
    // The projection maps y = +-ymag to the picture's top and bottom whatever the distance.
    const glm::mat4 p = scene.camera.projection(1.5f);
    for (float z : {-1.0f, -20.0f}) {
        const glm::vec4 top = p * glm::vec4(3.0f, 2.0f, z, 1.0f);
        EXPECT_NEAR(top.y / top.w, 1.0f, 1e-6f);
        EXPECT_NEAR(top.x / top.w, 1.0f, 1e-6f);  // x: ymag times the aspect
    }
}

TEST(GltfScene, NodeHierarchyGivesWorldTransforms) {
    const auto dir = temp_dir("gltf_scene_nodes");
    write_file(dir / "nodes.gltf", node_hierarchy().gltf_embedded());
    AssetCache assets;
    const Scene scene = load_scene(dir / "nodes.gltf", assets);
    ASSERT_GE(scene.objects.size(), 1u);
    // parent: T(1,0,0) R(90 deg about Z) S(2); child: T(0,1,0).
    const glm::mat4 parent = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)) *
                             glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    const glm::mat4 expected = parent * glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
    bool found = false;
    for (const SceneObject& o : scene.objects) found = found || near(o.transform.matrix(), expected);
    EXPECT_TRUE(found) << "no object at the child's world transform";
}

// Small and mirrored scales keep their transform: glm::decompose refused determinants under float epsilon (any scale
// below about 0.005, e.g. gltfpack's dequantisation scale), which left such nodes untransformed.
TEST(GltfScene, SmallAndMirroredNodeScalesKeepTheirTransform) {
    for (const glm::vec3 scale : {glm::vec3(0.001f), glm::vec3(-0.0009f, 0.0009f, 0.0009f), glm::vec3(3.0f)}) {
        GltfWriter w = two_primitive_quad();
        w.doc()["nodes"][0]["scale"] = {scale.x, scale.y, scale.z};
        w.doc()["nodes"][0]["translation"] = {-4.0, 0.5, 2.0};
        w.doc()["nodes"][0]["rotation"] = {0.0, 0.38268343, 0.0, 0.92387953};  // 45 degrees about +Y
        const auto dir = temp_dir("gltf_scene_scale");
        write_file(dir / "scaled.gltf", w.gltf_embedded());
        AssetCache assets;
        const Scene scene = load_scene(dir / "scaled.gltf", assets);
        ASSERT_EQ(scene.objects.size(), 1u);
        const glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(-4.0f, 0.5f, 2.0f)) *
                                   glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), glm::vec3(0, 1, 0)) *
                                   glm::scale(glm::mat4(1.0f), scale);
        const glm::mat4 got = scene.objects[0].transform.matrix();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(got[c][r], expected[c][r], 1e-6f + 1e-5f * std::abs(expected[c][r]))
                    << "scale " << scale.x << " element " << c << "," << r;
        EXPECT_EQ(glm::determinant(glm::mat3(got)) < 0.0f, scale.x < 0.0f);  // a mirror stays a mirror (winding)
    }
}

TEST(GltfScene, SceneFilePlacesTheModel) {
    const auto dir = temp_dir("gltf_scene_json");
    { std::ofstream(dir / "quad.glb", std::ios::binary) << two_primitive_quad(true).glb(); }
    write_file(dir / "scene.json", R"({"objects": [{"gltf": "quad.glb", "translation": [0, 2, 0]},
                                                  {"gltf": "quad.glb", "scale": 3}], "tonemap": "aces", "exposure": -1})");
    AssetCache assets;
    const Scene scene = load_scene(dir / "scene.json", assets);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].mesh.data, scene.objects[1].mesh.data);
    EXPECT_NEAR(scene.objects[0].transform.translation.y, 2.0f, 1e-6f);
    EXPECT_NEAR(scene.objects[1].transform.scale.x, 3.0f, 1e-6f);
    EXPECT_EQ(scene.tonemap, "aces");
    EXPECT_EQ(scene.exposure, -1.0f);
    write_file(dir / "bad.json", R"({"objects": [{"gltf": "quad.glb", "material": {}}]})");
    try {
        load_scene(dir / "bad.json", assets);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("objects[0].material"), std::string::npos) << e.what();
    }
    write_file(dir / "bad_tonemap.json", R"({"objects": [{"mesh": "cube"}], "tonemap": "filmic"})");
    EXPECT_THROW(load_scene(dir / "bad_tonemap.json", assets), Error);
}

}  // namespace
}  // namespace lucerna::test
