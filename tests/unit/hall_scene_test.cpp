// The built-in colonnade hall: counts, bounds, materials and their sets, outward-facing triangles, the default
// lights, and the choice between shared-asset textures and procedural ones.
#include "scene/hall_scene.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "core/error.hpp"

namespace lucerna {
namespace {

bool inside(const Bounds& b, glm::vec3 p, float eps = 1e-4f) {
    return glm::all(glm::greaterThanEqual(p, b.min - eps)) && glm::all(glm::lessThanEqual(p, b.max + eps));
}

std::vector<const TextureMap*> maps_of(const Material& m) {
    std::vector<const TextureMap*> maps;
    for (const auto* slot : {&m.diffuse_map, &m.normal_map, &m.specular_map, &m.alpha_map})
        if (*slot) maps.push_back(&**slot);
    return maps;
}

void expect_well_formed(const MeshData& mesh, const std::string& name) {
    SCOPED_TRACE(name);
    ASSERT_FALSE(mesh.sets.empty());
    EXPECT_EQ(mesh.sets.size(), mesh.materials.size()) << "one set per material";
    std::uint32_t next = 0;
    std::set<std::uint32_t> used;
    for (const MaterialSet& set : mesh.sets) {
        EXPECT_EQ(set.first_index, next) << "sets are contiguous";
        EXPECT_GT(set.index_count, 0u);
        EXPECT_EQ(set.index_count % 3, 0u);
        EXPECT_LT(set.material, mesh.materials.size());
        used.insert(set.material);
        next = set.first_index + set.index_count;
    }
    EXPECT_EQ(next, mesh.indices.size()) << "sets cover every index";
    EXPECT_EQ(used.size(), mesh.materials.size()) << "every material is used once";
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    EXPECT_TRUE(mesh.has_tangents);
    for (const Vertex& v : mesh.vertices) {
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        ASSERT_TRUE(inside(mesh.bounds, v.position));
    }
    // Counter-clockwise triangles face where their vertex normals point (back-face culling keeps them).
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]],
                     &c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(n) < 1e-8f) continue;
        ASSERT_GT(glm::dot(n, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
    }
}

TEST(HallScene, HasColumnsArchesLightsAndTenMaterialsInItsBounds) {
    const HallScene hall = make_hall_scene();
    ASSERT_EQ(hall.meshes.size(), 2u);
    EXPECT_EQ(hall.columns, 20);
    EXPECT_EQ(hall.arches, 18);
    std::set<std::string> materials;
    for (const auto& [name, mesh] : hall.meshes) {
        expect_well_formed(mesh, name);
        for (const Material& m : mesh.materials) materials.insert(m.name);
    }
    EXPECT_GE(materials.size(), 10u);

    // 10 columns 4 m apart, 6 m to each end wall: z from -42 to 6; walls at x = +-7, ceiling at 9.
    EXPECT_NEAR(hall.bounds.min.x, -7.0f, 1e-4f);
    EXPECT_NEAR(hall.bounds.max.x, 7.0f, 1e-4f);
    EXPECT_NEAR(hall.bounds.min.y, 0.0f, 1e-4f);
    EXPECT_NEAR(hall.bounds.max.y, 9.0f, 1e-4f);
    EXPECT_NEAR(hall.bounds.min.z, -42.0f, 1e-4f);
    EXPECT_NEAR(hall.bounds.max.z, 6.0f, 1e-4f);

    // Column shafts: 24 segments, two triangles each, per column.
    const MeshData& structure = hall.meshes[0].second;
    bool shafts = false;
    for (const MaterialSet& set : structure.sets)
        if (structure.materials[set.material].name == "hall_marble") {
            shafts = true;
            EXPECT_EQ(set.triangle_count(), 20u * 24u * 2u);
        }
    EXPECT_TRUE(shafts);

    EXPECT_EQ(hall.lights.size(), 6u * 9u);  // six per bay
    for (const HallPointLight& l : hall.lights) {
        EXPECT_TRUE(inside(hall.bounds, l.position));
        EXPECT_GT(l.radius, 0.0f);
    }
    EXPECT_TRUE(inside(hall.bounds, hall.eye));
    EXPECT_LT(hall.target.z, hall.eye.z - 20.0f) << "the camera looks down the nave";
    EXPECT_LT(hall.near_plane, hall.far_plane);
    EXPECT_GT(hall.far_plane, glm::length(hall.bounds.size())) << "the far plane reaches the far corner";
}

TEST(HallScene, LengthFollowsTheColumnCountAndBadCountsAreRefused) {
    const HallScene short_hall = make_hall_scene({.columns_per_row = 3});
    EXPECT_EQ(short_hall.columns, 6);
    EXPECT_EQ(short_hall.lights.size(), 12u);
    EXPECT_NEAR(short_hall.bounds.min.z, -14.0f, 1e-4f);
    EXPECT_THROW(make_hall_scene({.columns_per_row = 1}), Error);
}

// Without shared assets every texture is procedural and every name it uses comes with its image.
TEST(HallScene, WithoutAssetsEveryTextureIsABuiltinImageItReturns) {
    const HallScene hall = make_hall_scene({.assets_dir = "/nonexistent/lucerna-assets"});
    std::set<std::string> images;
    for (const auto& [name, image] : hall.images) {
        EXPECT_TRUE(images.insert(name).second) << name << " twice";
        EXPECT_FALSE(image.empty()) << name;
        EXPECT_EQ(image.pixels.size(), std::size_t(image.width) * image.height * image.channels) << name;
    }
    std::size_t maps = 0;
    for (const auto& [name, mesh] : hall.meshes)
        for (const Material& m : mesh.materials)
            for (const TextureMap* t : maps_of(m)) {
                ++maps;
                EXPECT_EQ(t->path.rfind("builtin:hall_", 0), 0u) << m.name << ": " << t->path;
                EXPECT_TRUE(images.count(t->path)) << m.name << ": " << t->path;
            }
    EXPECT_GE(maps, 10u);
}

// With the shared files present (here empty stand-ins in a temporary folder: only their existence is checked),
// floor, walls, crates and toy boxes use them by absolute path; a pair with a missing file falls back whole.
TEST(HallScene, UsesSharedTexturesWhenTheyExist) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lucerna_hall_scene_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "sponza_tga");
    std::filesystem::create_directories(dir / "textures");
    for (const char* f : {"sponza_tga/sponza_floor_a_diff.tga", "sponza_tga/sponza_floor_a_ddn.tga",
                          "textures/bricks_diffuse.tga", "textures/bricks_normal.tga", "textures/container2.png",
                          "textures/container2_specular.png", "textures/toy_box_diffuse.png",
                          "textures/brickwall.jpg"})  // brickwall_normal.jpg missing: the end wall falls back
        std::ofstream(dir / f) << "x";
    const HallScene hall = make_hall_scene({.assets_dir = dir});
    std::map<std::string, const Material*> by_name;
    for (const auto& [name, mesh] : hall.meshes)
        for (const Material& m : mesh.materials) by_name[m.name] = &m;
    auto path = [&](const char* material) { return by_name.at(material)->diffuse_map->path; };
    const std::string root = std::filesystem::absolute(dir).lexically_normal().string();
    EXPECT_EQ(path("hall_floor"), root + "/sponza_tga/sponza_floor_a_diff.tga");
    EXPECT_EQ(by_name.at("hall_floor")->normal_map->path, root + "/sponza_tga/sponza_floor_a_ddn.tga");
    EXPECT_EQ(path("hall_side_wall"), root + "/textures/bricks_diffuse.tga");
    EXPECT_EQ(path("hall_crate"), root + "/textures/container2.png");
    EXPECT_EQ(by_name.at("hall_crate")->specular_map->path, root + "/textures/container2_specular.png");
    EXPECT_EQ(path("hall_end_wall").rfind("builtin:", 0), 0u);
    EXPECT_EQ(path("hall_toy_box").rfind("builtin:", 0), 0u);  // toy_box_normal.png missing too
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lucerna
