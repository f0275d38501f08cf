// Writes the .hdr fuzz seeds (fuzz/corpus/hdr/, each under 4 KiB) with stbi_write_hdr when LUCERNA_HDR_SEED_DIR is
// set:
//   LUCERNA_HDR_SEED_DIR=fuzz/corpus/hdr build/release/tests/lucerna_unit_tests --gtest_filter='HdrSeeds.*'
// Without it the test only checks that every seed it would write loads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "assets/hdr_image.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

// Widths under 8 are written flat, 8..32767 run-length; `runs` adds constant stretches so the run-length
// scanlines hold runs as well as literal dumps.
FloatImage seed_image(int w, int h, bool runs) {
    FloatImage im;
    im.width = w;
    im.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = runs && x < w / 2 ? 2.0f : 0.1f + 0.37f * float((x * 7 + y * 3) % 11);
            im.rgb.insert(im.rgb.end(), {v, v * 0.5f + 0.01f * float(y), std::ldexp(1.0f, (x + y) % 9 - 4)});
        }
    return im;
}

TEST(HdrSeeds, WrittenFilesLoad) {
    const struct {
        const char* name;
        FloatImage image;
    } seeds[] = {{"flat_1x1.hdr", seed_image(1, 1, false)},      {"flat_4x2.hdr", seed_image(4, 2, false)},
                 {"flat_7x5.hdr", seed_image(7, 5, false)},      {"rle_8x4.hdr", seed_image(8, 4, false)},
                 {"rle_16x8_runs.hdr", seed_image(16, 8, true)}, {"rle_300x2_runs.hdr", seed_image(300, 2, true)}};
    const auto tmp = test::temp_dir("hdr_seeds");
    const char* dir = std::getenv("LUCERNA_HDR_SEED_DIR");
    for (const auto& seed : seeds) {
        const auto path = tmp / seed.name;
        write_hdr(path.string(), seed.image);
        if (dir)
            std::filesystem::copy_file(path, std::filesystem::path(dir) / seed.name,
                                       std::filesystem::copy_options::overwrite_existing);
        EXPECT_LT(std::filesystem::file_size(path), 4096u) << seed.name;
        Diagnostics d;
        const auto back = load_hdr_image(path.string(), d);
        ASSERT_TRUE(back) << seed.name;
        EXPECT_TRUE(d.empty()) << seed.name;
        EXPECT_EQ(back->width, seed.image.width);
    }
    // The other signature stb accepts, "#?RGBE".
    std::ifstream in(tmp / "flat_4x2.hdr", std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_EQ(bytes.rfind("#?RADIANCE\n", 0), 0u);
    bytes.replace(0, 11, "#?RGBE\n");
    Diagnostics d;
    EXPECT_TRUE(load_hdr_from_memory(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "rgbe.hdr", d));
    if (dir) std::ofstream(std::filesystem::path(dir) / "flat_4x2_rgbe_signature.hdr", std::ios::binary) << bytes;
}

}  // namespace
}  // namespace lucerna
