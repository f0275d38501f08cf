// Issue 10: what the single-pass OBJ parser reads that the old loader refused, each with its warning, and strict mode
// refusing the same files with the same messages; encodings and layouts; parallel parsing equal to serial.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

using test::temp_dir;
using test::write_file;

const std::string kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

MeshData load(const std::string& text, const std::filesystem::path& base = {}, ObjLoadOptions options = {}) {
    return load_obj_from_string(text, "t.obj", base.empty() ? std::filesystem::temp_directory_path() : base, options);
}

std::string strict_error(const std::string& text, const std::filesystem::path& base = {}) {
    ObjLoadOptions strict;
    strict.strict = true;
    try {
        load(text, base, strict);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "strict load did not fail";
    return "";
}

// The first warning, as "file:line: message" (what strict mode throws).
std::string first_warning(const MeshData& mesh) {
    const Diagnostic* w = mesh.diagnostics.first_warning();
    return w ? Error::format(w->file, w->line, w->message) : "";
}

std::string utf16(const std::string& ascii, bool big_endian) {
    std::string out = big_endian ? std::string("\xFE\xFF", 2) : std::string("\xFF\xFE", 2);
    for (char c : ascii) {
        if (big_endian) out += '\0';
        out += c;
        if (!big_endian) out += '\0';
    }
    return out;
}

TEST(ObjForgiving, Utf16WithBomIsDecoded) {
    for (bool be : {false, true}) {
        const MeshData mesh = load(utf16(kTri + "f 1 2 3\n", be));
        EXPECT_EQ(mesh.triangle_count(), 1u);
        EXPECT_TRUE(mesh.diagnostics.contains("UTF-16"));
        EXPECT_EQ(first_warning(mesh), "");  // an info note, not a warning
    }
    EXPECT_EQ(load("\xEF\xBB\xBF" + kTri + "f 1 2 3\n").triangle_count(), 1u);
    // UTF-16 without a BOM is not guessed at: a warning, and (here) nothing to draw.
    std::string no_bom = utf16(kTri + "f 1 2 3\n", false).substr(2);
    EXPECT_THROW(load(no_bom), Error);
    EXPECT_NE(strict_error(no_bom).find("NUL bytes"), std::string::npos);
}

TEST(ObjForgiving, LineEndingsLongLinesContinuations) {
    EXPECT_EQ(load("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3").triangle_count(), 1u);  // CR only, no final newline
    EXPECT_EQ(load("v 0 0 0\r\nv 1 0 0\nv 0 1 0\rf 1 2 3\r\n").triangle_count(), 1u);
    const std::string comment = "# " + std::string(1 << 20, 'x') + "\n";
    EXPECT_EQ(load(comment + kTri + "f 1 2 3\n").triangle_count(), 1u);
    // `\` joins lines; lines after it keep their numbers.
    const MeshData joined = load("v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nf 1 \\\r\n2 \\\n3\nfoo\n");
    EXPECT_EQ(joined.triangle_count(), 1u);
    EXPECT_EQ(joined.vertices[joined.indices[1]].position, glm::vec3(1, 0, 0));
    ASSERT_EQ(joined.diagnostics.size(), 1u);
    EXPECT_EQ(joined.diagnostics.items()[0].line, 8);
}

TEST(ObjForgiving, MtllibEscapesSeveralFilesAndAfterGeometry) {
    const auto dir = temp_dir("obj_forgiving_mtllib");
    write_file(dir / "my file.mtl", "newmtl A\nKd 1 0 0\n");
    write_file(dir / "b.mtl", "newmtl B\nKd 0 1 0\n");
    const MeshData mesh = load(kTri + "usemtl B\nf 1 2 3\nusemtl A\nf 1 3 2\nmtllib my\\ file.mtl b.mtl\n", dir);
    ASSERT_EQ(mesh.sets.size(), 2u);
    EXPECT_EQ(mesh.materials[mesh.sets[0].material].name, "B");
    EXPECT_EQ(mesh.materials[mesh.sets[1].material].name, "A");
    EXPECT_TRUE(mesh.diagnostics.empty()) << mesh.diagnostics.items()[0].text();
}

// Files from other machines name their MTL files and textures by absolute paths that do not exist here: the file of
// the same name next to the OBJ (or MTL) is used, with a warning naming both.
TEST(ObjForgiving, MissingAbsolutePathsFallBackToTheFileNextToIt) {
    const auto dir = temp_dir("obj_forgiving_moved");
    write_file(dir / "wood.png", "not read here");
    write_file(dir / "m.mtl", "newmtl A\nKd 1 0 0\nmap_Kd C:\\Users\\me\\models\\wood.png\nmap_Ks gone.png\n");
    const std::string obj = "mtllib /home/me/exports/m.mtl\n" + kTri + "usemtl A\nf 1 2 3\n";
    const MeshData mesh = load(obj, dir);
    ASSERT_EQ(mesh.sets.size(), 1u);
    const Material& a = mesh.materials[mesh.sets[0].material];
    EXPECT_EQ(a.name, "A");
    EXPECT_EQ(a.diffuse, glm::vec3(1, 0, 0));
    ASSERT_TRUE(a.diffuse_map);
    EXPECT_EQ(a.diffuse_map->path, (dir / "wood.png").string());
    ASSERT_TRUE(a.specular_map);
    EXPECT_EQ(a.specular_map->path, (dir / "gone.png").string());  // no file of that name: left for the placeholder
    EXPECT_EQ(first_warning(mesh), "t.obj:1: '/home/me/exports/m.mtl' not found; using '" + (dir / "m.mtl").string() +
                                       "' (the same name next to t.obj)");
    EXPECT_TRUE(mesh.diagnostics.contains("'C:/Users/me/models/wood.png' not found; using '" +
                                          (dir / "wood.png").string() + "' (the same name next to m.mtl)"));
    EXPECT_EQ(strict_error(obj, dir), first_warning(mesh));
}

TEST(ObjForgiving, UnnamedMaterialGetsAGeneratedName) {
    const auto dir = temp_dir("obj_forgiving_unnamed");
    write_file(dir / "m.mtl", "newmtl\nKd 0 0 1\n");
    const std::string obj = "mtllib m.mtl\n" + kTri + "usemtl\nf 1 2 3\n";
    const MeshData mesh = load(obj, dir);
    ASSERT_EQ(mesh.sets.size(), 1u);
    EXPECT_EQ(mesh.materials[mesh.sets[0].material].name, kUnnamedMaterial);
    EXPECT_EQ(mesh.materials[mesh.sets[0].material].diffuse, glm::vec3(0, 0, 1));
    EXPECT_EQ(first_warning(mesh), (dir / "m.mtl").string() +
                                       ":1: newmtl without a name: called '(unnamed)' (a "
                                       "usemtl without a name uses it)");
    EXPECT_EQ(strict_error(obj, dir), first_warning(mesh));
}

TEST(ObjForgiving, StrictRefusesWithTheWarningsMessage) {
    for (const std::string& text : {kTri + "v 1 3.1+e2 0\nf 1 2 3\n", kTri + "foo 1\nf 1 2 3\n",
                                    kTri + "vn 0 0 1\nf 1//1 2//1 3//7\n", kTri + "f 1 2 3\nf 1 2\n"}) {
        const MeshData mesh = load(text);
        ASSERT_NE(first_warning(mesh), "") << text;
        EXPECT_EQ(strict_error(text), first_warning(mesh)) << text;
    }
    // Info notes (triangulated quads) do not fail a strict load.
    ObjLoadOptions strict;
    strict.strict = true;
    EXPECT_EQ(load(kTri + "v 1 1 0\nf 1 2 4 3\n", {}, strict).triangle_count(), 2u);
}

TEST(ObjForgiving, ConcavePolygonIsEarClipped) {
    // An L shape (6 corners, reflex at (1,1)): a fan from corner 0 would cover the notch.
    const std::string l = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n";
    const MeshData mesh = load(l);
    ASSERT_EQ(mesh.triangle_count(), 4u);
    float area = 0.0f;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                        c = mesh.vertices[mesh.indices[t + 2]].position;
        const float z = glm::cross(b - a, c - a).z * 0.5f;
        EXPECT_GT(z, 0.0f);  // the polygon's winding, no flipped triangle
        area += z;
        // No triangle covers the notch's centre (1.5, 1.5).
        const glm::vec2 q(1.5f, 1.5f);
        auto side = [&](glm::vec3 p0, glm::vec3 p1) {
            return (p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x);
        };
        EXPECT_FALSE(side(a, b) > 0 && side(b, c) > 0 && side(c, a) > 0);
    }
    EXPECT_FLOAT_EQ(area, 3.0f);
    // A concave quad (dart) is split along its reflex corner.
    const MeshData dart = load("v 0 0 0\nv 2 -1 0\nv 0.5 0 0\nv 2 1 0\nf 1 2 3 4\n");
    for (std::size_t t = 0; t < dart.indices.size(); t += 3) {
        const glm::vec3 a = dart.vertices[dart.indices[t]].position, b = dart.vertices[dart.indices[t + 1]].position,
                        c = dart.vertices[dart.indices[t + 2]].position;
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
    }
}

// A file big enough for several chunks, with everything that carries state across a chunk boundary.
std::string stateful_file() {
    std::string s = "mtllib m.mtl\n";
    int v = 0;
    for (int i = 0; i < 90000; ++i) {
        s += "v " + std::to_string(i % 97) + " " + std::to_string(i % 89) + " " + std::to_string(i % 7) + "\n";
        s += "vt 0." + std::to_string(i % 10) + " 0.5\nvn 0 0 1\n";
        ++v;
        if (i % 1000 == 17) s += "usemtl m" + std::to_string(i % 3) + "\n";
        if (i % 700 == 5) s += "s " + std::to_string(i % 4) + "\n";
        if (i % 5000 == 99) s += "v 1 nan 1\n", ++v;
        if (i % 3 == 2) {
            s += "f -1/-1/-1 -2/-2/-2 -3/-3/-3\n";
            s += "f " + std::to_string(v) + " " + std::to_string(v - 1) + "/" + std::to_string(i) + " " +
                 std::to_string(v - 2) + "//1 " + std::to_string(v / 2 + 1) + "\n";
        }
        if (i % 9000 == 1) s += "bogus line \\\n continued\n";
        if (i % 20000 == 11) {
            // A zero-length normal (replaced by +Z) and a concave 300-gon (too many corners to ear-clip: a fan), in
            // both halves of the faces that two threads fill.
            s += "vn 0 0 0\nf " + std::to_string(v) + "//-1 " + std::to_string(v - 1) + "//-1 " +
                 std::to_string(v - 2) + "//-1\nf";
            for (int k = 0; k < 300; ++k) s += " " + std::to_string(v + 1 + k);  // defined next: allowed
            s += "\n";
            for (int k = 0; k < 300; ++k) {
                const double r = k % 2 ? 0.5 : 1.0, a = k * 2 * 3.14159265 / 300;
                s += "v " + std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " 0\n";
            }
            v += 300;
        }
    }
    return s;
}

TEST(ObjForgiving, ParallelParseEqualsSerial) {
    const std::string text = stateful_file();
    ASSERT_GT(text.size(), std::size_t(4) << 20);
    ObjLoadOptions one, many;
    one.threads = 1;
    many.threads = 4;
    const auto dir = temp_dir("obj_parallel");
    write_file(dir / "m.mtl", "newmtl m0\nnewmtl m1\n");  // m2 is unknown
    const MeshData a = load(text, dir, one), b = load(text, dir, many);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.sets, b.sets);
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        ASSERT_EQ(a.vertices[i].position, b.vertices[i].position) << i;
        ASSERT_EQ(a.vertices[i].uv, b.vertices[i].uv) << i;
        ASSERT_EQ(a.vertices[i].normal, b.vertices[i].normal) << i;
        ASSERT_EQ(a.vertices[i].tangent, b.vertices[i].tangent) << i;
    }
    ASSERT_EQ(a.diagnostics.size(), b.diagnostics.size());
    for (std::size_t i = 0; i < a.diagnostics.size(); ++i)
        EXPECT_EQ(a.diagnostics.items()[i].text(), b.diagnostics.items()[i].text());
    EXPECT_TRUE(a.diagnostics.contains("'nan'"));
    EXPECT_EQ(a.sets.size(), 3u);
    EXPECT_TRUE(a.diagnostics.contains("usemtl m2"));
    EXPECT_TRUE(a.diagnostics.contains("zero-length vn normals replaced by +Z"));
    EXPECT_TRUE(a.diagnostics.contains("5 concave faces with more than 256 vertices triangulated as a fan"));
}

// Tiny chunks put a boundary everywhere: after continuations, inside CRLF, before relative indices.
TEST(ObjForgiving, TinyChunksEqualSerial) {
    const std::string text =
        "mtllib m.mtl\r\nv 0 0 0\r\nv 1 0 \\\r\n0\nv 0 1 0\rvt 0 0\nusemtl a\ns 1\nf -3/1 -2/1 -1/1\n"
        "v 1 1 0\nbad 1\nf 1 2 \\\n4\ns off\nusemtl b\nf -1 -2 -3\nf 1 2 3 4\nv 2 x 0\nf -1 1 2";
    ObjLoadOptions one, many;
    one.threads = 1;
    many.threads = 3;
    many.chunks = 11;
    many.min_chunk_bytes = 1;
    const MeshData a = load(text, {}, one), b = load(text, {}, many);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.sets, b.sets);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
        EXPECT_EQ(a.vertices[i].normal, b.vertices[i].normal);
    }
    ASSERT_EQ(a.diagnostics.size(), b.diagnostics.size());
    for (std::size_t i = 0; i < a.diagnostics.size(); ++i)
        EXPECT_EQ(a.diagnostics.items()[i].text(), b.diagnostics.items()[i].text());
    EXPECT_EQ(a.triangle_count(), 6u);
}

}  // namespace
}  // namespace lucerna
