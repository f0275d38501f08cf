// `lucerna info` on generated files: JSON content, table output, errors.
#include "app/info_command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/image.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::filesystem::path make_model() {
    const auto dir = test::temp_dir("info_model");
    Image normal(4, 4, 4);
    for (std::size_t i = 0; i < normal.pixels.size(); i += 4) {
        normal.pixels[i] = 128;
        normal.pixels[i + 1] = 128;
        normal.pixels[i + 2] = 255;
        normal.pixels[i + 3] = 255;
    }
    write_png((dir / "n.png").string(), normal);
    test::write_file(dir / "m.mtl",
                     "newmtl Red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 20\nillum 2\n"
                     "map_Kd -s 2 2 missing.png\nmap_Bump n.png -bm 0.5\n"
                     "newmtl Blue\nKd 0 0 1\n");
    test::write_file(dir / "m.obj",
                     "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                     "usemtl Red\nf 1/1 2/2 3/3 4/4\nusemtl Blue\nf 1/1 3/3 2/2\n");
    return dir / "m.obj";
}

TEST(InfoCommand, JsonDescribesMaterialsSetsAndWarnings) {
    const auto obj = make_model();
    std::ostringstream out, err;
    ASSERT_EQ(run_info(obj.string(), true, out, err), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j["triangles"], 3);
    EXPECT_EQ(j["vertices"], 7);  // no `s`: flat, so the quad (+z) and the reversed triangle (-z) share no vertex
    EXPECT_EQ(j["has_uvs"], true);
    EXPECT_EQ(j["has_normals"], false);
    EXPECT_EQ(j["bounds"]["max"], nlohmann::json::array({1.0, 1.0, 0.0}));

    ASSERT_EQ(j["materials"].size(), 2u);
    const auto& red = j["materials"][0];
    EXPECT_EQ(red["name"], "Red");
    EXPECT_EQ(red["diffuse"], nlohmann::json::array({1.0, 0.0, 0.0}));
    EXPECT_EQ(red["shininess"], 20.0);
    EXPECT_EQ(red["illum"], 2);
    EXPECT_EQ(red["maps"]["map_Kd"]["scale"], nlohmann::json::array({2.0, 2.0}));
    EXPECT_EQ(red["maps"]["map_Kd"]["loaded"], false);
    EXPECT_EQ(red["maps"]["map_Bump"]["loaded"], true);
    EXPECT_EQ(red["maps"]["map_Bump"]["bump_multiplier"], 0.5);
    EXPECT_EQ(red["maps"]["map_Bump"]["kind"], "normal map");
    EXPECT_EQ(red["maps"]["map_Bump"]["path"], (obj.parent_path() / "n.png").string());

    ASSERT_EQ(j["material_sets"].size(), 2u);
    EXPECT_EQ(j["material_sets"][0]["material_name"], "Red");
    EXPECT_EQ(j["material_sets"][0]["triangle_count"], 2);
    EXPECT_EQ(j["material_sets"][1]["first_triangle"], 2);
    EXPECT_EQ(j["material_sets"][1]["upper_limit"], 3);

    bool missing_warned = false;
    for (const auto& w : j["warnings"])
        if (w["message"].get<std::string>().find("missing.png") != std::string::npos) {
            missing_warned = true;
            EXPECT_EQ(w["line"], 6);  // the MTL statement that names it
        }
    EXPECT_TRUE(missing_warned) << out.str();
}

TEST(InfoCommand, TableListsTheSameThings) {
    const auto obj = make_model();
    std::ostringstream out, err;
    ASSERT_EQ(run_info(obj.string(), false, out, err), 0) << err.str();
    const std::string text = out.str();
    for (const char* needle : {"triangles 3", "Materials (2)", "Red", "Blue", "map_Bump n.png -bm 0.5", "normal map",
                               "NOT LOADED", "Material sets (2)", "Warnings ("})
        EXPECT_NE(text.find(needle), std::string::npos) << needle << "\n" << text;
    EXPECT_TRUE(err.str().empty());
}

TEST(InfoCommand, ErrorsGoToErrWithExitCodeOne) {
    const auto dir = test::temp_dir("info_bad");
    test::write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    std::ostringstream out, err;
    EXPECT_EQ(run_info((dir / "bad.obj").string(), true, out, err), 1);
    EXPECT_NE(err.str().find("bad.obj:4:"), std::string::npos) << err.str();
    EXPECT_TRUE(out.str().empty());

    std::ostringstream out2, err2;
    EXPECT_EQ(run_info((dir / "none.obj").string(), false, out2, err2), 1);
    EXPECT_NE(err2.str().find("none.obj"), std::string::npos);
}

TEST(InfoCommand, SaysWhichMtlColourSpaceWasUsedAndHonoursStrict) {
    const auto dir = test::temp_dir("info_colours");
    test::write_file(dir / "m.mtl", "newmtl A\nKd 0.5 0.5 0.5\n");
    test::write_file(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nfoo\nusemtl A\nf 1 2 3\n");
    ObjLoadOptions srgb;
    srgb.mtl_colors = MtlColors::Srgb;
    std::ostringstream out, err;
    ASSERT_EQ(run_info((dir / "m.obj").string(), true, out, err, srgb), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j["mtl_colors"], "srgb");
    ASSERT_GE(j["warnings"].size(), 1u);
    EXPECT_EQ(j["warnings"][0]["severity"], "warning");
    EXPECT_NEAR(j["materials"][0]["diffuse"][0].get<float>(), 0.214f, 1e-3f);
    std::ostringstream table, err2;
    ASSERT_EQ(run_info((dir / "m.obj").string(), false, table, err2), 0);
    EXPECT_NE(table.str().find("read as linear"), std::string::npos) << table.str();

    ObjLoadOptions strict;
    strict.strict = true;
    std::ostringstream out3, err3;
    EXPECT_EQ(run_info((dir / "m.obj").string(), false, out3, err3, strict), 1);
    EXPECT_NE(err3.str().find("m.obj:5: unknown statement 'foo'"), std::string::npos) << err3.str();
}

TEST(InfoCommand, BinaryNamesStillGiveValidJson) {
    const auto dir = test::temp_dir("info_binary");
    test::write_file(dir / "m.mtl", "newmtl caf\xe9\xff\nKd 1 1 1\n");
    test::write_file(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl caf\xe9\xff\nf 1 2 3\n");
    std::ostringstream out, err;
    ASSERT_EQ(run_info((dir / "m.obj").string(), true, out, err), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str(), nullptr, /*allow_exceptions=*/false);
    EXPECT_FALSE(j.is_discarded());
}

}  // namespace
}  // namespace lucerna
