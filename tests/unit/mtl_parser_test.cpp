// MTL statements and texture options, on generated text.
#include "assets/mtl_parser.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.hpp"

namespace lucerna {
namespace {

struct Parsed {
    std::vector<Material> materials;
    Diagnostics diagnostics;
};

Parsed parse(const std::string& text, const std::filesystem::path& base = "/base") {
    Parsed p;
    std::istringstream in(text);
    p.materials = parse_mtl(in, "test.mtl", base, p.diagnostics);
    return p;
}

// The error a malformed MTL text throws with the strict option (fails the test if none). Without it the same text
// parses, with that message as its first warning.
Error parse_error(const std::string& text) {
    Parsed forgiving = parse(text);
    const Diagnostic* w = forgiving.diagnostics.first_warning();
    EXPECT_TRUE(w) << "no warning for: " << text;
    try {
        Diagnostics d;
        std::istringstream in(text);
        MtlOptions strict;
        strict.strict = true;
        parse_mtl(in, "test.mtl", "/base", d, strict);
    } catch (const Error& e) {
        if (w) {
            EXPECT_EQ(std::string(e.what()), Error::format(w->file, w->line, w->message));
        }
        return e;
    }
    ADD_FAILURE() << "no error for: " << text;
    return Error("none");
}

TEST(MtlParser, ScalarAndColourStatements) {
    const auto p = parse(
        "# comment\n"
        "newmtl Steel\n"
        "Ns 96.078431\n"
        "Ka 0.1 0.2 0.3\n"
        "Kd 0.640000 0.500000 0.250000\n"
        "Ks 0.5 0.5 0.5\n"
        "Ke 1 0.5 0\n"
        "Ni 1.45\n"
        "d 0.75\n"
        "illum 2\n");
    ASSERT_EQ(p.materials.size(), 1u);
    const Material& m = p.materials[0];
    EXPECT_EQ(m.name, "Steel");
    EXPECT_FLOAT_EQ(m.shininess, 96.078431f);
    EXPECT_EQ(m.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m.diffuse, glm::vec3(0.64f, 0.5f, 0.25f));
    EXPECT_EQ(m.specular, glm::vec3(0.5f));
    EXPECT_EQ(m.emission, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(m.ior, 1.45f);
    EXPECT_FLOAT_EQ(m.opacity, 0.75f);
    EXPECT_TRUE(m.transparent());
    EXPECT_EQ(m.illum, 2);
    EXPECT_EQ(m.file, "test.mtl");
    EXPECT_EQ(m.line, 2);
    EXPECT_TRUE(p.diagnostics.empty()) << p.diagnostics.items()[0].text();
}

TEST(MtlParser, TrIsOneMinusOpacity) {
    const auto p = parse("newmtl a\nTr 0.25\n");
    EXPECT_FLOAT_EQ(p.materials[0].opacity, 0.75f);
    const auto q = parse("newmtl a\nTr 0\n");
    EXPECT_FLOAT_EQ(q.materials[0].opacity, 1.0f);
    EXPECT_FALSE(q.materials[0].transparent());
}

TEST(MtlParser, DissolveZeroAndHaloAndRange) {
    const auto p = parse("newmtl a\nd 0\nnewmtl b\nd -halo 0.5\nnewmtl c\nd 1.5\n");
    EXPECT_FLOAT_EQ(p.materials[0].opacity, 0.0f);
    EXPECT_TRUE(p.diagnostics.contains("fully transparent"));
    EXPECT_FLOAT_EQ(p.materials[1].opacity, 0.5f);
    EXPECT_FLOAT_EQ(p.materials[2].opacity, 1.0f);
    EXPECT_TRUE(p.diagnostics.contains("clamped"));
}

TEST(MtlParser, SingleValueColourIsGrey) {
    const auto p = parse("newmtl a\nKd 0.3\n");
    EXPECT_EQ(p.materials[0].diffuse, glm::vec3(0.3f));
}

TEST(MtlParser, TrailingCommentAfterNumbers) {
    const auto p = parse("newmtl a\nKd 1 0 0 # red\nNs 10 # shiny\n");
    EXPECT_EQ(p.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(p.materials[0].shininess, 10.0f);
}

TEST(MtlParser, EveryTextureSlot) {
    const auto p = parse(
        "newmtl a\nKd 1 1 1\nKs 1 1 1\n"
        "map_Kd diffuse.png\nmap_Ks spec.png\nmap_d alpha.png\nmap_Ka refl.png\nmap_Bump normal.png\n");
    const Material& m = p.materials[0];
    ASSERT_TRUE(m.diffuse_map && m.specular_map && m.alpha_map && m.ambient_map && m.normal_map);
    EXPECT_EQ(m.diffuse_map->name, "diffuse.png");
    EXPECT_EQ(m.diffuse_map->path, "/base/diffuse.png");
    EXPECT_EQ(m.diffuse_map->line, 4);
    EXPECT_EQ(m.specular_map->name, "spec.png");
    EXPECT_EQ(m.alpha_map->name, "alpha.png");
    EXPECT_EQ(m.ambient_map->name, "refl.png");
    EXPECT_EQ(m.normal_map->name, "normal.png");
}

TEST(MtlParser, AllBumpSpellingsGoToTheNormalMap) {
    for (const char* keyword : {"map_Bump", "map_bump", "bump", "norm", "MAP_BUMP"}) {
        const auto p = parse(std::string("newmtl a\n") + keyword + " n.png\n");
        ASSERT_TRUE(p.materials[0].normal_map) << keyword;
        EXPECT_EQ(p.materials[0].normal_map->name, "n.png") << keyword;
        EXPECT_TRUE(p.diagnostics.empty()) << keyword;
    }
}

TEST(MtlParser, ScaleOffsetBumpClampImfchan) {
    const auto p = parse(
        "newmtl a\n"
        "map_Kd -s 2 3 1 -o 0.25 0.5 0 -clamp on wood.png\n"
        "map_Bump -bm 0.5 -imfchan l -clamp off n.png\n");
    const Material& m = p.materials[0];
    EXPECT_EQ(m.diffuse_map->scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.diffuse_map->offset, glm::vec2(0.25f, 0.5f));
    EXPECT_TRUE(m.diffuse_map->clamp);
    EXPECT_EQ(m.diffuse_map->name, "wood.png");
    EXPECT_FLOAT_EQ(m.normal_map->bump_multiplier, 0.5f);
    EXPECT_EQ(m.normal_map->imfchan, "l");
    EXPECT_FALSE(m.normal_map->clamp);
    EXPECT_EQ(m.uv_scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.uv_offset, glm::vec2(0.25f, 0.5f));
    EXPECT_FLOAT_EQ(m.normal_factor, 0.5f);
}

TEST(MtlParser, OptionalScaleComponentsDefaultToOne) {
    const auto p = parse("newmtl a\nmap_Kd -s 4 t.png\nmap_Ks -o 0.5 s.png\n");
    EXPECT_EQ(p.materials[0].diffuse_map->scale, glm::vec2(4.0f, 1.0f));
    EXPECT_EQ(p.materials[0].diffuse_map->name, "t.png");
    EXPECT_EQ(p.materials[0].specular_map->offset, glm::vec2(0.5f, 0.0f));
}

TEST(MtlParser, UvScaleFallsBackToTheNormalMap) {
    const auto p = parse("newmtl a\nmap_Bump -s 8 8 n.png\n");
    EXPECT_EQ(p.materials[0].uv_scale, glm::vec2(8.0f));
    const auto q = parse("newmtl a\nmap_Bump -s 8 8 n.png\nmap_Kd -s 2 2 d.png\n");
    EXPECT_EQ(q.materials[0].uv_scale, glm::vec2(2.0f));
}

TEST(MtlParser, IgnoredOptionsAreParsedAndSkipped) {
    const auto p = parse(
        "newmtl a\n"
        "map_Kd -blendu on -blendv off -mm 0.1 0.9 -t 1 1 1 -texres 512 -boost 2 -cc on -type sphere "
        "-colorspace sRGB tex.png\n");
    EXPECT_EQ(p.materials[0].diffuse_map->name, "tex.png");
    EXPECT_TRUE(p.diagnostics.empty());
}

TEST(MtlParser, OptionsAfterTheFileName) {
    const auto p = parse("newmtl a\nmap_bump -imfchan r bump.jpg -bm 1.5\n");
    const TextureMap& n = *p.materials[0].normal_map;
    EXPECT_EQ(n.name, "bump.jpg");
    EXPECT_EQ(n.imfchan, "r");
    EXPECT_FLOAT_EQ(n.bump_multiplier, 1.5f);
    EXPECT_FLOAT_EQ(p.materials[0].normal_factor, 1.5f);
}

TEST(MtlParser, BlenderBumpMultiplierNeverJoinsThePath) {
    for (const char* line : {"map_Bump -bm 1.000000 normal map.png", "map_Bump normal map.png -bm 1.000000"}) {
        const auto p = parse(std::string("newmtl a\n") + line + "\n");
        EXPECT_EQ(p.materials[0].normal_map->name, "normal map.png") << line;
        EXPECT_EQ(p.materials[0].normal_map->path, "/base/normal map.png") << line;
        EXPECT_FLOAT_EQ(p.materials[0].normal_map->bump_multiplier, 1.0f) << line;
    }
}

TEST(MtlParser, FileNamesKeepTheirSpaces) {
    const auto p = parse("newmtl a\nmap_Kd   my  texture file.png  \n");
    EXPECT_EQ(p.materials[0].diffuse_map->name, "my  texture file.png");
}

TEST(MtlParser, BackslashesBecomeSlashes) {
    const auto p = parse("newmtl a\nmap_Kd textures\\wood\\oak.png\n");
    EXPECT_EQ(p.materials[0].diffuse_map->name, "textures/wood/oak.png");
    EXPECT_EQ(p.materials[0].diffuse_map->path, "/base/textures/wood/oak.png");
}

TEST(MtlParser, PathsResolveAgainstTheMtlFolder) {
    const auto p = parse("newmtl a\nmap_Kd ../tex/a.png\nmap_Ks /abs/s.png\n", "/models/car");
    EXPECT_EQ(p.materials[0].diffuse_map->path, "/models/tex/a.png");
    EXPECT_EQ(p.materials[0].specular_map->path, "/abs/s.png");
}

TEST(MtlParser, TextureStatementFunctionDirectly) {
    const TextureMap t = parse_texture_statement("-s 2 2 1 bricks.tga -bm 0.5", "x.mtl", 7, "/m");
    EXPECT_EQ(t.name, "bricks.tga");
    EXPECT_EQ(t.path, "/m/bricks.tga");
    EXPECT_EQ(t.scale, glm::vec2(2.0f));
    EXPECT_FLOAT_EQ(t.bump_multiplier, 0.5f);
    EXPECT_EQ(t.line, 7);
    EXPECT_TRUE(parse_texture_statement("-bm 2", "x.mtl", 1, "/m").name.empty());
}

TEST(MtlParser, UnknownTextureOptionIsWarnedAndSkipped) {
    Diagnostics d;
    const TextureMap t = parse_texture_statement("-foo tex.png", "x.mtl", 3, "/m", d);
    EXPECT_EQ(t.name, "tex.png");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].line, 3);
    EXPECT_TRUE(d.contains("-foo"));
}

TEST(MtlParser, UnknownAndUnsupportedStatementsWarnWithTheirLine) {
    const auto p = parse("newmtl a\nPr 0.5\nPm 0.1\nfoo bar\nPr 0.7\naniso 0.3\nmap_Pr r.png\n");
    ASSERT_EQ(p.materials.size(), 1u);
    ASSERT_EQ(p.diagnostics.size(), 5u);
    const auto& w = p.diagnostics.items();
    EXPECT_EQ(w[0].file, "test.mtl");
    EXPECT_EQ(w[0].line, 2);
    EXPECT_NE(w[0].message.find("'Pr'"), std::string::npos);
    EXPECT_NE(w[0].message.find("2 statements"), std::string::npos);
    EXPECT_EQ(w[1].line, 3);
    EXPECT_EQ(w[2].line, 4);
    EXPECT_NE(w[2].message.find("unknown statement 'foo'"), std::string::npos);
    EXPECT_EQ(w[3].line, 6);
    EXPECT_EQ(w[4].line, 7);
}

TEST(MtlParser, StatementsBeforeNewmtlAreWarned) {
    const auto p = parse("Kd 1 1 1\nnewmtl a\n");
    EXPECT_EQ(p.materials.size(), 1u);
    EXPECT_TRUE(p.diagnostics.contains("before the first newmtl"));
}

// Changed by issue 10: these are warnings (statement skipped) unless the strict option is given.
TEST(MtlParser, MalformedNumbersThrowWithFileAndLineWhenStrict) {
    Error e = parse_error("newmtl a\nKs 1 1 1\nKd 1 x 1\n");
    EXPECT_EQ(e.file(), "test.mtl");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("test.mtl:3:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos);

    EXPECT_EQ(parse_error("newmtl a\nNs nan\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nd 1e99\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nKd 1 1\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nillum 2.5\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nNs\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\n\nmap_Kd -bm abc t.png\n").line(), 3);
    EXPECT_EQ(parse_error("newmtl a\nmap_Kd -s\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nmap_Kd -clamp maybe t.png\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl a\nmap_Kd -imfchan q t.png\n").line(), 2);
    EXPECT_EQ(parse_error("newmtl\n").line(), 1);
}

TEST(MtlParser, MapMultipliedByZeroColourIsWarned) {
    const auto p =
        parse("newmtl a\nKd 0 0 0\nKs 0 0 0\nmap_Kd d.png\nmap_Ks s.png\nnewmtl b\nKd 1 1 1\nmap_Kd d.png\n");
    ASSERT_EQ(p.diagnostics.size(), 2u);
    EXPECT_EQ(p.diagnostics.items()[0].line, 4);
    EXPECT_NE(p.diagnostics.items()[0].message.find("multiplied by a zero colour"), std::string::npos);
    EXPECT_NE(p.diagnostics.items()[0].message.find("map_Kd"), std::string::npos);
    EXPECT_EQ(p.diagnostics.items()[1].line, 5);
    EXPECT_NE(p.diagnostics.items()[1].message.find("map_Ks"), std::string::npos);
}

TEST(MtlParser, LeadingSpacesAndIndentation) {
    const auto p = parse("newmtl  aaa\n  Kd 1 0 0\n\t newmtl bbb\n");
    ASSERT_EQ(p.materials.size(), 2u);
    EXPECT_EQ(p.materials[0].name, "aaa");
    EXPECT_EQ(p.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(p.materials[1].name, "bbb");
}

TEST(MtlParser, LineNumbersWithCrLfAndLoneCr) {
    const auto p = parse("newmtl a\r\nKd 1 1 1\r\n\r\nPr 1\rfoo\n");
    ASSERT_EQ(p.diagnostics.size(), 2u);
    EXPECT_EQ(p.diagnostics.items()[0].line, 4);
    EXPECT_EQ(p.diagnostics.items()[1].line, 5);
    EXPECT_EQ(p.materials[0].diffuse, glm::vec3(1.0f));
}

TEST(MtlParser, MapWithoutFileNameIsWarned) {
    const auto p = parse("newmtl a\nmap_Kd -s 2 2\n");
    EXPECT_FALSE(p.materials[0].diffuse_map);
    EXPECT_TRUE(p.diagnostics.contains("without a file name"));
}

TEST(MtlParser, SecondMapInTheSameSlotReplacesTheFirst) {
    const auto p = parse("newmtl a\nmap_Bump a.png\nnorm b.png\n");
    EXPECT_EQ(p.materials[0].normal_map->name, "b.png");
    EXPECT_TRUE(p.diagnostics.contains("replaces"));
}

TEST(MtlParser, MalformedValueKeepsThePreviousOne) {
    const auto p = parse("newmtl a\nKd 0.5 0.5 0.5\nKd 1 x 1\nNs 10\nNs nan\n");
    EXPECT_EQ(p.materials[0].diffuse, glm::vec3(0.5f));
    EXPECT_FLOAT_EQ(p.materials[0].shininess, 10.0f);
    EXPECT_EQ(p.diagnostics.size(), 2u);
}

TEST(MtlParser, DissolveWinsOverTrInEitherOrder) {
    for (const char* text : {"newmtl a\nd 0.25\nTr 0.1\n", "newmtl a\nTr 0.1\nd 0.25\n"}) {
        const auto p = parse(text);
        EXPECT_FLOAT_EQ(p.materials[0].opacity, 0.25f) << text;
    }
    // A later material starts without a d again.
    EXPECT_FLOAT_EQ(parse("newmtl a\nd 0.5\nnewmtl b\nTr 0.1\n").materials[1].opacity, 0.9f);
}

TEST(MtlParser, NsZeroWithSpecularIsAnInfoNote) {
    const auto p = parse("newmtl a\nKs 0.5 0.5 0.5\nNs 0\nnewmtl b\nNs 0\n");
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics.items()[0].severity, Severity::Info);
    EXPECT_EQ(p.diagnostics.items()[0].line, 3);
    EXPECT_EQ(p.diagnostics.first_warning(), nullptr);
    MtlOptions strict;
    strict.strict = true;
    Diagnostics d;
    std::istringstream in("newmtl a\nKs 0.5 0.5 0.5\nNs 0\n");
    EXPECT_NO_THROW(parse_mtl(in, "test.mtl", "/base", d, strict));
}

TEST(MtlParser, SrgbColoursAreConvertedToLinear) {
    Diagnostics d;
    std::istringstream in("newmtl a\nKd 0.5 0 1\nKs 0.04 0.04 0.04\nKa 0.2\nKe 0.5 0.5 0.5\n");
    MtlOptions srgb;
    srgb.colors = MtlColors::Srgb;
    const auto m = parse_mtl(in, "test.mtl", "/base", d, srgb);
    EXPECT_NEAR(m[0].diffuse.r, 0.21404f, 1e-4f);  // the sRGB transfer function at 0.5
    EXPECT_EQ(m[0].diffuse.g, 0.0f);
    EXPECT_NEAR(m[0].diffuse.b, 1.0f, 1e-6f);
    EXPECT_NEAR(m[0].specular.r, 0.04f / 12.92f, 1e-6f);  // the linear segment
    EXPECT_NEAR(m[0].ambient.g, 0.0331048f, 1e-5f);
    EXPECT_EQ(m[0].emission, glm::vec3(0.5f));  // Ke is left alone
    EXPECT_STREQ(to_string(MtlColors::Srgb), "srgb");
}

TEST(MtlParser, EmptyInputGivesNoMaterials) {
    EXPECT_TRUE(parse("").materials.empty());
    EXPECT_TRUE(parse("# only a comment\n\n").materials.empty());
}

}  // namespace
}  // namespace lucerna
