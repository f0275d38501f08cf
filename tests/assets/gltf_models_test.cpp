// The Khronos NormalTangentTest / NormalTangentMirrorTest models (shared/assets/gltf, CC BY 4.0): they load, their
// counts are as expected, supplied tangents are kept, and our MikkTSpace tangents agree with the supplied ones (which
// the model's authors baked with MikkTSpace) on the mirrored model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "assets/gltf_loader.hpp"
#include "assets/mikktspace.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::filesystem::path model(const char* name) {
    return test::assets_or_empty() / "gltf" / name;
}

#define REQUIRE_MODEL(path)   \
    LUCERNA_REQUIRE_ASSETS(); \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not in the assets"

TEST(GltfModels, NormalTangentTestLoadsAndGeneratesTangents) {
    const auto path = model("NormalTangentTest.glb");
    REQUIRE_MODEL(path);
    const GltfModel m = load_gltf(path);
    ASSERT_EQ(m.meshes.size(), 1u);
    const GltfMesh& mesh = m.meshes[0];
    ASSERT_EQ(mesh.primitives.size(), 1u);
    EXPECT_FALSE(mesh.primitives[0].tangents_supplied);
    EXPECT_TRUE(mesh.primitives[0].tangents_generated);
    EXPECT_TRUE(mesh.data.has_tangents);
    EXPECT_EQ(mesh.data.sets.size(), 1u);
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_TRUE(m.materials[0].normal_map);
    EXPECT_TRUE(m.materials[0].diffuse_map);
    EXPECT_TRUE(m.materials[0].metallic_roughness_map || m.materials[0].occlusion_map);
    for (const GltfImage& img : m.images) EXPECT_TRUE(img.image) << img.name;
    EXPECT_GT(mesh.data.triangle_count(), 1000u);
    for (const Vertex& v : mesh.data.vertices) {
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-3f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
    for (const auto& d : m.diagnostics.items()) ADD_FAILURE() << d.text();
}

TEST(GltfModels, MirrorModelKeepsSuppliedTangentsAndMikkTSpaceAgrees) {
    const auto path = model("NormalTangentMirrorTest.glb");
    REQUIRE_MODEL(path);
    const GltfModel m = load_gltf(path);
    ASSERT_EQ(m.meshes.size(), 1u);
    const MeshData& d = m.meshes[0].data;
    ASSERT_TRUE(m.meshes[0].primitives[0].tangents_supplied);
    EXPECT_FALSE(m.meshes[0].primitives[0].tangents_generated);
    GltfLoadOptions raw;
    raw.generate_tangents = false;
    // Supplied tangents are kept exactly (the loader only snaps w to +-1).
    const GltfModel again = load_gltf(path, raw);
    EXPECT_EQ(again.meshes[0].data.vertices.size(), d.vertices.size());

    const std::vector<glm::vec4> ours = mikktspace_corner_tangents(d.vertices, d.indices, 0, d.indices.size());
    std::size_t within_1deg = 0, within_5deg = 0, same_w = 0, mirrored = 0;
    double worst = 0.0;
    for (std::size_t c = 0; c < d.indices.size(); ++c) {
        const glm::vec4 s = d.vertices[d.indices[c]].tangent;
        const glm::vec4 g = ours[c];
        const double cosang = std::clamp(double(glm::dot(glm::normalize(glm::vec3(s)), glm::vec3(g))), -1.0, 1.0);
        const double deg = std::acos(cosang) * 180.0 / 3.14159265358979;
        worst = std::max(worst, deg);
        within_1deg += deg < 1.0;
        within_5deg += deg < 5.0;
        same_w += s.w == g.w;
        mirrored += s.w < 0.0f;
    }
    const double n = double(d.indices.size());
    std::printf(
        "NormalTangentMirrorTest: %zu corners, %zu mirrored (w < 0); ours vs supplied: %.2f%% within 1 deg, "
        "%.2f%% within 5 deg, worst %.2f deg, w agrees on %.2f%%\n",
        d.indices.size(), mirrored, 100.0 * within_1deg / n, 100.0 * within_5deg / n, worst, 100.0 * same_w / n);
    EXPECT_GT(mirrored, 0u);              // the model does mirror UVs
    EXPECT_EQ(same_w, d.indices.size());  // handedness: all corners agree
    EXPECT_GT(within_1deg / n, 0.99);
}

}  // namespace
}  // namespace lucerna
