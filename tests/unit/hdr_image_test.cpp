// Radiance .hdr reading on files stbi_write_hdr makes (flat for widths under 8, run-length from 8 up) and on broken
// ones: each refusal is a warning naming the file, never a crash, a hang or a half-black map.
#include "assets/hdr_image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/image.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

// A w x h image of smooth, distinct values (0.05 .. ~20) so each texel's position is recognisable.
FloatImage gradient(int w, int h) {
    FloatImage image;
    image.width = w;
    image.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.rgb.insert(image.rgb.end(), {0.05f + 0.5f * float(x), 1.0f + 2.0f * float(y), 0.25f * float(x + y)});
    return image;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void save(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// The bytes of `image` written as a .hdr file.
std::vector<std::uint8_t> hdr_bytes(const FloatImage& image, const std::string& name) {
    const auto path = test::temp_dir("hdr_bytes") / name;
    write_hdr(path.string(), image);
    return read_bytes(path);
}

std::optional<FloatImage> load(const std::vector<std::uint8_t>& bytes, Diagnostics& d,
                               const std::string& name = "x.hdr") {
    return load_hdr_from_memory(bytes.data(), bytes.size(), name, d);
}

// RGBE keeps 8 bits of mantissa for the largest component; the others share its exponent.
void expect_close_rgbe(const FloatImage& a, const FloatImage& b) {
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec3 p = a.at(x, y), q = b.at(x, y);
            const float tolerance = std::max({p.r, p.g, p.b}) / 128.0f + 1e-6f;
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q[c], tolerance) << x << "," << y << " channel " << c;
        }
}

TEST(HdrImage, RoundTripFlatAndRunLength) {
    const auto dir = test::temp_dir("hdr_round_trip");
    for (int w : {5, 16, 40}) {  // 5: flat scanlines, 16 and 40: run-length
        const FloatImage src = gradient(w, 3);
        const auto path = (dir / ("g" + std::to_string(w) + ".hdr")).string();
        write_hdr(path, src);
        Diagnostics d;
        const auto im = load_hdr_image(path, d);
        ASSERT_TRUE(im) << w << ": " << (d.empty() ? "" : d.items()[0].text());
        EXPECT_TRUE(d.empty());
        expect_close_rgbe(src, *im);
    }
}

TEST(HdrImage, RunLengthRunsRoundTrip) {
    // Long constant stretches make stbi_write_hdr emit runs (not only literal dumps).
    FloatImage src;
    src.width = 300;
    src.height = 2;
    for (int i = 0; i < src.width * src.height; ++i) {
        const float v = i < 200 ? 3.0f : (i < 450 ? 0.5f : float(i % 7));
        src.rgb.insert(src.rgb.end(), {v, v * 0.5f, 0.25f});
    }
    Diagnostics d;
    const auto im = load(hdr_bytes(src, "runs.hdr"), d);
    ASSERT_TRUE(im);
    expect_close_rgbe(src, *im);
}

TEST(HdrImage, RowZeroIsTheFirstRowOfTheFile) {
    // A bright top row and a dark bottom row: the top one is written first ("-Y"), and comes back as row 0.
    FloatImage src;
    src.width = 4;
    src.height = 2;
    src.rgb.assign(4 * 3, 8.0f);
    src.rgb.insert(src.rgb.end(), 4 * 3, 0.5f);
    const auto bytes = hdr_bytes(src, "rows.hdr");
    const std::string text(bytes.begin(), bytes.end());
    const std::size_t resolution = text.find("-Y 2 +X 4\n");
    ASSERT_NE(resolution, std::string::npos);
    // The first pixel after the header is the top-left one: RGBE of 8 is (128, 128, 128, 132).
    const std::size_t first = resolution + 10;
    ASSERT_GE(bytes.size(), first + 4);
    EXPECT_EQ(bytes[first], 128);
    EXPECT_EQ(bytes[first + 3], 132);
    Diagnostics d;
    const auto im = load(bytes, d);
    ASSERT_TRUE(im);
    EXPECT_FLOAT_EQ(im->at(0, 0).r, 8.0f);
    EXPECT_FLOAT_EQ(im->at(3, 1).g, 0.5f);
}

TEST(HdrImage, MissingAndEmptyFiles) {
    const auto dir = test::temp_dir("hdr_missing");
    Diagnostics d;
    EXPECT_FALSE(load_hdr_image((dir / "nope.hdr").string(), d));
    EXPECT_TRUE(d.contains("nope.hdr"));
    EXPECT_TRUE(d.contains("not found"));

    save(dir / "empty.hdr", {});
    Diagnostics e;
    EXPECT_FALSE(load_hdr_image((dir / "empty.hdr").string(), e));
    EXPECT_TRUE(e.contains("empty.hdr"));
    EXPECT_TRUE(e.contains("empty"));

    Diagnostics f;
    EXPECT_FALSE(load_hdr_image(dir.string(), f));
    EXPECT_TRUE(f.contains("not a file"));
}

TEST(HdrImage, PngBytesNamedHdrAreRefused) {
    const auto dir = test::temp_dir("hdr_png");
    Image png(2, 2, 4);
    write_png((dir / "p.png").string(), png);
    save(dir / "p.hdr", read_bytes(dir / "p.png"));
    Diagnostics d;
    EXPECT_FALSE(load_hdr_image((dir / "p.hdr").string(), d));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_TRUE(d.contains("p.hdr"));
    EXPECT_TRUE(d.contains("not a Radiance .hdr file"));
}

// Every cut of the pixel data, flat (width 4) and run-length (width 16): stb_image alone returns these with stale
// bytes or zeros, or never returns (a run-length count read past the end is 0).
TEST(HdrImage, TruncatedFilesAreRefused) {
    for (int w : {4, 16}) {
        const auto bytes = hdr_bytes(gradient(w, 4), "t.hdr");
        const std::string text(bytes.begin(), bytes.end());
        const std::size_t pixels = text.find("+X " + std::to_string(w) + "\n") + 4 + (w >= 10 ? 2 : 1);
        ASSERT_LT(pixels, bytes.size());
        for (std::size_t cut = pixels; cut < bytes.size(); ++cut) {
            Diagnostics d;
            const std::vector<std::uint8_t> part(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut));
            EXPECT_FALSE(load(part, d, "cut.hdr"))
                << "width " << w << ", " << cut << " of " << bytes.size() << " bytes";
            EXPECT_TRUE(d.contains("truncated")) << cut;
            EXPECT_TRUE(d.contains("cut.hdr"));
        }
        Diagnostics whole;
        EXPECT_TRUE(load(bytes, whole)) << w;
    }
}

TEST(HdrImage, ZeroLengthRunIsRefused) {
    // stb_image would spin forever on a zero count in a run-length scanline.
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    bytes.insert(bytes.end(), {2, 2, 0, 8, 0, 0, 0, 0});
    Diagnostics d;
    EXPECT_FALSE(load(bytes, d));
    EXPECT_TRUE(d.contains("zero-length run"));
}

TEST(HdrImage, HeaderLineStartingWithNulEndsTheHeader) {
    // stb reads a header line as a C string: one starting with a NUL byte is the empty line that ends the header.
    // Found by fuzz_hdr in CI (a libFuzzer timeout): our scanline walk took the header to end at the next empty
    // line, here inside row 0's literal bytes, found flat pixels enough for the image after it and passed the file;
    // stb read run-length rows from the real start, ran out of data in row 60 and, reading zeros past the end as
    // zero-length counts, never returned. Read alike, the walk finds the file truncated.
    const std::string header = std::string("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n") + '\0' + "\n-Y 64 +X 16\n";
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    for (int row = 0; row < 61; ++row) {
        bytes.insert(bytes.end(), {2, 2, 0, 16});
        for (int channel = 0; channel < (row < 60 ? 4 : 1); ++channel) {
            bytes.push_back(16);  // a dump of 16 literal bytes
            if (row == 0 && channel == 0) {
                bytes.insert(bytes.end(), {'a', '\n', '\n', 'b', '\n'});  // "lines" where the header seemed to end
                bytes.insert(bytes.end(), 11, 100);
            } else {
                bytes.insert(bytes.end(), 16, 100);
            }
        }
    }
    Diagnostics d;
    EXPECT_FALSE(load(bytes, d));
    EXPECT_TRUE(d.contains("truncated")) << (d.empty() ? "" : d.items()[0].message);
}

TEST(HdrImage, RunLengthThenFlatScanlinesAreRefused) {
    // Row 0 run-length, row 1 flat: stb would restart at row 0 reading flat pixels, a shifted picture.
    auto bytes = hdr_bytes(gradient(8, 1), "one_row.hdr");
    const std::string text(bytes.begin(), bytes.end());
    bytes[text.find("-Y 1") + 3] = '2';
    for (int i = 0; i < 8; ++i) bytes.insert(bytes.end(), {100, 100, 100, 128});
    Diagnostics d;
    EXPECT_FALSE(load(bytes, d));
    EXPECT_TRUE(d.contains("mixes run-length and flat"));
}

TEST(HdrImage, HugeHeaderIsRefusedBeforeDecoding) {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8192 +X 16384\n";
    const std::vector<std::uint8_t> bytes(header.begin(), header.end());
    Diagnostics d;
    EXPECT_FALSE(load(bytes, d, "huge.hdr"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_TRUE(d.contains("huge.hdr"));
    EXPECT_TRUE(d.contains("16384x8192"));
    EXPECT_TRUE(d.contains(std::to_string(kMaxHdrPixels)));
    // A lower limit of the caller's is honoured and named.
    const auto small = hdr_bytes(gradient(16, 4), "small.hdr");
    Diagnostics e;
    EXPECT_FALSE(load_hdr_from_memory(small.data(), small.size(), "small.hdr", e, 32));
    EXPECT_TRUE(e.contains("16x4 (64 pixels) is over the limit of 32 pixels"));
}

TEST(HdrImage, ZeroSizedAndBadHeaders) {
    for (const std::string res : {"-Y 0 +X 16\n", "-Y 4 +X 0\n", "-Y -3 +X 16\n"}) {
        const std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + res;
        Diagnostics d;
        EXPECT_FALSE(load({text.begin(), text.end()}, d)) << res;
        EXPECT_TRUE(d.contains("is empty")) << res;
    }
    for (const std::string text :
         {"#?RADIANCE\n\n-Y 1 +X 1\nabcd", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 +X 1\nab"}) {
        Diagnostics d;
        EXPECT_FALSE(load({text.begin(), text.end()}, d));
        EXPECT_TRUE(d.contains("cannot read .hdr header"));
    }
}

TEST(HdrImage, InvalidTexelsAreCleared) {
    // RGBE cannot hold NaN, infinity or a sign, so the loader's clearing step is tested on its own.
    FloatImage im = gradient(3, 2);
    im.rgb[0] = std::numeric_limits<float>::quiet_NaN();
    im.rgb[1] = -1.0f;  // same texel: counted once
    im.rgb[7] = std::numeric_limits<float>::infinity();
    im.rgb[17] = -0.0f;  // not negative
    EXPECT_EQ(clear_invalid_texels(im), 2u);
    EXPECT_EQ(im.rgb[0], 0.0f);
    EXPECT_EQ(im.rgb[1], 0.0f);
    EXPECT_EQ(im.rgb[2], 0.0f);  // gradient's value at (0, 0)
    EXPECT_EQ(im.rgb[7], 0.0f);
    EXPECT_FLOAT_EQ(im.rgb[6], 1.05f);  // the rest of the texel stays
    for (float v : im.rgb) EXPECT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST(HdrImage, WriteRefusesNanAndKeepsNegativesOut) {
    const auto dir = test::temp_dir("hdr_write");
    FloatImage im = gradient(4, 2);
    im.rgb[4] = std::numeric_limits<float>::quiet_NaN();
    try {
        write_hdr((dir / "nan.hdr").string(), im);
        ADD_FAILURE() << "no throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("nan.hdr"), std::string::npos);
    }
    im.rgb[4] = -5.0f;
    write_hdr((dir / "neg.hdr").string(), im);
    Diagnostics d;
    const auto back = load_hdr_image((dir / "neg.hdr").string(), d);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->rgb[4], 0.0f);
    EXPECT_THROW(write_hdr((dir / "none" / "x.hdr").string(), im), Error);
    EXPECT_THROW(write_hdr((dir / "empty.hdr").string(), FloatImage{}), Error);
}

TEST(HdrImage, AllBlackMapIsRefused) {
    FloatImage black;
    black.width = 16;
    black.height = 8;
    black.rgb.assign(16 * 8 * 3, 0.0f);
    Diagnostics d;
    EXPECT_FALSE(load(hdr_bytes(black, "black.hdr"), d, "black.hdr"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_TRUE(d.contains("black.hdr"));
    EXPECT_TRUE(d.contains("all black"));
}

}  // namespace
}  // namespace lucerna
