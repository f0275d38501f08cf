// Every file in shared/assets/obj_fixtures (tinyobjloader's corner cases) with an explicit expectation: it loads
// with these counts, or fails with an error naming the file (and the line, where there is one).
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "assets/mtl_parser.hpp"
#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

struct Loads {
    std::size_t triangles;
    std::size_t vertices;                                   // 0 = not checked
    std::vector<std::pair<std::string, std::size_t>> sets;  // material name, triangles
    std::vector<std::string> warnings;                      // substrings that must appear
};
struct Fails {
    int line;  // 0 = the file as a whole
    std::string message;
};
struct Expectation {
    std::optional<Loads> loads;
    std::optional<Fails> fails;
};

Expectation loads(Loads l) {
    return {std::move(l), std::nullopt};
}
Expectation fails(int line, std::string message) {
    return {std::nullopt, Fails{line, std::move(message)}};
}

const std::map<std::string, Expectation>& expectations() {
    static const std::map<std::string, Expectation> table = {
        // Files without vn and without any `s` are flat (OBJ's smoothing-group rule): their faces share no vertex
        // unless coplanar with one normal (the cubes: 6 sides x 4 corners; issue-330: a quad and a triangle at an
        // angle, 4 + 3; issue-295: 14 quads, 56).
        // `f a/b/c` refers to normals, but the file has no vn (issue 10: loads with computed normals; was an error).
        {"catmark_torus_creases0.obj",
         loads({64, 0, {{"default", 64}}, {":62: warning: f: normal index 1 is out of range"}})},
        {"colorspace-issue-184.obj", loads({1, 3, {{"default", 1}}, {"multiplied by a zero colour"}})},
        {"cornell_box.obj", loads({36, 72, {{"white", 30}, {"light", 2}, {"green", 2}, {"red", 2}}, {"triangulated"}})},
        {"cornell_box_multimaterial.obj", loads({36, 72, {{"white", 26}, {"light", 2}, {"green", 6}, {"red", 2}}, {}})},
        {"cube-vertex-w-component.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {}})},
        {"cube-vertexcol.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {}})},
        {"cube.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {}})},
        {"invalid-face-definition.obj", fails(0, "every face has fewer than 3 vertices")},
        // No v at all: the faces are dropped for that (the bad relative vt is warned about too).
        {"invalid-relative-texture-index.obj", fails(2, "vertex index 1 is out of range")},
        {"invalid-relative-vertex-index.obj", fails(1, "vertex index -4 points before the first")},
        {"issue-138.obj", loads({12, 24, {{"test1", 2}, {"test2", 10}}, {"'Tf' is not supported"}})},
        {"issue-140-zero-face-idx.obj", fails(16, "index 0 is invalid")},
        // The last face has no uvs; usemtl names a material cube.mtl does not have.
        {"issue-161-inconsistent-f.obj", loads({12, 26, {{"default", 12}}, {"usemtl cube", "no texture coordinates"}})},
        {"issue-162-smoothing-group.obj", loads({12, 24, {{"test1", 2}, {"test2", 10}}, {}})},
        {"issue-235-usemtl-then-o.obj", loads({2, 6, {{"None", 1}, {"None1", 1}}, {}})},
        {"issue-244-mtl-searchpaths.obj", loads({2, 6, {{"default", 2}}, {"issue-244.mtl", "usemtl None"}})},
        {"issue-248-texres-texopt.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {}})},
        {"issue-295-trianguation-failure.obj", loads({28, 56, {{"default", 28}}, {}})},
        // tinyobjloader's ear clipping gave up on parts of these collinear-vertex polygons (6 of 14 triangles lost);
        // ours keeps all n - 2 triangles of every face (issue 10).
        {"issue-319-002.obj", loads({14, 20, {{"default", 14}}, {}})},
        {"issue-319-003.obj", loads({8, 10, {{"default", 8}}, {}})},
        {"issue-330.obj", loads({3, 7, {{"default", 3}}, {}})},
        {"issue-356-leading-spaces-newmtl.obj", fails(0, "no faces")},
        {"issue-92.obj", loads({1, 3, {{"default", 1}}, {"multiplied by a zero colour"}})},
        {"issue-95-2.obj", loads({1, 3, {{"default", 1}}, {"'Tf' is not supported"}})},
        {"issue-95.obj", loads({1, 3, {{"default", 1}}, {"'Kt' is not supported"}})},
        {"leading-zero-in-exponent-notation-issue-210.obj", loads({1, 3, {{"default", 1}}, {}})},
        {"line-prim.obj", fails(0, "only lines/points")},
        {"map-bump.obj", loads({400, 676, {{"Material.001", 396}, {"Material.003", 4}}, {}})},
        // Its mtllib line is commented out, so every usemtl names an unknown material.
        {"missing_material_file.obj", loads({36, 72, {{"default", 36}}, {"usemtl white", "usemtl red"}})},
        {"mtllib-multiple-files-issue-112.obj",
         loads({1, 3, {{"default", 1}}, {"invalid-file-aaa.mtl", "invalid-file-bbb.mtl"}})},
        {"no_material.obj", loads({36, 72, {{"default", 36}}, {}})},
        {"norm-texopt.obj", loads({1, 3, {{"default", 1}}, {}})},
        {"pbr-mat-ext.obj", loads({2, 4, {{"pbr", 2}}, {"'Pr' is not supported", "'aniso' is not supported"}})},
        {"points-prim.obj", fails(0, "only lines/points")},
        {"refl.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {"'refl' is not supported"}})},
        {"skin-weight.obj", loads({12, 24, {{"white", 8}, {"red", 2}, {"green", 2}}, {"'vw' is not supported"}})},
        // Its vn lines are commented out but the faces still use them (issue 10: computed normals; was an error).
        {"smoothing-group-two-squares.obj",
         loads({3, 5, {{"default", 3}}, {":21: warning: f: normal index 1 is out of range"}})},
        // Two quads in s 1 share an edge, the s off quad is flat: 6 + 4 vertices.
        {"smoothing-normal.obj", loads({6, 10, {{"white", 6}}, {}})},
        // Issue 10: the nan values read as 0 with a warning (was an error).
        {"test-nan.obj", loads({36,
                                0,
                                {{"white", 30}, {"light", 2}, {"green", 2}, {"red", 2}},
                                {":12: warning: v: 'nan' is not a valid (finite) number"}})},
        {"texture-options-issue-85.obj", loads({1, 3, {{"default", 1}}, {"'map_Ns' is not supported"}})},
        {"usemtl-issue-104.obj", loads({6, 12, {{"default", 6}}, {}})},
    };
    return table;
}

std::filesystem::path fixtures() {
    return test::assets_or_empty() / "obj_fixtures";
}

TEST(ObjFixtures, EveryFileHasAnExpectation) {
    LUCERNA_REQUIRE_ASSETS();
    std::size_t seen = 0;
    for (const auto& entry : std::filesystem::directory_iterator(fixtures())) {
        if (entry.path().extension() != ".obj") continue;
        ++seen;
        EXPECT_TRUE(expectations().count(entry.path().filename().string()))
            << entry.path().filename() << " is new: add an expectation";
    }
    EXPECT_EQ(seen, expectations().size());
}

TEST(ObjFixtures, EachLoadsOrFailsAsExpected) {
    LUCERNA_REQUIRE_ASSETS();
    for (const auto& [name, expect] : expectations()) {
        SCOPED_TRACE(name);
        const auto path = fixtures() / name;
        if (expect.fails) {
            try {
                load_obj(path);
                ADD_FAILURE() << "loaded, expected: " << expect.fails->message;
            } catch (const Error& e) {
                EXPECT_EQ(e.file(), path.string());
                EXPECT_EQ(e.line(), expect.fails->line) << e.what();
                EXPECT_NE(std::string(e.what()).find(expect.fails->message), std::string::npos) << e.what();
            }
            continue;
        }
        const Loads& l = *expect.loads;
        MeshData mesh;
        try {
            mesh = load_obj(path);
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
            continue;
        }
        EXPECT_EQ(mesh.triangle_count(), l.triangles);
        if (l.vertices) {
            EXPECT_EQ(mesh.vertices.size(), l.vertices);
        }
        std::string actual;  // what loaded, for the failure message
        for (const auto& set : mesh.sets)
            actual += " {" + mesh.materials[set.material].name + ", " + std::to_string(set.triangle_count()) + "}";
        ASSERT_EQ(mesh.sets.size(), l.sets.size()) << actual;
        for (std::size_t i = 0; i < mesh.sets.size(); ++i) {
            EXPECT_EQ(mesh.materials[mesh.sets[i].material].name, l.sets[i].first) << "set " << i;
            EXPECT_EQ(mesh.sets[i].triangle_count(), l.sets[i].second) << "set " << i;
        }
        for (const auto& w : l.warnings) EXPECT_TRUE(mesh.diagnostics.contains(w)) << "missing warning: " << w;
        for (const auto& d : mesh.diagnostics.items()) EXPECT_FALSE(d.file.empty()) << d.message;
        EXPECT_TRUE(mesh.has_tangents);
    }
}

TEST(ObjFixtures, ExponentWithLeadingZeros) {
    LUCERNA_REQUIRE_ASSETS();
    const MeshData mesh = load_obj(fixtures() / "leading-zero-in-exponent-notation-issue-210.obj");
    EXPECT_FLOAT_EQ(mesh.bounds.min.y, -70.0f);  // v .8e-001 -.7e+02 ...
    bool found = false;
    for (const Vertex& v : mesh.vertices) found |= v.position.x == 0.08f;
    EXPECT_TRUE(found);
}

TEST(ObjFixtures, SmoothingGroupsWithFileNormalsKeepTheFileNormals) {
    LUCERNA_REQUIRE_ASSETS();
    const MeshData mesh = load_obj(fixtures() / "issue-162-smoothing-group.obj");
    EXPECT_TRUE(mesh.has_normals);
    for (const Vertex& v : mesh.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
}

std::vector<Material> parse_fixture_mtl(const std::string& name, Diagnostics& d) {
    std::ifstream in(fixtures() / name);
    return parse_mtl(in, name, fixtures(), d);
}

TEST(ObjFixtures, TextureOptionsIssue85) {
    LUCERNA_REQUIRE_ASSETS();
    Diagnostics d;
    const auto m = parse_fixture_mtl("texture-options-issue-85.mtl", d);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_TRUE(m[0].ambient_map->clamp);
    EXPECT_EQ(m[0].ambient_map->name, "ambient.jpg");
    EXPECT_EQ(m[0].diffuse_map->offset, glm::vec2(0.1f, 0.0f));
    EXPECT_EQ(m[0].uv_offset, glm::vec2(0.1f, 0.0f));
    EXPECT_EQ(m[0].specular_map->scale, glm::vec2(0.1f, 0.2f));
    EXPECT_FLOAT_EQ(m[0].normal_map->bump_multiplier, 3.0f);
    EXPECT_FLOAT_EQ(m[0].normal_factor, 3.0f);
    EXPECT_EQ(m[1].diffuse_map->name, "diffuse.jpg");
    EXPECT_EQ(m[1].specular_map->name, "specular.jpg");
    // -bm written after the file name.
    EXPECT_EQ(m[1].normal_map->name, "bumpmap2.jpg");
    EXPECT_EQ(m[1].normal_map->imfchan, "r");
    EXPECT_FLOAT_EQ(m[1].normal_map->bump_multiplier, 1.5f);
    EXPECT_EQ(m[2].diffuse_map->name, "diffuse.jpg");
    EXPECT_EQ(m[2].alpha_map->name, "alpha.jpg");
    EXPECT_EQ(m[2].normal_map->name, "bump.jpg");
    EXPECT_EQ(m[2].ambient_map->name, "ambient.jpg");
    EXPECT_EQ(m[2].ambient_map->path, (fixtures() / "ambient.jpg").string());
}

TEST(ObjFixtures, OtherMtlFiles) {
    LUCERNA_REQUIRE_ASSETS();
    Diagnostics d;
    const auto norm = parse_fixture_mtl("norm-texopt.mtl", d);
    EXPECT_EQ(norm[0].normal_map->name, "normalmap.jpg");
    EXPECT_FLOAT_EQ(norm[0].normal_factor, 3.0f);

    const auto colorspace = parse_fixture_mtl("colorspace-issue-184.mtl", d);
    EXPECT_EQ(colorspace[0].diffuse_map->name, "diffuse.jpg");
    EXPECT_EQ(colorspace[0].normal_map->name, "bumpmap.jpg");
    EXPECT_FLOAT_EQ(colorspace[0].normal_map->bump_multiplier, 3.0f);

    const auto texres = parse_fixture_mtl("issue-248-texres-texopt.mtl", d);
    EXPECT_EQ(texres[0].diffuse_map->name, "input.jpg");

    const auto bump = parse_fixture_mtl("map-bump.mtl", d);
    EXPECT_EQ(bump[0].normal_map->name, "bump.jpg");

    const auto leading = parse_fixture_mtl("issue-356-leading-spaces-newmtl.mtl", d);
    EXPECT_EQ(leading[0].name, "aaa");

    Diagnostics pbr_warnings;
    const auto pbr = parse_fixture_mtl("pbr-mat-ext.mtl", pbr_warnings);
    EXPECT_EQ(pbr[0].emission, glm::vec3(0.1f));
    EXPECT_EQ(pbr[0].normal_map->name, "normalmap.tex");
    EXPECT_EQ(pbr_warnings.size(), 11u);  // Pr Pm Ps Pc Pcr aniso anisor map_Pr map_Pm map_Ps map_Ke
    for (const auto& w : pbr_warnings.items()) EXPECT_GT(w.line, 0);
}

}  // namespace
}  // namespace lucerna
