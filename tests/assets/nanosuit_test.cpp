// Nanosuit (PNG and RLE-TGA texture variants): material sets, materials, textures, bump classification, info.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/info_command.hpp"
#include "assets/image_io.hpp"
#include "assets/obj_loader.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::filesystem::path nanosuit(const char* folder = "nanosuit") {
    return test::assets_or_empty() / folder / "nanosuit.obj";
}

// The file's usemtl order is Glass, Leg, Hand, Glass (again), Arm, Helmet, Body; one set per material.
const std::vector<std::pair<std::string, std::uint32_t>> kSets = {{"Glass", 78}, {"Leg", 5074},    {"Hand", 6450},
                                                                  {"Arm", 2268}, {"Helmet", 2416}, {"Body", 2772}};

TEST(Nanosuit, SixMaterialSetsWithExactCounts) {
    LUCERNA_REQUIRE_ASSETS();
    const MeshData mesh = load_obj(nanosuit());
    EXPECT_EQ(mesh.triangle_count(), 19058u);
    ASSERT_EQ(mesh.sets.size(), 6u);
    std::uint32_t first = 0;
    for (std::size_t i = 0; i < kSets.size(); ++i) {
        EXPECT_EQ(mesh.materials[mesh.sets[i].material].name, kSets[i].first);
        EXPECT_EQ(mesh.sets[i].triangle_count(), kSets[i].second) << kSets[i].first;
        EXPECT_EQ(mesh.sets[i].first_index, first * 3);
        first += kSets[i].second;
        EXPECT_EQ(mesh.sets[i].upper_limit(), first);
    }
    EXPECT_TRUE(mesh.has_uvs);
    EXPECT_TRUE(mesh.has_normals);
    EXPECT_TRUE(mesh.has_tangents);
    EXPECT_TRUE(mesh.diagnostics.empty()) << mesh.diagnostics.items()[0].text();
    EXPECT_GT(mesh.bounds.size().y, 15.0f);
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
}

TEST(Nanosuit, MaterialsAndTheirMaps) {
    LUCERNA_REQUIRE_ASSETS();
    const MeshData mesh = load_obj(nanosuit());
    ASSERT_EQ(mesh.materials.size(), 6u);  // Arm Body Glass Hand Helmet Leg, as in the MTL; no default needed
    for (const Material& m : mesh.materials) {
        SCOPED_TRACE(m.name);
        EXPECT_FLOAT_EQ(m.shininess, 96.078431f);
        EXPECT_EQ(m.diffuse, glm::vec3(0.64f));
        EXPECT_EQ(m.specular, glm::vec3(0.5f));
        EXPECT_EQ(m.illum, 2);
        ASSERT_TRUE(m.diffuse_map && m.normal_map && m.ambient_map);
        EXPECT_EQ(m.specular_map.has_value(), m.name != "Glass");
        EXPECT_NE(m.ambient_map->name.find("refl"), std::string::npos);  // Nanosuit keeps reflection maps in map_Ka
        EXPECT_NE(m.normal_map->name.find("ddn"), std::string::npos);
    }
}

void expect_textures_load_and_bump_maps_are_normal_maps(const char* folder, int size) {
    const MeshData mesh = load_obj(nanosuit(folder));
    for (const Material& m : mesh.materials) {
        for (const auto* map : {&m.diffuse_map, &m.normal_map, &m.specular_map, &m.ambient_map}) {
            if (!*map) continue;
            SCOPED_TRACE((*map)->path);
            Diagnostics d;
            const auto image = load_image((*map)->path, d);
            ASSERT_TRUE(image) << (d.empty() ? "" : d.items()[0].text());
            EXPECT_TRUE(d.empty());
            EXPECT_EQ(image->channels, 4);
            if (m.name != "Glass") {
                EXPECT_EQ(image->width, size);
            }
            if (map == &m.normal_map) {
                EXPECT_EQ(classify_bump_image(*image), BumpKind::NormalMap);
            }
            if (std::filesystem::path((*map)->path).extension() == ".tga") {
                std::ifstream in((*map)->path, std::ios::binary);
                char head[3] = {};
                in.read(head, 3);
                EXPECT_EQ(head[2], 10);  // RLE true-colour
            }
        }
    }
}

TEST(Nanosuit, PngTexturesLoadAndDdnMapsAreNormalMaps) {
    LUCERNA_REQUIRE_ASSETS();
    expect_textures_load_and_bump_maps_are_normal_maps("nanosuit", 1024);
}

TEST(Nanosuit, RleTgaTexturesLoadAndDdnMapsAreNormalMaps) {
    LUCERNA_REQUIRE_ASSETS();
    expect_textures_load_and_bump_maps_are_normal_maps("nanosuit_tga", 512);
}

TEST(Nanosuit, TgaAndPngVariantsAgreeInOrientation) {
    LUCERNA_REQUIRE_ASSETS();
    // The TGA is the PNG scaled to half size: a 2x2 PNG block and the TGA pixel must be close everywhere we look.
    Diagnostics d;
    const auto png = load_image((test::assets_or_empty() / "nanosuit/arm_showroom_ddn.png").string(), d);
    const auto tga = load_image((test::assets_or_empty() / "nanosuit_tga/arm_showroom_ddn.tga").string(), d);
    ASSERT_TRUE(png && tga);
    double error = 0, flipped_error = 0;
    int n = 0;
    for (int y = 8; y < 512; y += 37)
        for (int x = 8; x < 512; x += 41)
            for (int c = 0; c < 3; ++c) {
                const double block = (png->at(2 * x, 2 * y)[c] + png->at(2 * x + 1, 2 * y)[c] +
                                      png->at(2 * x, 2 * y + 1)[c] + png->at(2 * x + 1, 2 * y + 1)[c]) /
                                     4.0;
                error += std::abs(block - tga->at(x, y)[c]);
                flipped_error += std::abs(block - tga->at(x, 511 - y)[c]);
                ++n;
            }
    EXPECT_LT(error / n, 8.0);
    EXPECT_GT(flipped_error / n, error / n * 2);
}

TEST(Nanosuit, InfoJsonHasSixSets) {
    LUCERNA_REQUIRE_ASSETS();
    std::ostringstream out, err;
    ASSERT_EQ(run_info(nanosuit().string(), true, out, err), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j["triangles"], 19058);
    ASSERT_EQ(j["material_sets"].size(), 6u);
    for (std::size_t i = 0; i < kSets.size(); ++i) {
        EXPECT_EQ(j["material_sets"][i]["material_name"], kSets[i].first);
        EXPECT_EQ(j["material_sets"][i]["triangle_count"], kSets[i].second);
    }
    ASSERT_EQ(j["materials"].size(), 6u);
    for (const auto& m : j["materials"]) {
        EXPECT_EQ(m["maps"]["map_Bump"]["kind"], "normal map") << m["name"];
        EXPECT_EQ(m["maps"]["map_Kd"]["loaded"], true) << m["name"];
        EXPECT_EQ(m["bump_kind"], "normal map");
    }
    EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
}

}  // namespace
}  // namespace lucerna
