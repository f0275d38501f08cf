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

// `lucerna render` of a 64 x 64 picture (no tone map, 4 seeded lights, camera on +z) in `mode`, read back as RGB
// bytes (top row first); empty on failure, with the failure recorded. No "not supported" message may appear.
std::vector<unsigned char> render_rgb64(const std::filesystem::path& scene, const std::string& mode) {
    const auto out = scene.parent_path() / (scene.stem().string() + "_" + mode + ".png");
    const CommandResult r =
        run_command(lucerna_exe() + " render '" + scene.string() + "' -o '" + out.string() +
                    "' -q --size 64x64 --tonemap none --lights 4 --camera 0,0,3:0,0,0 --mode " + mode);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("not supported"), std::string::npos) << r.output;
    int w = 0, h = 0, c = 0;
    unsigned char* data = stbi_load(out.string().c_str(), &w, &h, &c, 3);
    std::vector<unsigned char> rgb;
    if (data && w == 64 && h == 64) rgb.assign(data, data + 64 * 64 * 3);
    if (data) stbi_image_free(data);
    EXPECT_EQ(rgb.size(), std::size_t(64 * 64 * 3)) << out;
    return rgb;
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
                        "' -q --size 128x128 --mode " + mode + " --camera 1.5,3.5,18:1.5,3.5,0 --background 0,0,0");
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

// KHR_materials_unlit: a triangle with normals and a lit neighbour; under lights the unlit one shows its base colour
// exactly (no tone map), the lit one does not, in every mode (unlit surfaces are drawn forward, also in the deferred
// and culled modes). The extension may be required.
TEST(GltfRenderCli, UnlitMaterialsShowTheirBaseColourInEveryMode) {
    const auto dir = temp_dir("cli_gltf_unlit");
    GltfWriter w;
    w.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 1.0, 1.0}}}},
                        {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}});
    w.add("materials",
          {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 1.0, 1.0}}, {"metallicFactor", 0.0}}}});
    // Two quads side by side facing +z (two triangles each), with normals.
    const int left = w.add_floats(
        {-1, -0.5f, 0, -0.1f, -0.5f, 0, -0.1f, 0.5f, 0, -1, -0.5f, 0, -0.1f, 0.5f, 0, -1, 0.5f, 0}, "VEC3", true);
    const int right = w.add_floats({0.1f, -0.5f, 0, 1, -0.5f, 0, 1, 0.5f, 0, 0.1f, -0.5f, 0, 1, 0.5f, 0, 0.1f, 0.5f, 0},
                                   "VEC3", true);
    std::vector<float> up;
    for (int i = 0; i < 6; ++i) up.insert(up.end(), {0.0f, 0.0f, 1.0f});
    const int normals = w.add_floats(up, "VEC3");
    w.add("meshes", {{"primitives",
                      {{{"attributes", {{"POSITION", left}, {"NORMAL", normals}}}, {"material", 0}},
                       {{"attributes", {{"POSITION", right}, {"NORMAL", normals}}}, {"material", 1}}}}});
    w.add("nodes", {{"mesh", 0}});
    w.add("scenes", {{"nodes", {0}}});
    w.doc()["extensionsUsed"] = {"KHR_materials_unlit"};
    w.doc()["extensionsRequired"] = {"KHR_materials_unlit"};
    write_file(dir / "unlit.gltf", w.gltf_embedded());
    // The base colour (linear 0.2, 0.6, 1.0) in sRGB bytes.
    const int want[3] = {124, 203, 255};
    for (const char* mode : {"forward", "deferred", "tiled-deferred", "clustered-forward"}) {
        SCOPED_TRACE(mode);
        const std::vector<unsigned char> rgb = render_rgb64(dir / "unlit.gltf", mode);
        ASSERT_FALSE(rgb.empty());
        const unsigned char* l = rgb.data() + (32 * 64 + 16) * 3;   // middle of the left (unlit) quad
        const unsigned char* rt = rgb.data() + (32 * 64 + 48) * 3;  // middle of the right (lit) quad
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(l[k], want[k], 1) << "channel " << k;
        EXPECT_GT(std::abs(rt[0] - want[0]) + std::abs(rt[1] - want[1]) + std::abs(rt[2] - want[2]), 6)
            << "the lit quad is shaded, not its base colour";
    }
}

// glTF points and lines (modes 0-3) are drawn, unlit without normals (their base colour exactly, with no tone
// map), forward in every mode: a red line strip across the middle row, a green line loop around a square and blue
// points; every mode gives the same picture.
TEST(GltfRenderCli, PointsAndLinesAreDrawnUnlitInEveryMode) {
    const auto dir = temp_dir("cli_gltf_lines");
    GltfWriter w;
    for (const auto& colour : {std::vector<double>{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}})
        w.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", colour}}}});
    const int strip = w.add_floats({-1, 0, 0, 0, 0, 0, 1, 0, 0}, "VEC3", true);
    const int square = w.add_floats({-0.5f, 0.5f, 0, 0.5f, 0.5f, 0, 0.5f, 0.9f, 0, -0.5f, 0.9f, 0}, "VEC3", true);
    const int points = w.add_floats({-0.6f, -0.5f, 0, 0, -0.5f, 0, 0.6f, -0.5f, 0}, "VEC3", true);
    w.add("meshes", {{"primitives",
                      {{{"attributes", {{"POSITION", strip}}}, {"mode", 3}, {"material", 0}},
                       {{"attributes", {{"POSITION", square}}}, {"mode", 2}, {"material", 1}},
                       {{"attributes", {{"POSITION", points}}}, {"mode", 0}, {"material", 2}}}}});
    w.add("nodes", {{"mesh", 0}});
    w.add("scenes", {{"nodes", {0}}});
    write_file(dir / "lines.gltf", w.gltf_embedded());
    std::vector<std::vector<unsigned char>> images;
    for (const char* mode : {"forward", "deferred", "tiled-deferred", "clustered-forward"}) {
        SCOPED_TRACE(mode);
        images.push_back(render_rgb64(dir / "lines.gltf", mode));
        ASSERT_FALSE(images.back().empty());
    }
    auto count = [&](const std::vector<unsigned char>& img, int r, int g, int b) {
        int n = 0;
        for (std::size_t i = 0; i < img.size(); i += 3) n += img[i] == r && img[i + 1] == g && img[i + 2] == b;
        return n;
    };
    // Pure colours only where the primitives are: the strip spans the middle row, the loop a square's outline.
    const auto& f = images[0];
    EXPECT_GE(count(f, 255, 0, 0), 40) << "the red strip (about 2 / 2.49 of 64 pixels wide)";
    EXPECT_GE(count(f, 0, 255, 0), 40) << "the green loop";
    EXPECT_GE(count(f, 0, 0, 255), 3) << "three blue points";
    int red_rows = 0;
    for (int y = 0; y < 64; ++y) {
        int n = 0;
        for (int x = 0; x < 64; ++x)
            n += f[std::size_t(y * 64 + x) * 3] == 255 && f[std::size_t(y * 64 + x) * 3 + 1] == 0;
        red_rows += n > 0;
    }
    EXPECT_LE(red_rows, 2) << "the strip is one line, not a band";
    for (std::size_t i = 1; i < images.size(); ++i)
        EXPECT_EQ(images[i], images[0]) << "mode " << i << " differs from forward";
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
