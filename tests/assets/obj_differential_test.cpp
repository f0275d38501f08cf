// Differential test: our OBJ loader against tinyobjloader (the oracle, see support/obj_oracle.hpp for what is compared
// and the deliberate differences) on every fixture, Nanosuit and a generated grid.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "assets/obj_loader.hpp"
#include "core/error.hpp"
#include "support/obj_oracle.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Fixtures that are not compared, and the deliberate difference that says why (a substring of the reason).
const std::map<std::string, std::string>& not_compared() {
    static const std::map<std::string, std::string> table = {
        {"catmark_torus_creases0.obj", "'t' is not supported"},  // and vn indices without vn lines
        {"smoothing-group-two-squares.obj", "is out of range"},  // vn lines commented out
        {"test-nan.obj", "is not a valid (finite) number"},
        {"skin-weight.obj", "'vw' is not supported"},  // tinyobjloader's vw parsing may refuse it
    };
    return table;
}

void expect_agreement(const std::string& label, const std::string& text, const std::filesystem::path& dir,
                      bool must_compare) {
    SCOPED_TRACE(label);
    MeshData ours;
    try {
        ours = load_obj_from_string(text, label, dir);
    } catch (const Error& e) {
        EXPECT_FALSE(must_compare) << e.what();
        return;
    }
    const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
    if (must_compare) {
        EXPECT_TRUE(c.compared) << c.skipped;
    }
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

TEST(ObjDifferential, EveryFixture) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "obj_fixtures";
    std::size_t compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".obj") continue;
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        const std::string text = read(entry.path());
        MeshData ours;
        try {
            ours = load_obj_from_string(text, name, dir);
        } catch (const Error&) {
            continue;  // refused by us (no faces): obj_fixtures_test lists these
        }
        const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
        for (const auto& m : c.mismatches) ADD_FAILURE() << m;
        const auto listed = not_compared().find(name);
        if (listed == not_compared().end()) {
            EXPECT_TRUE(c.compared) << "not compared: " << c.skipped;
        } else {
            EXPECT_FALSE(c.compared) << "listed as not compared, but was";
            EXPECT_NE(c.skipped.find(listed->second), std::string::npos) << c.skipped;
        }
        compared += c.compared;
    }
    EXPECT_GE(compared, 25u);
}

TEST(ObjDifferential, Nanosuit) {
    LUCERNA_REQUIRE_ASSETS();
    const auto path = test::assets_or_empty() / "nanosuit" / "nanosuit.obj";
    expect_agreement("nanosuit.obj", read(path), path.parent_path(), true);
}

// Found by fuzz_obj_differential: the first mtllib names no file, so a usemtl before the mtllib that defines its
// material is resolved by us and not by tinyobjloader; the oracle must list it as a deliberate difference.
TEST(ObjDifferential, UsemtlBeforeTheDefiningMtllibIsNotCompared) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "obj_fixtures";
    const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    const std::string text = "mtllib missing.mtl\n" + quad + "usemtl red\nmtllib cube.mtl\n" + quad + "f 5 6 7 8\n";
    const MeshData ours = load_obj_from_string(text, "fuzz.obj", dir);
    const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
    EXPECT_FALSE(c.compared);
    EXPECT_NE(c.skipped.find("usemtl before mtllib"), std::string::npos) << c.skipped;
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

// Found by fuzz_obj_differential (CI, 2026-12-22): "mtllib x cornell_box.obj cornell_box.mtl". We read every library
// named (the .obj read as an MTL adds nothing, the .mtl its materials); tinyobjloader stops at the first file that
// opens, the .obj, and knows none. A deliberate difference, not compared.
TEST(ObjDifferential, MtllibNamingSeveralFilesIsNotCompared) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "obj_fixtures";
    const std::string text =
        "mtllib missing5869 cornell_box.obj cornell_box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl green\nf 1 2 3\n";
    const MeshData ours = load_obj_from_string(text, "fuzz.obj", dir);
    ASSERT_FALSE(ours.sets.empty());
    EXPECT_EQ(ours.materials.at(ours.sets[0].material).name, "green") << "we read cornell_box.mtl";
    const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
    EXPECT_FALSE(c.compared);
    EXPECT_NE(c.skipped.find("mtllib naming several files"), std::string::npos) << c.skipped;
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

// Found by fuzz_obj_differential (1.27M executions): -0e500000 is exactly -0, which we read without a warning;
// tinyobjloader multiplies by pow(10, 500000) and reads nan. Not compared, and our value is the exact one.
TEST(ObjDifferential, HugeExponentOnAnExactValueIsNotCompared) {
    const std::string text = "v -0.5 -0e500000 0.5\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const MeshData ours = load_obj_from_string(text, "fuzz.obj", test::temp_dir("obj_differential_exponent"));
    ASSERT_EQ(ours.vertices.size(), 3u);
    EXPECT_EQ(ours.vertices[0].position.y, 0.0f);
    EXPECT_TRUE(std::signbit(ours.vertices[0].position.y));
    const test::OracleComparison c =
        test::compare_with_tinyobj(text, test::temp_dir("obj_differential_exponent"), ours);
    EXPECT_FALSE(c.compared);
    EXPECT_NE(c.skipped.find("exponent beyond double's range"), std::string::npos) << c.skipped;
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

// Found by fuzz_obj_differential: "usemtl2 white" is an unknown statement to us (the red faces stay red) and usemtl
// to tinyobjloader; our warnings name only the first few unknown keywords, so the oracle looks for it in the text.
TEST(ObjDifferential, GluedKeywordBehindOtherUnknownStatementsIsNotCompared) {
    const auto dir = test::temp_dir("obj_differential_glued");
    test::write_file(dir / "m.mtl", "newmtl red\nKd 1 0 0\n");
    std::string text = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\n";
    for (int i = 0; i < 20; ++i) text += "foo" + std::to_string(i) + "\n";
    text += "usemtl2 white\nf 1 2 3\n";
    const MeshData ours = load_obj_from_string(text, "fuzz.obj", dir);
    for (const Diagnostic& d : ours.diagnostics.items())  // the case the fuzzer found: no warning names it
        EXPECT_EQ(d.message.find("usemtl2"), std::string::npos) << d.message;
    ASSERT_EQ(ours.sets.size(), 1u);
    EXPECT_EQ(ours.materials[ours.sets[0].material].name, "red");
    const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
    EXPECT_FALSE(c.compared);
    EXPECT_NE(c.skipped.find("keyword glued"), std::string::npos) << c.skipped;
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

// Found by fuzz_obj_differential (498k executions): "newmtl  aaa" with two blanks is material "aaa" to us, so
// "usemtl  aaa" binds it; tinyobjloader names it " aaa" and leaves the face without a material. Not compared.
TEST(ObjDifferential, NewmtlWithExtraBlanksIsNotCompared) {
    const auto dir = test::temp_dir("obj_differential_newmtl_blanks");
    test::write_file(dir / "m.mtl", "newmtl  aaa\nKd 1 0 0\n");
    const std::string text = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl  aaa\nf 1 2 3\n";
    const MeshData ours = load_obj_from_string(text, "fuzz.obj", dir);
    ASSERT_EQ(ours.sets.size(), 1u);
    EXPECT_EQ(ours.materials[ours.sets[0].material].name, "aaa");
    EXPECT_EQ(ours.materials[ours.sets[0].material].diffuse, glm::vec3(1, 0, 0));
    const test::OracleComparison c = test::compare_with_tinyobj(text, dir, ours);
    EXPECT_FALSE(c.compared);
    EXPECT_NE(c.skipped.find("newmtl with more than one blank"), std::string::npos) << c.skipped;
    for (const auto& m : c.mismatches) ADD_FAILURE() << m;
}

// A wavy grid with uvs and normals, four materials in stripes, quads and triangles, relative indices in part.
TEST(ObjDifferential, GeneratedGrid) {
    const auto dir = test::temp_dir("obj_differential_grid");
    test::write_file(dir / "grid.mtl",
                     "newmtl a\nKd 1 0 0\nNs 10\nnewmtl b\nKd 0 1 0\nd 0.5\nnewmtl c\nKs 1 1 1\nnewmtl d\nTr 0.25\n");
    const int n = 60;
    std::ostringstream s;
    s << "mtllib grid.mtl\n";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = i * 0.1, y = j * 0.1;
            s << "v " << x << " " << y << " " << 0.2 * std::sin(x) * std::cos(y) << "\n";
            s << "vt " << double(i) / n << " " << double(j) / n << "\n";
            s << "vn " << -0.2 * std::cos(x) * std::cos(y) << " " << 0.2 * std::sin(x) * std::sin(y) << " 1\n";
        }
    for (int j = 0; j < n; ++j) {
        s << "usemtl "
          << "abcd"[j % 4] << "\n";
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            if ((i + j) % 3 == 0)
                s << "f " << a << "/" << a << "/" << a << " " << b << "/" << b << "/" << b << " " << c << "/" << c
                  << "/" << c << "\nf " << a << "/" << a << "/" << a << " " << c << "/" << c << "/" << c << " " << d
                  << "/" << d << "/" << d << "\n";
            else
                s << "f " << a << "/" << a << "/" << a << " " << b << "/" << b << "/" << b << " " << c << "/" << c
                  << "/" << c << " " << d << "/" << d << "/" << d << "\n";
        }
    }
    expect_agreement("grid.obj", s.str(), dir, true);
}

}  // namespace
}  // namespace lucerna
