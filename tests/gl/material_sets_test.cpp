// Material sets: one geometry, one vertex and one index buffer, each set drawn with its own material.
#include <gtest/gtest.h>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"

namespace lucerna::test {
namespace {

class MaterialSets : public GlTest {};

TEST_F(MaterialSets, TwoMaterialQuadShowsEachMaterialOnItsHalf) {
    Material red{.name = "red", .diffuse = {1.0f, 0.0f, 0.0f}};
    Material blue{.name = "blue", .diffuse = {0.0f, 0.0f, 1.0f}};
    MeshData quad = make_two_material_quad(2.0f, red, blue);
    ASSERT_EQ(quad.sets.size(), 2u);
    EXPECT_EQ(quad.sets[0], (MaterialSet{.first_index = 0, .index_count = 6, .material = 0}));
    EXPECT_EQ(quad.sets[1], (MaterialSet{.first_index = 6, .index_count = 6, .material = 1}));
    Scene scene = single_mesh_scene("two_material_quad", quad);
    scene.ambient = glm::vec3(1.0f);  // unlit: colour = albedo
    const Image image =
        render(scene, camera_looking_at_origin(2.0f / std::tan(glm::radians(15.0f)) * 0.5f, 30.0f), {}, 64, 64);
    const Rgb left = mean_rgb(image, 4, 4, 27, 59);
    const Rgb right = mean_rgb(image, 36, 4, 59, 59);
    EXPECT_NEAR(left.r, 255, 1);
    EXPECT_NEAR(left.b, 0, 1);
    EXPECT_NEAR(right.r, 0, 1);
    EXPECT_NEAR(right.b, 255, 1);
    EXPECT_EQ(renderer().stats().draw_calls, 2);  // one glDrawElements per set
}

TEST_F(MaterialSets, MergedMeshesStayGroupedByMaterial) {
    Material a{.name = "a"}, b{.name = "b"};
    MeshData mesh = make_plane(1, 1, a);
    append_mesh(mesh, make_cube(1, b), glm::mat4(1.0f));
    append_mesh(mesh, make_plane(1, 1, a), glm::mat4(1.0f));
    // Three materials (a, b, a' as separate entries) -> three contiguous sets covering all triangles in order.
    ASSERT_EQ(mesh.sets.size(), 3u);
    EXPECT_EQ(mesh.sets.back().upper_limit(), mesh.triangle_count());
    for (std::size_t i = 1; i < mesh.sets.size(); ++i)
        EXPECT_EQ(mesh.sets[i].first_index, mesh.sets[i - 1].first_index + mesh.sets[i - 1].index_count);
}

}  // namespace
}  // namespace lucerna::test
