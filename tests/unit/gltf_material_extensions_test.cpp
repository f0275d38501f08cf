// glTF material extensions read into Material. KHR_materials_ior and KHR_materials_specular: the dielectric F0 from
// the IOR and the colour factor, the weight, both textures. KHR_materials_clearcoat: factors, three textures and the
// coat normal's scale. Bad values are warned with their JSON path; such materials are forward-only.
#include <gtest/gtest.h>

#include "assets/gltf_loader.hpp"
#include "scene/scene_material.hpp"
#include "support/gltf_writer.hpp"

namespace lucerna::test {
namespace {

GltfWriter with_extensions(nlohmann::json extensions) {
    GltfWriter w = vertex_colour_quad(true, true);
    w.doc()["materials"][0]["extensions"] = std::move(extensions);
    w.doc()["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_specular", "KHR_materials_clearcoat",
                                 "KHR_texture_transform"};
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

TEST(GltfClearcoat, FactorsTexturesAndNormalScaleAreRead) {
    const nlohmann::json texture = {{"index", 0}, {"texCoord", 1}};
    const GltfModel m =
        load_gltf_from_memory(with_extensions({{"KHR_materials_clearcoat",
                                                {{"clearcoatFactor", 0.75},
                                                 {"clearcoatRoughnessFactor", 0.25},
                                                 {"clearcoatTexture", texture},
                                                 {"clearcoatRoughnessTexture", {{"index", 0}}},
                                                 {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}}})
                                  .gltf_embedded(),
                              "coat.gltf", ".");
    const Material& mat = m.materials.at(0);
    EXPECT_FLOAT_EQ(mat.clearcoat, 0.75f);
    EXPECT_FLOAT_EQ(mat.clearcoat_roughness, 0.25f);
    EXPECT_FLOAT_EQ(mat.clearcoat_normal_scale, 0.5f);
    ASSERT_TRUE(mat.clearcoat_map && mat.clearcoat_roughness_map && mat.clearcoat_normal_map);
    EXPECT_EQ(mat.clearcoat_map->texcoord, 1);
    EXPECT_EQ(mat.clearcoat_roughness_map->texcoord, 0);
    EXPECT_TRUE(mat.has_clearcoat() && mat.has_forward_lobes() && mat.has_normal_maps());
    EXPECT_FALSE(mat.has_specular_extension());
    SceneMaterial scene_material;
    scene_material.desc = mat;
    EXPECT_TRUE(scene_material.forward_only()) << "the G-buffer has no room for the coat";
    EXPECT_FALSE(m.diagnostics.contains("unsupported"));
}

TEST(GltfClearcoat, FactorZeroIsNoCoat) {
    const GltfModel m = load_gltf_from_memory(
        with_extensions({{"KHR_materials_clearcoat", {{"clearcoatRoughnessFactor", 0.5}}}}).gltf_embedded(),
        "nocoat.gltf", ".");
    EXPECT_FLOAT_EQ(m.materials.at(0).clearcoat, 0.0f) << "clearcoatFactor defaults to 0";
    EXPECT_FALSE(m.materials[0].has_clearcoat());
    EXPECT_FALSE(m.materials[0].has_forward_lobes());
}

TEST(GltfClearcoat, BadValuesAreWarnedWithTheirPath) {
    const GltfModel m = load_gltf_from_memory(
        with_extensions({{"KHR_materials_clearcoat",
                          {{"clearcoatFactor", 2.0},
                           {"clearcoatRoughnessFactor", "smooth"},
                           {"clearcoatTexture", 3},
                           {"clearcoatNormalTexture",
                            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2.0, 2.0}}}}}}}}}}})
            .gltf_embedded(),
        "badcoat.gltf", ".");
    const std::string at = "/materials/0/extensions/KHR_materials_clearcoat";
    EXPECT_TRUE(m.diagnostics.contains(at + "/clearcoatFactor: 2.0"));
    EXPECT_TRUE(m.diagnostics.contains(at + "/clearcoatRoughnessFactor: needs a number"));
    EXPECT_TRUE(m.diagnostics.contains(at + "/clearcoatTexture: needs an object"));
    EXPECT_TRUE(m.diagnostics.contains(at + ": KHR_texture_transform on the clearcoat textures is not applied"));
    const Material& mat = m.materials.at(0);
    EXPECT_FLOAT_EQ(mat.clearcoat, 1.0f) << "clamped";
    EXPECT_FLOAT_EQ(mat.clearcoat_roughness, 0.0f);
    EXPECT_FALSE(mat.clearcoat_map);
    ASSERT_TRUE(mat.clearcoat_normal_map);
    EXPECT_EQ(mat.clearcoat_normal_map->scale, glm::vec2(1.0f)) << "the transform is dropped, as drawn";
}

}  // namespace
}  // namespace lucerna::test
