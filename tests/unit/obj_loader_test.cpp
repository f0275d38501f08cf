// OBJ loading on generated text: deduplication, triangulation, smoothing groups, materials and bad input.
#include "assets/obj_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

using test::temp_dir;
using test::write_file;

const char* kCubePositions =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
// Six outward-facing quads over the shared positions above.
const char* kCubeFaces = "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

MeshData load(const std::string& text, const std::filesystem::path& base = {}, ObjLoadOptions options = {}) {
    return load_obj_from_string(text, "test.obj", base.empty() ? std::filesystem::temp_directory_path() : base,
                                options);
}

Error load_error(const std::string& text, bool strict = false) {
    try {
        ObjLoadOptions options;
        options.strict = strict;
        load(text, {}, options);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return Error("none");
}

// What the forgiving default makes of a flawed file: it loads, with a warning on `line` containing `message`; the
// strict option refuses it with that same message and line. Returns the mesh.
MeshData warned(const std::string& text, int line, const std::string& message) {
    MeshData mesh;
    try {
        mesh = load(text);
    } catch (const Error& e) {
        ADD_FAILURE() << "did not load: " << e.what();
        return mesh;
    }
    const Diagnostic* w = mesh.diagnostics.first_warning();
    EXPECT_TRUE(w) << "no warning for:\n" << text;
    if (!w) return mesh;
    EXPECT_EQ(w->line, line) << w->text();
    EXPECT_NE(w->message.find(message), std::string::npos) << w->text();
    const Error e = load_error(text, true);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(std::string(e.what()), Error::format("test.obj", w->line, w->message));
    return mesh;
}

TEST(ObjLoader, SmoothCubeSharesItsEightPositions) {
    const MeshData mesh = load(std::string(kCubePositions) + "s 1\n" + kCubeFaces);
    EXPECT_EQ(mesh.triangle_count(), 12u);
    EXPECT_EQ(mesh.vertices.size(), 8u);
    EXPECT_FALSE(mesh.has_normals);
    EXPECT_FALSE(mesh.has_uvs);
    // A corner's smooth normal points away from the centre (area-weighted over triangles, so only roughly along
    // the diagonal: a corner touches one or two triangles of each side).
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 outward = v.position - glm::vec3(0.5f);
        for (int k = 0; k < 3; ++k) EXPECT_GT(v.normal[k] * outward[k], 0.0f);
        EXPECT_GT(glm::dot(v.normal, glm::normalize(outward)), 0.9f);
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_EQ(v.uv, glm::vec2(0.0f));
    }
    EXPECT_EQ(mesh.bounds.min, glm::vec3(0.0f));
    EXPECT_EQ(mesh.bounds.max, glm::vec3(1.0f));
}

TEST(ObjLoader, FlatCubeWithSmoothingOffHasFourVerticesPerSide) {
    const MeshData mesh = load(std::string(kCubePositions) + "s off\n" + kCubeFaces);
    EXPECT_EQ(mesh.triangle_count(), 12u);
    EXPECT_EQ(mesh.vertices.size(), 24u);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 face = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
        for (const Vertex* v : {&a, &b, &c}) EXPECT_NEAR(glm::dot(v->normal, face), 1.0f, 1e-6f);
    }
}

// Every corner's normal equals its triangle's face normal.
void expect_flat(const MeshData& mesh) {
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 face = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
        for (const Vertex* v : {&a, &b, &c}) EXPECT_NEAR(glm::dot(v->normal, face), 1.0f, 1e-6f);
    }
}

// OBJ's smoothing groups decide computed normals, as Blender and three.js show them: no `s` at all (assimp's
// OBJ/box.obj) or `s off` is flat, one group is smooth across shared positions, two groups meet at a crease.
TEST(ObjLoader, CubeNormalsFollowSmoothingGroups) {
    const std::string cube = std::string(kCubePositions);
    for (const std::string& flat_text :
         {cube + kCubeFaces, cube + "s off\n" + kCubeFaces, cube + "s 0\n" + kCubeFaces}) {
        const MeshData flat = load(flat_text);
        EXPECT_EQ(flat.vertices.size(), 24u) << flat_text;
        expect_flat(flat);
    }

    const MeshData one = load(cube + "s 1\n" + kCubeFaces);
    EXPECT_EQ(one.vertices.size(), 8u);
    for (const Vertex& v : one.vertices)
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position - glm::vec3(0.5f))), 0.9f);

    // The z = 0 and z = 1 sides (the first two faces) in group 2, the four others in group 1: each position has
    // one vertex per group; the group 2 ones point along z only, the group 1 ones lie in the xy plane, halfway.
    const char* sides = "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    const MeshData two = load(cube + "s 2\nf 1 4 3 2\nf 5 6 7 8\ns 1\n" + sides);
    EXPECT_EQ(two.vertices.size(), 16u);
    for (const Vertex& v : two.vertices) {
        const glm::vec3 outward = v.position - glm::vec3(0.5f);
        if (std::fabs(v.normal.z) > 0.5f) {
            EXPECT_NEAR(v.normal.z, outward.z > 0 ? 1.0f : -1.0f, 1e-6f);
            EXPECT_EQ(v.normal.x, 0.0f);
            EXPECT_EQ(v.normal.y, 0.0f);
        } else {
            EXPECT_EQ(v.normal.z, 0.0f);
            EXPECT_GT(glm::dot(v.normal, glm::normalize(glm::vec3(outward.x, outward.y, 0.0f))), 0.9f);
        }
    }
}

// In one group a uv seam is no crease: the corners of one position share one normal whatever their uvs.
TEST(ObjLoader, SmoothingGroupIsSmoothAcrossUvSeams) {
    const std::string faces =
        "f 1/1 4/2 3/3 2/4\nf 5/1 6/2 7/3 8/4\nf 1/1 2/2 6/3 5/4\n"
        "f 2/1 3/2 7/3 6/4\nf 3/1 4/2 8/3 7/4\nf 4/1 1/2 5/3 8/4\n";
    const std::string uvs = "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    const MeshData seams = load(std::string(kCubePositions) + uvs + "s 1\n" + faces);
    const MeshData shared = load(std::string(kCubePositions) + "s 1\n" + kCubeFaces);
    ASSERT_EQ(shared.vertices.size(), 8u);
    EXPECT_GT(seams.vertices.size(), 8u);  // split by the uvs
    for (const Vertex& v : seams.vertices) {
        const Vertex* same = nullptr;
        for (const Vertex& w : shared.vertices)
            if (w.position == v.position) same = &w;
        ASSERT_TRUE(same);
        EXPECT_NEAR(glm::dot(v.normal, same->normal), 1.0f, 1e-6f) << v.position.x << v.position.y << v.position.z;
    }
}

TEST(ObjLoader, FileNormalsAndUvsSplitVerticesOnTheTuple) {
    // Positions shared between sides, one normal per side, one uv per quad corner: (v, vt, vn) tuples are unique
    // per side corner, so 24 vertices.
    std::string text = std::string(kCubePositions) +
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                       "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
                       "f 1/1/1 4/2/1 3/3/1 2/4/1\nf 5/1/2 6/2/2 7/3/2 8/4/2\nf 1/1/3 2/2/3 6/3/3 5/4/3\n"
                       "f 2/1/4 3/2/4 7/3/4 6/4/4\nf 3/1/5 4/2/5 8/3/5 7/4/5\nf 4/1/6 1/2/6 5/3/6 8/4/6\n";
    const MeshData mesh = load(text);
    EXPECT_EQ(mesh.vertices.size(), 24u);
    EXPECT_TRUE(mesh.has_normals);
    EXPECT_TRUE(mesh.has_uvs);

    // Same positions and uvs but no normals: (v, vt) pairs repeat across sides only where both match.
    const MeshData no_normals =
        load(std::string(kCubePositions) + "vt 0 0\n" + "f 1/1 4/1 3/1 2/1\nf 5/1 6/1 7/1 8/1\n");
    EXPECT_EQ(no_normals.vertices.size(), 8u);
}

TEST(ObjLoader, PolygonsAreTriangulated) {
    const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    const MeshData quad = load(square + "f 1 2 3 4\n");
    EXPECT_EQ(quad.triangle_count(), 2u);
    EXPECT_EQ(quad.vertices.size(), 4u);
    EXPECT_TRUE(quad.diagnostics.contains("triangulated"));

    const MeshData pentagon = load("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
    EXPECT_EQ(pentagon.triangle_count(), 3u);

    std::string hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon +=
            "v " + std::to_string(std::cos(i * 1.0471976)) + " " + std::to_string(std::sin(i * 1.0471976)) + " 0\n";
    EXPECT_EQ(load(hexagon + "f 1 2 3 4 5 6\n").triangle_count(), 4u);

    const MeshData tri = load(square + "f 1 2 3\n");
    EXPECT_FALSE(tri.diagnostics.contains("triangulated"));
}

TEST(ObjLoader, SmoothingGroupsDoNotShareNormals) {
    // Two squares folded at x = 1 along a shared edge (positions 2 and 3).
    const std::string positions = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 -1\nv 2 1 -1\n";
    const MeshData same = load(positions + "s 1\nf 1 2 3 4\nf 2 5 6 3\n");
    EXPECT_EQ(same.vertices.size(), 6u);

    const MeshData different = load(positions + "s 1\nf 1 2 3 4\ns 2\nf 2 5 6 3\n");
    EXPECT_EQ(different.vertices.size(), 8u);
    const MeshData off = load(positions + "s 1\nf 1 2 3 4\ns off\nf 2 5 6 3\n");
    EXPECT_EQ(off.vertices.size(), 8u);

    // In separate groups each square keeps its own flat-looking normal at the shared edge.
    const glm::vec3 n1(0, 0, 1), n2 = glm::normalize(glm::vec3(1, 0, 1));
    for (const Vertex& v : different.vertices)
        EXPECT_NEAR(std::max(glm::dot(v.normal, n1), glm::dot(v.normal, n2)), 1.0f, 1e-5f);
    // In one group the edge vertices blend the two faces' normals.
    int averaged = 0;
    for (const Vertex& v : same.vertices)
        if (v.position.x == 1.0f) {
            EXPECT_NEAR(v.normal.y, 0.0f, 1e-6f);
            EXPECT_LT(glm::dot(v.normal, n1), 0.999f);
            EXPECT_LT(glm::dot(v.normal, n2), 0.999f);
            EXPECT_GT(glm::dot(v.normal, glm::normalize(n1 + n2)), 0.95f);
            ++averaged;
        }
    EXPECT_EQ(averaged, 2);
}

TEST(ObjLoader, FileNormalsWinOverSmoothingGroups) {
    const MeshData mesh = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\ns off\nf 1//1 2//1 3//1\n");
    EXPECT_TRUE(mesh.has_normals);
    for (const Vertex& v : mesh.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));  // normalised
}

TEST(ObjLoader, PartialUvsAndNormalsAreWarned) {
    const MeshData mesh = load(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.5 0.5\nvn 0 0 1\n"
        "f 1/1/1 2/1/1 3/1/1\nf 2 4 3\n");
    EXPECT_TRUE(mesh.has_uvs);
    EXPECT_FALSE(mesh.has_normals);
    EXPECT_TRUE(mesh.diagnostics.contains("no texture coordinates"));
    EXPECT_TRUE(mesh.diagnostics.contains("have no normal"));
}

TEST(ObjLoader, RelativeAndForwardIndices) {
    const MeshData rel = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
    EXPECT_EQ(rel.triangle_count(), 1u);
    EXPECT_EQ(rel.vertices[rel.indices[1]].position, glm::vec3(1, 0, 0));
    const MeshData forward = load("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_EQ(forward.triangle_count(), 1u);
}

TEST(ObjLoader, TrianglesAreGroupedByMaterialInOrderOfFirstUse) {
    const auto dir = temp_dir("obj_groups");
    write_file(dir / "m.mtl", "newmtl A\nKd 1 0 0\nnewmtl B\nKd 0 1 0\nnewmtl Unused\n");
    const MeshData mesh = load(
        "mtllib m.mtl\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
        "usemtl B\nf 1 2 3\n"
        "usemtl A\nf 2 4 3\nf 1 2 4\n"
        "usemtl B\nf 1 3 4\n",
        dir);
    ASSERT_EQ(mesh.materials.size(), 3u);  // every MTL material is listed; no default needed
    ASSERT_EQ(mesh.sets.size(), 2u);
    EXPECT_EQ(mesh.materials[mesh.sets[0].material].name, "B");
    EXPECT_EQ(mesh.materials[mesh.sets[1].material].name, "A");
    EXPECT_EQ(mesh.sets[0].upper_limit(), 2u);
    EXPECT_EQ(mesh.sets[1].upper_limit(), 4u);
    EXPECT_EQ(mesh.sets[1].first_triangle(), 2u);
    EXPECT_EQ(mesh.sets[1].first_index, 6u);
    EXPECT_EQ(mesh.sets[1].triangle_count(), 2u);
    // B's second run (f 1 3 4) follows its first triangle.
    EXPECT_EQ(mesh.vertices[mesh.indices[3]].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(mesh.vertices[mesh.indices[4]].position, glm::vec3(0, 1, 0));
    EXPECT_TRUE(mesh.diagnostics.empty()) << mesh.diagnostics.items()[0].text();
}

TEST(ObjLoader, FacesWithoutMaterialGetTheDefaultMaterial) {
    const auto dir = temp_dir("obj_default");
    write_file(dir / "m.mtl", "newmtl A\n");
    const MeshData mesh = load("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl A\nf 1 3 2\n", dir);
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_EQ(mesh.materials[1].name, "default");
    ASSERT_EQ(mesh.sets.size(), 2u);
    EXPECT_EQ(mesh.sets[0].material, 1u);
    EXPECT_EQ(mesh.sets[1].material, 0u);

    const MeshData none = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    ASSERT_EQ(none.materials.size(), 1u);
    EXPECT_EQ(none.sets, (std::vector<MaterialSet>{{.first_index = 0, .index_count = 3, .material = 0}}));
}

TEST(ObjLoader, DefaultMaterialNameDoesNotClashWithAnMtlMaterial) {
    const auto dir = temp_dir("obj_default_clash");
    write_file(dir / "m.mtl", "newmtl default\nKd 1 0 0\n");
    const MeshData mesh = load("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl default\nf 1 3 2\n", dir);
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_NE(mesh.materials[0].name, mesh.materials[1].name);
}

TEST(ObjLoader, UnknownMaterialIsWarnedWithItsLine) {
    const auto dir = temp_dir("obj_unknown_mtl");
    write_file(dir / "m.mtl", "newmtl A\n");
    const MeshData mesh = load("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Nope\nf 1 2 3\n", dir);
    ASSERT_EQ(mesh.diagnostics.size(), 1u);
    EXPECT_EQ(mesh.diagnostics.items()[0].line, 5);
    EXPECT_TRUE(mesh.diagnostics.contains("Nope"));
    EXPECT_EQ(mesh.materials[mesh.sets[0].material].name, "default");
}

TEST(ObjLoader, MultipleMtllibStatementsAndFiles) {
    const auto dir = temp_dir("obj_mtllibs");
    write_file(dir / "a.mtl", "newmtl A\nKd 1 0 0\n");
    write_file(dir / "b.mtl", "newmtl B\nKd 0 1 0\n");
    write_file(dir / "sub/c.mtl", "newmtl C\nKd 0 0 1\nmap_Kd tex/c.png\n");
    const MeshData mesh = load(
        "mtllib a.mtl b.mtl\nmtllib sub\\c.mtl\nmtllib a.mtl\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "usemtl A\nf 1 2 3\nusemtl B\nf 1 3 2\nusemtl C\nf 2 1 3\n",
        dir);
    ASSERT_EQ(mesh.materials.size(), 3u);
    EXPECT_EQ(mesh.materials[0].name, "A");
    EXPECT_EQ(mesh.materials[1].name, "B");
    EXPECT_EQ(mesh.materials[2].name, "C");
    EXPECT_EQ(mesh.sets.size(), 3u);
    // Textures resolve against their own MTL's folder.
    EXPECT_EQ(mesh.materials[2].diffuse_map->path, (dir / "sub/tex/c.png").string());
    EXPECT_TRUE(mesh.diagnostics.empty()) << mesh.diagnostics.items()[0].text();
}

TEST(ObjLoader, MtlFileNameWithSpaces) {
    const auto dir = temp_dir("obj_mtl_space");
    write_file(dir / "my materials.mtl", "newmtl A\nKd 1 0 0\n");
    const MeshData mesh = load("mtllib my materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl A\nf 1 2 3\n", dir);
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "A");
}

TEST(ObjLoader, MissingMtlIsAWarningAndTheDefaultMaterialIsUsed) {
    const auto dir = temp_dir("obj_missing_mtl");
    const MeshData mesh = load("mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl A\nf 1 2 3\n", dir);
    EXPECT_EQ(mesh.triangle_count(), 1u);
    ASSERT_GE(mesh.diagnostics.size(), 2u);
    EXPECT_EQ(mesh.diagnostics.items()[0].line, 1);
    EXPECT_TRUE(mesh.diagnostics.contains("gone.mtl"));
    const MeshData device = load("mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", dir);
    EXPECT_TRUE(device.diagnostics.contains("not a regular file"));
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "default");
}

// Changed by issue 10: a malformed MTL value is a warning (the statement is skipped); strict refuses the load.
TEST(ObjLoader, MalformedMtlIsWarnedAndStrictFailsNamingTheMtl) {
    const auto dir = temp_dir("obj_bad_mtl");
    write_file(dir / "m.mtl", "newmtl A\nKd 1 oops 1\n");
    const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const MeshData mesh = load(obj, dir);
    EXPECT_TRUE(mesh.diagnostics.contains("'oops'"));
    EXPECT_EQ(mesh.materials[0].diffuse, Material{}.diffuse);
    try {
        ObjLoadOptions strict;
        strict.strict = true;
        load(obj, dir, strict);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), (dir / "m.mtl").string());
        EXPECT_EQ(e.line(), 2);
    }
}

TEST(ObjLoader, LoadFromFileResolvesMtlBesideTheObj) {
    const auto dir = temp_dir("obj_file");
    write_file(dir / "model/m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl A\nf 1 2 3\n");
    write_file(dir / "model/m.mtl", "newmtl A\nmap_Kd a.png\n");
    const MeshData mesh = load_obj(dir / "model/m.obj");
    EXPECT_EQ(mesh.source, (dir / "model/m.obj").string());
    EXPECT_EQ(mesh.materials[0].diffuse_map->path, (dir / "model/a.png").string());
}

TEST(ObjLoader, TangentsOnlyWhenAsked) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
    const MeshData with = load(tri);
    EXPECT_TRUE(with.has_tangents);
    EXPECT_NEAR(with.vertices[0].tangent.x, 1.0f, 1e-6f);
    ObjLoadOptions off;
    off.compute_tangents = false;
    EXPECT_FALSE(load(tri, {}, off).has_tangents);
}

TEST(ObjLoader, CrLfLineEndings) {
    const MeshData mesh = load("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
    EXPECT_EQ(mesh.triangle_count(), 1u);
    EXPECT_EQ(load_error("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 4\r\n").line(), 4);
}

TEST(ObjLoader, IgnoredStatementsAreWarnedOnce) {
    const MeshData mesh = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvp 0.5\nvp 0.2\nfoo\nl 1 2\nf 1 2 3\n");
    EXPECT_TRUE(mesh.diagnostics.contains("'vp' is not supported"));
    EXPECT_TRUE(mesh.diagnostics.contains("2 statements"));
    EXPECT_TRUE(mesh.diagnostics.contains("unknown statement 'foo'"));
    EXPECT_TRUE(mesh.diagnostics.contains("line/point"));
}

// --- bad input ---------------------------------------------------------------------------------------------------

TEST(ObjLoaderErrors, MissingFileAndFolder) {
    const auto dir = temp_dir("obj_missing");
    try {
        load_obj(dir / "nope.obj");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), (dir / "nope.obj").string());
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
    }
    EXPECT_THROW(load_obj(dir), Error);
    EXPECT_THROW(load_obj("/dev/zero"), Error);  // never read: it would not end
}

TEST(ObjLoaderErrors, EmptyAndFacelessFiles) {
    EXPECT_NE(std::string(load_error("").what()).find("empty file"), std::string::npos);
    EXPECT_NE(std::string(load_error("# nothing\n\n").what()).find("no faces"), std::string::npos);
    EXPECT_NE(std::string(load_error("v 0 0 0\nv 1 0 0\n").what()).find("no faces"), std::string::npos);
    EXPECT_NE(std::string(load_error("v 0 0 0\nv 1 0 0\nl 1 2\n").what()).find("lines"), std::string::npos);
    EXPECT_NE(std::string(load_error("v 0 0 0\nv 1 0 0\nf 1 2\n").what()).find("fewer than 3"), std::string::npos);
}

TEST(ObjLoaderErrors, TruncatedFile) {
    const std::string full = std::string(kCubePositions) + kCubeFaces;
    // Cut in the middle of a vertex line: "v 1 1" lacks z (changed by issue 10: z reads as 0 with a warning; the
    // faces then index vertices that are not there and are dropped, so nothing is left to draw).
    const std::string cut_vertex = full.substr(0, full.find("v 1 1 0") + 5);
    EXPECT_EQ(load_error(cut_vertex, true).line(), 3);
    EXPECT_EQ(load_error(cut_vertex + "\nf 1 2 3\n", true).line(), 3);
    EXPECT_EQ(warned(cut_vertex + "\nf 1 2 3\n", 3, "v needs 3 numbers, got 2").triangle_count(), 1u);
    // Cut inside the face list: the loaded part is fine, the last face lost vertices (still >= 3 here).
    const std::string cut_faces = full.substr(0, full.rfind("f 4 1 5 8") + 7);
    EXPECT_EQ(load(cut_faces).triangle_count(), 11u);
}

TEST(ObjLoaderErrors, GarbageBytesNeverCrash) {
    std::string garbage;
    unsigned state = 12345;
    for (int i = 0; i < 20000; ++i) {
        state = state * 1103515245u + 12345u;
        garbage += char(state >> 24);
    }
    EXPECT_THROW(load(garbage), Error);
    // Changed by issue 10: the bad number reads as 0 with a warning, and the (degenerate) face loads.
    const std::string binary("v 0 0 0\0\0\x01\xff\nf 1 1 1\n", 20);
    const MeshData mesh = warned(binary, 0, "NUL bytes");
    EXPECT_TRUE(mesh.diagnostics.contains("test.obj:1: warning: v: '0\\x00\\x00\\x01\\xff' is not a valid"));
}

// Changed by issue 10: a face with a bad vertex index is dropped with a warning (the file fails only when no face
// is left); bad vt / vn indices give no uv / a computed normal. Strict refuses all of them on the same line.
TEST(ObjLoaderErrors, IndexOutOfRangeNamesTheLine) {
    const MeshData one = warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", 5, "vertex index 9 is out of range");
    EXPECT_EQ(one.triangle_count(), 1u);
    Error e = load_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    EXPECT_EQ(e.file(), "test.obj");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("vertex index 9"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no faces left"), std::string::npos);
    const MeshData no_vt = warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", 4, "texture coordinate index 1");
    EXPECT_FALSE(no_vt.has_uvs);
    const MeshData no_vn = warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", 5, "normal index 2");
    EXPECT_FALSE(no_vn.has_normals);
    for (const Vertex& v : no_vn.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    EXPECT_EQ(load_error("v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 1 0\n").line(), 3);  // relative before the first
    EXPECT_EQ(load_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").line(), 4);
    warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 0 1 2\n", 5, "index 0 is invalid");
}

// Changed by issue 10: malformed numbers read as 0 with a warning (never nan / inf); malformed face corners drop the
// face. Strict refuses each on the same line with the same message.
TEST(ObjLoaderErrors, MalformedNumbersAndNaN) {
    const std::string ok_face = "f 1 2 3\n";
    for (const char* bad : {"nan", "inf", "-inf", "1.#IND", "1e39", "3.1+e2", "0x1p3", "+-1", "1e", "."}) {
        const MeshData mesh = warned("v 0 0 0\nv 1 " + std::string(bad) + " 0\nv 0 1 0\n" + ok_face, 2,
                                     "'" + std::string(bad) + "' is not a valid (finite) number");
        for (const Vertex& v : mesh.vertices) EXPECT_TRUE(std::isfinite(v.position.y)) << bad;
    }
    warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt abc 0\n" + ok_face, 4, "'abc'");
    warned("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0\n" + ok_face, 4, "vn needs 3 numbers, got 2");
    for (const char* corner : {"2x", "1/", "1/2/3/4", "1//", "/1", "a"}) {
        warned("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + ok_face + "f 1 " + corner + " 3\n", 5, "malformed vertex reference");
        EXPECT_EQ(load_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 " + std::string(corner) + " 3\n").line(), 4);
    }
    // Tiny numbers underflow to zero; that is fine.
    EXPECT_EQ(load("v 1e-50 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").triangle_count(), 1u);
}

// Changed by issue 10: huge faces load (triangulation is bounded: above 256 corners a concave face is fanned).
TEST(ObjLoaderErrors, HugeFaceLoadsBounded) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (std::size_t i = 0; i < 400; ++i) text += " 1 2 3";
    const MeshData mesh = warned(text + "\n", 4, "triangulated as a fan");
    EXPECT_EQ(mesh.triangle_count(), 1198u);
}

}  // namespace
}  // namespace lucerna
