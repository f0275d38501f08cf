// Real TGA files: Sponza's uncompressed 24/32-bit bottom-left textures and the LearnOpenGL bricks (RLE). Pixels are
// checked against the file's own bytes, so orientation is tested independently of stb_image.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "assets/image_io.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct TgaHeader {
    int type, width, height, bpp, descriptor, data_offset;
};

TgaHeader header(const std::vector<std::uint8_t>& d) {
    return {d[2], d[12] | d[13] << 8, d[14] | d[15] << 8, d[16], d[17], 18 + d[0]};
}

// Pixel i in file order of an uncompressed TGA, as RGBA.
std::array<int, 4> file_pixel(const std::vector<std::uint8_t>& d, const TgaHeader& h, std::size_t i) {
    const std::size_t bytes = std::size_t(h.bpp) / 8, p = std::size_t(h.data_offset) + i * bytes;
    return {d[p + 2], d[p + 1], d[p], bytes == 4 ? d[p + 3] : 255};
}

std::array<int, 4> image_pixel(const Image& im, int x, int y) {
    const std::uint8_t* p = im.at(x, y);
    return {p[0], p[1], p[2], p[3]};
}

TEST(SponzaTga, UncompressedBottomLeftTexturesLoadRightWayUp) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "sponza_tga";
    int seen24 = 0, seen32 = 0;
    for (const char* name : {"chain_texture.tga", "chain_texture_ddn.tga", "sponza_floor_a_ddn.tga",
                             "sponza_floor_a_diff.tga", "sponza_thorn_ddn.tga", "sponza_thorn_diff.tga"}) {
        SCOPED_TRACE(name);
        const auto bytes = read_bytes(dir / name);
        const TgaHeader h = header(bytes);
        EXPECT_EQ(h.type, 2);               // uncompressed true-colour
        EXPECT_EQ(h.descriptor & 0x20, 0);  // bottom-left origin
        (h.bpp == 24 ? seen24 : seen32)++;

        Diagnostics d;
        const auto im = load_image((dir / name).string(), d);
        ASSERT_TRUE(im);
        ASSERT_EQ(im->width, h.width);
        ASSERT_EQ(im->height, h.height);
        // File order starts at the bottom-left, which is our row 0; it ends at the top-right.
        const std::size_t last = std::size_t(h.width) * h.height - 1;
        EXPECT_EQ(image_pixel(*im, 0, 0), file_pixel(bytes, h, 0));
        EXPECT_EQ(image_pixel(*im, h.width - 1, 0), file_pixel(bytes, h, std::size_t(h.width) - 1));
        EXPECT_EQ(image_pixel(*im, 0, h.height - 1), file_pixel(bytes, h, last + 1 - std::size_t(h.width)));
        EXPECT_EQ(image_pixel(*im, h.width - 1, h.height - 1), file_pixel(bytes, h, last));
        EXPECT_EQ(image_pixel(*im, 17, 5), file_pixel(bytes, h, std::size_t(5) * h.width + 17));
    }
    EXPECT_GT(seen24, 0);
    EXPECT_GT(seen32, 0);
}

TEST(SponzaTga, AlphaOfTheFoliageSurvives) {
    LUCERNA_REQUIRE_ASSETS();
    Diagnostics d;
    const auto thorn = load_image((test::assets_or_empty() / "sponza_tga/sponza_thorn_diff.tga").string(), d);
    ASSERT_TRUE(thorn);
    int transparent = 0, opaque = 0;
    for (std::size_t i = 3; i < thorn->pixels.size(); i += 4) (thorn->pixels[i] < 128 ? transparent : opaque)++;
    EXPECT_GT(transparent, 1000);
    EXPECT_GT(opaque, 1000);
}

TEST(SponzaTga, NormalMapsClassify) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "sponza_tga";
    for (const char* name : {"chain_texture_ddn.tga", "sponza_floor_a_ddn.tga", "sponza_thorn_ddn.tga"}) {
        Diagnostics d;
        const auto im = load_image((dir / name).string(), d);
        ASSERT_TRUE(im) << name;
        EXPECT_EQ(classify_bump_image(*im), BumpKind::NormalMap) << name;
    }
    Diagnostics d;
    const auto floor = load_image((dir / "sponza_floor_a_diff.tga").string(), d);
    ASSERT_TRUE(floor);
    EXPECT_EQ(classify_bump_image(*floor), BumpKind::HeightMap);
}

TEST(Textures, BricksRleTgaMatchesTheJpgVersion) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "textures";
    EXPECT_EQ(header(read_bytes(dir / "bricks_diffuse.tga")).type, 10);  // RLE
    Diagnostics d;
    const auto tga = load_image((dir / "bricks_diffuse.tga").string(), d);
    const auto jpg = load_image((dir / "brickwall.jpg").string(), d);
    ASSERT_TRUE(tga && jpg);
    ASSERT_EQ(jpg->width, 2 * tga->width);
    double error = 0, flipped = 0;
    int n = 0;
    for (int y = 4; y < tga->height; y += 29)
        for (int x = 4; x < tga->width; x += 31)
            for (int c = 0; c < 3; ++c) {
                const double j = (jpg->at(2 * x, 2 * y)[c] + jpg->at(2 * x + 1, 2 * y + 1)[c]) / 2.0;
                error += std::abs(j - tga->at(x, y)[c]);
                flipped += std::abs(j - tga->at(x, tga->height - 1 - y)[c]);
                ++n;
            }
    EXPECT_LT(error / n, 12.0);
    EXPECT_GT(flipped / n, 2 * error / n);
}

TEST(Textures, BumpMapsClassify) {
    LUCERNA_REQUIRE_ASSETS();
    const auto dir = test::assets_or_empty() / "textures";
    for (const char* name : {"bricks_normal.tga", "brickwall_normal.jpg", "toy_box_normal.png"}) {
        Diagnostics d;
        const auto im = load_image((dir / name).string(), d);
        ASSERT_TRUE(im) << name;
        EXPECT_EQ(classify_bump_image(*im), BumpKind::NormalMap) << name;
    }
    for (const char* name : {"bricks_diffuse.tga", "container2_specular.png"}) {
        Diagnostics d;
        const auto im = load_image((dir / name).string(), d);
        ASSERT_TRUE(im) << name;
        EXPECT_EQ(classify_bump_image(*im), BumpKind::HeightMap) << name;
    }
}

TEST(Textures, WindowPngKeepsItsAlpha) {
    LUCERNA_REQUIRE_ASSETS();
    Diagnostics d;
    const auto im = load_image((test::assets_or_empty() / "textures/window.png").string(), d);
    ASSERT_TRUE(im);
    EXPECT_EQ(im->at(0, 0)[3], 0);  // transparent border, as the file has
}

}  // namespace
}  // namespace lucerna
