// glTF COLOR_0 and TEXCOORD_1 into MeshData::extras: normalised bytes and RGB floats, v flipped like TEXCOORD_0,
// one entry per vertex (white, 0) for primitives without them; texCoord 2
// is warned and read as 0.
#include <gtest/gtest.h>

#include "assets/gltf_loader.hpp"
#include "support/gltf_writer.hpp"

namespace lucerna::test {
namespace {

TEST(VertexExtras, ColoursAndSecondUvsArePerVertex) {
    const GltfModel m = load_gltf_from_memory(vertex_colour_quad(true).gltf_embedded(), "colours.gltf", ".");
    const MeshData& d = m.meshes.at(0).data;
    ASSERT_EQ(d.extras.size(), d.vertices.size());
    EXPECT_TRUE(d.has_colors);
    EXPECT_TRUE(d.has_uv1);
    EXPECT_EQ(d.extras[0].color, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(d.extras[2].color, glm::vec4(0, 0, 1, 1));
    // TEXCOORD_1 is 2 x TEXCOORD_0 in glTF's v-down space; ours is v-up: v1' = 1 - 2 v.
    for (std::size_t i = 0; i < d.vertices.size(); ++i) {
        EXPECT_FLOAT_EQ(d.extras[i].uv1.x, 2.0f * d.vertices[i].uv.x);
        EXPECT_FLOAT_EQ(d.extras[i].uv1.y, 1.0f - 2.0f * (1.0f - d.vertices[i].uv.y));
    }
    for (const Diagnostic& w : m.diagnostics.items())
        EXPECT_EQ(w.message.find("COLOR_0"), std::string::npos) << w.text();
}

TEST(VertexExtras, RgbFloatColoursAndPrimitivesWithoutThem) {
    GltfWriter w = vertex_colour_quad(true);
    auto& doc = w.doc();
    doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
        w.add_floats({0.5f, 0.25f, 1.0f, 0, 0, 0, 1, 1, 1, 2.0f, -1.0f, 0.5f}, "VEC3");  // out of range: clamped
    // A second primitive without COLOR_0 or TEXCOORD_1: white and 0 for its vertices.
    nlohmann::json second = doc["meshes"][0]["primitives"][0];
    second["attributes"].erase("COLOR_0");
    second["attributes"].erase("TEXCOORD_1");
    doc["meshes"][0]["primitives"].push_back(second);
    const GltfModel m = load_gltf_from_memory(w.gltf_embedded(), "rgb.gltf", ".");
    const MeshData& d = m.meshes.at(0).data;
    ASSERT_EQ(d.extras.size(), d.vertices.size());
    EXPECT_EQ(d.extras[0].color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(d.extras[3].color, glm::vec4(1.0f, 0.0f, 0.5f, 1.0f));
    for (std::size_t i = 4; i < d.vertices.size(); ++i) {
        EXPECT_EQ(d.extras[i].color, glm::vec4(1.0f));
        EXPECT_EQ(d.extras[i].uv1, glm::vec2(0.0f));
    }
}

TEST(VertexExtras, TexCoordTwoIsWarnedAndReadAsZero) {
    GltfWriter w = vertex_colour_quad(false, true);
    w.doc()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
    const GltfModel m = load_gltf_from_memory(w.gltf_embedded(), "tc2.gltf", ".");
    ASSERT_TRUE(m.materials.at(0).diffuse_map);
    EXPECT_EQ(m.materials[0].diffuse_map->texcoord, 0);
    EXPECT_TRUE(m.diagnostics.contains("baseColorTexture/texCoord: TEXCOORD_2 is not read"));
}

TEST(VertexExtras, MeshesWithoutThemHaveNone) {
    const GltfModel m = load_gltf_from_memory(two_primitive_quad().gltf_embedded(), "plain.gltf", ".");
    EXPECT_TRUE(m.meshes.at(0).data.extras.empty());
    EXPECT_FALSE(m.meshes[0].data.has_colors);
}

}  // namespace
}  // namespace lucerna::test
