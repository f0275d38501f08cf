// `lucerna info` on glTF files our writer makes: JSON content (primitives -> sets, materials, textures, extensions,
// warnings), the table, and errors with their JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/info_command.hpp"
#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const auto path = test::temp_dir("gltf_info") / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

TEST(GltfInfo, JsonListsPrimitivesSetsMaterialsAndWarnings) {
    test::GltfWriter w = test::two_primitive_quad(true);
    w.doc()["extensionsUsed"].push_back("KHR_materials_sheen");
    const auto path = write("quad.glb", w.glb());
    std::ostringstream out, err;
    ASSERT_EQ(run_info(path.string(), true, out, err), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j["totals"]["primitives"], 2);
    EXPECT_EQ(j["totals"]["triangles"], 2);
    const auto& prims = j["meshes"][0]["primitives"];
    ASSERT_EQ(prims.size(), 2u);
    EXPECT_EQ(prims[1]["set"], 1);
    EXPECT_EQ(prims[1]["first_index"], 3);
    EXPECT_EQ(prims[1]["material_name"], "glowing");
    EXPECT_EQ(prims[0]["tangents"], "mikktspace");
    const auto& m0 = j["materials"][0];
    EXPECT_EQ(m0["metallic"], 0.25);
    EXPECT_EQ(m0["textures"]["base_color"]["scale"], nlohmann::json({2.0, 3.0}));
    EXPECT_EQ(m0["textures"]["base_color"]["sampler"]["wrap_s"], "clamp");
    EXPECT_EQ(m0["textures"]["base_color"]["loaded"], true);
    EXPECT_EQ(m0["textures"]["normal"]["image"], 1);
    EXPECT_EQ(j["materials"][1]["alpha_mode"], "MASK");
    EXPECT_EQ(j["materials"][1]["emissive_strength"], 4.0);
    EXPECT_EQ(j["images"][0]["width"], 4);
    ASSERT_EQ(j["warnings"].size(), 1u);
    EXPECT_NE(j["warnings"][0]["message"].get<std::string>().find("KHR_materials_sheen"), std::string::npos);
}

TEST(GltfInfo, TableAndErrors) {
    const auto path = write("tree.gltf", test::node_hierarchy().gltf_embedded());
    std::ostringstream out, err;
    ASSERT_EQ(run_info(path.string(), false, out, err), 0) << err.str();
    EXPECT_NE(out.str().find("[0] parent  children [1]"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("mesh instances 2"), std::string::npos) << out.str();

    test::GltfWriter bad = test::two_primitive_quad();
    bad.doc()["meshes"][0]["primitives"][1]["indices"] = bad.add_indices({0, 1, 7});
    const auto bad_path = write("bad.gltf", bad.gltf_embedded());
    std::ostringstream out2, err2;
    EXPECT_EQ(run_info(bad_path.string(), true, out2, err2), 1);
    EXPECT_NE(err2.str().find("bad.gltf: /meshes/0/primitives/1/indices: index 7 past vertex count 3"),
              std::string::npos)
        << err2.str();
}

// The table shows bounds (per mesh and of all instances), an unnamed image once ("image 0", not "image 0 image 0")
// and which filter is which.
TEST(GltfInfo, TableShowsBoundsImagesOnceAndLabelledFilters) {
    const auto path = write("quad.gltf", test::two_primitive_quad().gltf_embedded());
    std::ostringstream out, err;
    ASSERT_EQ(run_info(path.string(), false, out, err), 0) << err.str();
    const std::string table = out.str();
    for (const char* text : {"bounds (world, all instances) min 0 0 0  max 1 1 0  size 1 1 0\n",
                             ", bounds min 0 0 0  max 1 1 0\n", "base_color: image 0  uv0",
                             "wrap s clamp t mirror  filter min nearest mag nearest mip none", "normal: image 1  uv0"})
        EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
    EXPECT_EQ(table.find("image 0 image 0"), std::string::npos) << table;

    std::ostringstream json_out, json_err;
    ASSERT_EQ(run_info(path.string(), true, json_out, json_err), 0) << json_err.str();
    const nlohmann::json j = nlohmann::json::parse(json_out.str());
    EXPECT_EQ(j["bounds"]["max"], nlohmann::json({1.0, 1.0, 0.0})) << j["bounds"];
}

}  // namespace
}  // namespace lucerna
