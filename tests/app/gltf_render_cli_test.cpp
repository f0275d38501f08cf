// glTF files our own writer makes (tests/support/gltf_writer), rendered end to end by `lucerna render`: embedded
// data URIs, .gltf + .bin, .glb, a node hierarchy, and a scene file placing a glTF model; forward and deferred.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <fstream>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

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

// Pixel bounds (x0, y0, x1, y1; rows from the top, inclusive) of world points under a lookAt/perspective camera.
glm::ivec4 projected_bounds(const std::vector<glm::vec3>& points, const glm::mat4& view_proj, int size) {
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : points) {
        const glm::vec4 c = view_proj * glm::vec4(p, 1.0f);
        const glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * float(size), (0.5f - c.y / c.w * 0.5f) * float(size));
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    return {int(std::floor(lo.x)), int(std::floor(lo.y)), int(std::ceil(hi.x)) - 1, int(std::ceil(hi.y)) - 1};
}

// The node hierarchy lands where its transforms put it: the child's triangle under the parent's TRS (translation
// (1,0,0), 90 degrees about +Z, scale 2) and the child's own matrix (translation (0,1,0)), worked out by hand here,
// and the lone node's matrix (translation (5,6,7)). The lit pixels of each triangle span its projected bounds
// (within a pixel), and nothing is lit elsewhere.
TEST(GltfRenderCli, NodeHierarchyLandsWhereItsTransformsPutIt) {
    const auto dir = temp_dir("cli_gltf_nodes");
    write_file(dir / "nodes.gltf", node_hierarchy().gltf_embedded());
    constexpr int kSize = 128;
    const glm::vec3 eye(1.5f, 3.5f, 18.0f), target(1.5f, 3.5f, 0.0f);
    const glm::mat4 view_proj =
        glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f) * glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    // (0,0,0),(1,0,0),(0,1,0) moved by (0,1,0), scaled by 2, turned 90 degrees about Z ((x,y) -> (-y,x)), moved by
    // (1,0,0).
    const glm::ivec4 child = projected_bounds({{-1, 0, 0}, {-1, 2, 0}, {-3, 0, 0}}, view_proj, kSize);
    const glm::ivec4 lone = projected_bounds({{5, 6, 7}, {6, 6, 7}, {5, 7, 7}}, view_proj, kSize);
    for (const char* mode : {"forward", "deferred"}) {
        SCOPED_TRACE(mode);
        const auto out = dir / (std::string("nodes_") + mode + ".png");
        const CommandResult r =
            run_command(lucerna_exe() + " render '" + (dir / "nodes.gltf").string() + "' -o '" + out.string() +
                        "' -q --size 128x128 --mode " + mode + " --camera 1.5,3.5,18:1.5,3.5,0");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        int w = 0, h = 0, c = 0;
        unsigned char* data = stbi_load(out.string().c_str(), &w, &h, &c, 3);
        ASSERT_TRUE(data && w == kSize && h == kSize);
        auto inside = [](glm::ivec2 p, glm::ivec4 b, int margin) {
            return p.x >= b.x - margin && p.y >= b.y - margin && p.x <= b.z + margin && p.y <= b.w + margin;
        };
        glm::ivec4 seen[2] = {glm::ivec4(kSize, kSize, -1, -1), glm::ivec4(kSize, kSize, -1, -1)};
        int stray = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const unsigned char* px = data + (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
                if (px[0] + px[1] + px[2] <= 6) continue;
                const glm::ivec2 p(x, y);
                const int which = inside(p, child, 1) ? 0 : inside(p, lone, 1) ? 1 : -1;
                if (which < 0) {
                    ++stray;
                    continue;
                }
                seen[which] = glm::ivec4(glm::min(glm::ivec2(seen[which]), p),
                                         glm::max(glm::ivec2(seen[which].z, seen[which].w), p));
            }
        stbi_image_free(data);
        EXPECT_EQ(stray, 0) << "lit pixels outside both triangles' projected bounds";
        for (int i = 0; i < 2; ++i) {
            const glm::ivec4 want = i == 0 ? child : lone;
            SCOPED_TRACE(i == 0 ? "child of the parent" : "lone node");
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(seen[i][k], want[k], 1) << "bound " << k;
        }
    }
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
