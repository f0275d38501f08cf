// glTF files our own writer makes (tests/support/gltf_writer), rendered end to end by `lucerna render`: embedded
// data URIs, .gltf + .bin, .glb, a node hierarchy, and a scene file placing a glTF model; forward and deferred.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <fstream>

#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

// Pixels whose RGB is not the clear colour (black); -1 when the PNG cannot be read.
int lit_pixels(const std::filesystem::path& png, int* width = nullptr) {
    int w = 0, h = 0, c = 0;
    unsigned char* data = stbi_load(png.string().c_str(), &w, &h, &c, 3);
    if (!data) return -1;
    int lit = 0;
    for (int i = 0; i < w * h; ++i) lit += data[i * 3] + data[i * 3 + 1] + data[i * 3 + 2] > 6 ? 1 : 0;
    stbi_image_free(data);
    if (width) *width = w;
    return lit;
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

void expect_renders(const std::filesystem::path& scene, const std::string& extra, int min_lit) {
    for (const char* mode : {"forward", "deferred"}) {
        const auto out = scene.parent_path() / (scene.stem().string() + "_" + mode + ".png");
        const CommandResult r = run_command(lucerna_exe() + " render '" + scene.string() + "' -o '" + out.string() +
                                            "' -q --size 64x64 --debug-gl --mode " + mode + " " + extra);
        ASSERT_EQ(r.exit_code, 0) << scene << " " << mode << ": " << r.output;
        int width = 0;
        const int lit = lit_pixels(out, &width);
        EXPECT_EQ(width, 64);
        EXPECT_GE(lit, min_lit) << scene << " " << mode << ": the picture is (nearly) blank";
    }
}

TEST(GltfRenderCli, EmbeddedGltfGlbAndBinRender) {
    const auto dir = temp_dir("cli_gltf");
    write_file(dir / "quad.gltf", two_primitive_quad().gltf_embedded());
    write_bytes(dir / "quad_glb.glb", two_primitive_quad(true).glb());
    const auto bin = two_primitive_quad().write_gltf_bin(dir, "quad_bin");
    for (const auto& file : {dir / "quad.gltf", dir / "quad_glb.glb", bin})
        expect_renders(file, "--camera 0.5,0.5,2:0.5,0.5,0", 64 * 64 / 8);
}

TEST(GltfRenderCli, NodeHierarchyRenders) {
    const auto dir = temp_dir("cli_gltf_nodes");
    write_file(dir / "nodes.gltf", node_hierarchy().gltf_embedded());
    expect_renders(dir / "nodes.gltf", "", 20);
}

TEST(GltfRenderCli, SceneFilePlacesGltfModel) {
    const auto dir = temp_dir("cli_gltf_scene");
    write_bytes(dir / "quad.glb", two_primitive_quad(true).glb());
    write_file(dir / "scene.json", R"({"objects": [
        {"gltf": "quad.glb", "translation": [-1, 0, 0]},
        {"gltf": "quad.glb", "translation": [0.2, 0, 0], "render_mode": "deferred"},
        {"mesh": "cube", "translation": [0, -1, -1], "scale": 0.5}],
      "camera": {"eye": [0, 0.3, 3], "target": [0, 0.3, 0]}})");
    expect_renders(dir / "scene.json", "", 64 * 64 / 8);
    write_file(dir / "bad.json", R"({"objects": [{"gltf": "quad.glb", "materials": {}}]})");
    const CommandResult r = run_command(lucerna_exe() + " render '" + (dir / "bad.json").string() + "' -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("objects[0].materials"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lucerna::test
