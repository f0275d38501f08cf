// KHR_materials_ior and KHR_materials_specular read into Material: the dielectric F0 from the IOR and the colour
// factor, the weight, both textures; bad values warned with their JSON path; such materials are forward-only.
#include <gtest/gtest.h>

#include "assets/gltf_loader.hpp"
#include "scene/scene_material.hpp"
#include "support/gltf_writer.hpp"

namespace lucerna::test {
namespace {

GltfWriter with_extensions(nlohmann::json extensions) {
    GltfWriter w = vertex_colour_quad(true, true);
    w.doc()["materials"][0]["extensions"] = std::move(extensions);
    w.doc()["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_specular", "KHR_texture_transform"};
    return w;
}

TEST(GltfSpecular, IorAndSpecularGiveTheDielectricF0AndWeight) {
    const nlohmann::json texture = {{"index", 0}, {"texCoord", 1}};
    const GltfModel m = load_gltf_from_memory(with_extensions({{"KHR_materials_ior", {{"ior", 2.0}}},
                                                               {"KHR_materials_specular",
                                                                {{"specularFactor", 0.5},
                                                                 {"specularColorFactor", {1.0, 0.5, 0.25}},
                                                                 {"specularTexture", texture},
                                                                 {"specularColorTexture", texture}}}})
                                                  .gltf_embedded(),
                                              "spec.gltf", ".");
    const Material& mat = m.materials.at(0);
    const float f0 = 1.0f / 9.0f;  // ((2 - 1) / (2 + 1))^2
    EXPECT_FLOAT_EQ(mat.ior, 2.0f);
    EXPECT_NEAR(mat.dielectric_f0.r, f0, 1e-7f);
    EXPECT_NEAR(mat.dielectric_f0.g, f0 * 0.5f, 1e-7f);
    EXPECT_NEAR(mat.dielectric_f0.b, f0 * 0.25f, 1e-7f);
    EXPECT_FLOAT_EQ(mat.specular_weight, 0.5f);
    ASSERT_TRUE(mat.specular_weight_map && mat.specular_color_map);
    EXPECT_EQ(mat.specular_color_map->texcoord, 1);
    EXPECT_TRUE(mat.has_specular_extension());
    SceneMaterial scene_material;
    scene_material.desc = mat;
    EXPECT_TRUE(scene_material.forward_only());
    EXPECT_FALSE(m.diagnostics.contains("unsupported"));
}

TEST(GltfSpecular, DefaultsAreExactlyTheCoreMaterial) {
    const GltfModel m = load_gltf_from_memory(
        with_extensions({{"KHR_materials_ior", {{"ior", 1.5}}}, {"KHR_materials_specular", nlohmann::json::object()}})
            .gltf_embedded(),
        "defaults.gltf", ".");
    EXPECT_EQ(m.materials.at(0).dielectric_f0, glm::vec3(0.04f));
    EXPECT_FALSE(m.materials[0].has_specular_extension());
}

TEST(GltfSpecular, BadValuesAreWarnedWithTheirPath) {
    const GltfModel m = load_gltf_from_memory(
        with_extensions({{"KHR_materials_ior", {{"ior", 0.5}}},
                         {"KHR_materials_specular", {{"specularFactor", 3.0}, {"specularColorFactor", {1, 2}}}}})
            .gltf_embedded(),
        "bad.gltf", ".");
    EXPECT_TRUE(m.diagnostics.contains("/materials/0/extensions/KHR_materials_ior/ior: needs a number in [1, 10]"));
    EXPECT_TRUE(m.diagnostics.contains("/materials/0/extensions/KHR_materials_specular/specularColorFactor"));
    EXPECT_TRUE(m.diagnostics.contains("/materials/0/extensions/KHR_materials_specular/specularFactor"));
    EXPECT_EQ(m.materials.at(0).dielectric_f0, glm::vec3(0.04f));
    EXPECT_LE(m.materials[0].specular_weight, 1.0f);
}

}  // namespace
}  // namespace lucerna::test
