// Image loading on generated TGA/PNG files (orientation, RLE, corrupt data) and bump map classification.
#include "assets/image_io.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

#include "support/test_support.hpp"

namespace lucerna {
namespace {

using Rgba = std::array<std::uint8_t, 4>;
const Rgba kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 128}, kBlue{0, 0, 255, 64}, kWhite{255, 255, 255, 0};

std::vector<std::uint8_t> tga_header(std::uint8_t type, int w, int h, int bpp, std::uint8_t descriptor) {
    std::vector<std::uint8_t> v(18, 0);
    v[2] = type;
    v[12] = std::uint8_t(w & 255);
    v[13] = std::uint8_t(w >> 8);
    v[14] = std::uint8_t(h & 255);
    v[15] = std::uint8_t(h >> 8);
    v[16] = std::uint8_t(bpp);
    v[17] = descriptor;
    return v;
}

void put_pixel(std::vector<std::uint8_t>& v, const Rgba& c, int bpp) {
    v.insert(v.end(), {c[2], c[1], c[0]});  // TGA stores BGR(A)
    if (bpp == 32) v.push_back(c[3]);
}

void save(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

Rgba pixel(const Image& im, int x, int y) {
    const std::uint8_t* p = im.at(x, y);
    return {p[0], p[1], p[2], p[3]};
}

// 2x2 pixels in file order: red, green, blue, white.
std::vector<std::uint8_t> raw_tga(int bpp, bool top_left) {
    auto v = tga_header(2, 2, 2, bpp, std::uint8_t((bpp == 32 ? 8 : 0) | (top_left ? 0x20 : 0)));
    for (const Rgba& c : {kRed, kGreen, kBlue, kWhite}) put_pixel(v, c, bpp);
    return v;
}

std::vector<std::uint8_t> rle_tga(int bpp) {
    // 4x2: a run of 3 red, then a raw packet of green, blue, white, white... as 1 run + 2 raw packets.
    auto v = tga_header(10, 4, 2, bpp, bpp == 32 ? 8 : 0);
    v.push_back(0x80 | 2);  // run of 3
    put_pixel(v, kRed, bpp);
    v.push_back(4);  // raw packet of 5
    for (const Rgba& c : {kGreen, kBlue, kWhite, kRed, kGreen}) put_pixel(v, c, bpp);
    return v;
}

Rgba opaque(Rgba c, int bpp) {
    if (bpp == 24) c[3] = 255;
    return c;
}

TEST(ImageIo, UncompressedTgaBottomLeftOriginComesOutBottomRowFirst) {
    const auto dir = test::temp_dir("image_raw");
    for (int bpp : {24, 32}) {
        save(dir / "a.tga", raw_tga(bpp, false));
        Diagnostics d;
        auto im = load_image((dir / "a.tga").string(), d);
        ASSERT_TRUE(im) << bpp;
        EXPECT_EQ(im->width, 2);
        EXPECT_EQ(im->channels, 4);
        // First pixel in the file is the bottom-left one.
        EXPECT_EQ(pixel(*im, 0, 0), opaque(kRed, bpp));
        EXPECT_EQ(pixel(*im, 1, 0), opaque(kGreen, bpp));
        EXPECT_EQ(pixel(*im, 0, 1), opaque(kBlue, bpp));
        EXPECT_EQ(pixel(*im, 1, 1), opaque(kWhite, bpp));
        EXPECT_TRUE(d.empty());
    }
}

TEST(ImageIo, TopLeftOriginBitIsHonoured) {
    const auto dir = test::temp_dir("image_top");
    save(dir / "a.tga", raw_tga(32, true));
    Diagnostics d;
    auto im = load_image((dir / "a.tga").string(), d);
    ASSERT_TRUE(im);
    EXPECT_EQ(pixel(*im, 0, 1), kRed);  // first in the file = top-left
    EXPECT_EQ(pixel(*im, 0, 0), kBlue);
}

TEST(ImageIo, RleTga) {
    const auto dir = test::temp_dir("image_rle");
    for (int bpp : {24, 32}) {
        save(dir / "r.tga", rle_tga(bpp));
        Diagnostics d;
        auto im = load_image((dir / "r.tga").string(), d);
        ASSERT_TRUE(im) << bpp;
        EXPECT_EQ(pixel(*im, 0, 0), opaque(kRed, bpp));
        EXPECT_EQ(pixel(*im, 2, 0), opaque(kRed, bpp));
        EXPECT_EQ(pixel(*im, 3, 0), opaque(kGreen, bpp));
        EXPECT_EQ(pixel(*im, 0, 1), opaque(kBlue, bpp));
        EXPECT_EQ(pixel(*im, 3, 1), opaque(kGreen, bpp));
    }
}

TEST(ImageIo, PngRoundTripKeepsOrientation) {
    const auto dir = test::temp_dir("image_png");
    Image src(3, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            std::uint8_t* p = src.at(x, y);
            p[0] = std::uint8_t(x * 100);
            p[1] = std::uint8_t(y * 200);
            p[2] = 7;
            p[3] = 255;
        }
    write_png((dir / "a.png").string(), src);
    Diagnostics d;
    auto im = load_image((dir / "a.png").string(), d);
    ASSERT_TRUE(im);
    EXPECT_EQ(im->pixels, src.pixels);
}

TEST(ImageIo, MissingCorruptAndTruncatedFilesWarnAndReturnNothing) {
    const auto dir = test::temp_dir("image_bad");
    Diagnostics d;
    EXPECT_FALSE(load_image((dir / "missing.png").string(), d));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].file, (dir / "missing.png").string());
    EXPECT_TRUE(d.contains("not found"));

    auto truncated = raw_tga(24, false);
    truncated.pop_back();
    save(dir / "short.tga", truncated);
    auto rle = rle_tga(32);
    rle.resize(rle.size() - 4);
    save(dir / "short_rle.tga", rle);
    auto bad_type = raw_tga(24, false);
    bad_type[2] = 99;
    save(dir / "type.tga", bad_type);
    save(dir / "garbage.png", {1, 2, 3, 4, 5, 6, 7, 8, 9});
    save(dir / "empty.jpg", {});
    for (const char* name : {"short.tga", "short_rle.tga", "type.tga", "garbage.png", "empty.jpg"}) {
        Diagnostics w;
        EXPECT_FALSE(load_image((dir / name).string(), w)) << name;
        ASSERT_EQ(w.size(), 1u) << name;
        EXPECT_EQ(w.items()[0].file, (dir / name).string());
    }
    Diagnostics folder;
    EXPECT_FALSE(load_image(dir.string(), folder));
    EXPECT_EQ(folder.size(), 1u);
}

Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image im(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = im.at(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    return im;
}

TEST(BumpClassification, NormalMapsAreMostlyBlue) {
    EXPECT_EQ(classify_bump_image(solid(8, 8, 128, 128, 255)), BumpKind::NormalMap);
    EXPECT_EQ(classify_bump_image(solid(8, 8, 188, 188, 255)), BumpKind::NormalMap);  // sRGB-encoded flat normal
    Image bumpy = solid(64, 64, 128, 128, 255);
    for (int x = 0; x < 64; x += 2) bumpy.at(x, 3)[0] = 200;
    EXPECT_EQ(classify_bump_image(bumpy), BumpKind::NormalMap);
}

TEST(BumpClassification, GreyImagesAreHeightMaps) {
    EXPECT_EQ(classify_bump_image(solid(8, 8, 128, 128, 128)), BumpKind::HeightMap);
    EXPECT_EQ(classify_bump_image(solid(8, 8, 250, 250, 250)), BumpKind::HeightMap);
    Image gradient(256, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 256; ++x) {
            std::uint8_t* p = gradient.at(x, y);
            p[0] = p[1] = p[2] = std::uint8_t(x);
            p[3] = 255;
        }
    EXPECT_EQ(classify_bump_image(gradient), BumpKind::HeightMap);
    EXPECT_EQ(classify_bump_image(solid(8, 8, 0, 0, 255)), BumpKind::HeightMap);  // pure blue is no normal map
    Image one_channel(4, 4, 1);
    EXPECT_EQ(classify_bump_image(one_channel), BumpKind::HeightMap);
    EXPECT_EQ(classify_bump_image(Image()), BumpKind::Unknown);
}

TEST(Placeholder, IsAMagentaBlackChecker) {
    const Image p = placeholder_image();
    EXPECT_EQ(p.width, 64);
    EXPECT_EQ(p.height, 64);
    EXPECT_EQ(p.channels, 4);
    EXPECT_EQ(pixel(p, 0, 0), (Rgba{255, 0, 255, 255}));
    EXPECT_EQ(pixel(p, 8, 0), (Rgba{0, 0, 0, 255}));
    EXPECT_EQ(pixel(p, 8, 8), (Rgba{255, 0, 255, 255}));
}

}  // namespace
}  // namespace lucerna
