#include "support/image_compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

namespace lucerna::test {

void expect_not_blank(const std::string& name, const Image& image, double min_covered) {
    std::size_t covered = 0;
    std::set<std::uint32_t> values;
    const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* p = &image.pixels[i * 4];
        covered += (p[0] | p[1] | p[2]) != 0;
        if (values.size() < 64) values.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
    EXPECT_GE(double(covered) / double(n), min_covered) << name << ": mostly background";
    EXPECT_GT(values.size(), 16u) << name << ": too few distinct values";
}

ImageContent image_content(const Image& image) {
    std::map<std::uint32_t, std::size_t> counts;
    const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = image.pixels.data() + i * std::size_t(image.channels);
        const std::uint32_t rgb = std::uint32_t(p[0]) | (image.channels > 1 ? std::uint32_t(p[1]) << 8 : 0u) |
                                  (image.channels > 2 ? std::uint32_t(p[2]) << 16 : 0u);
        if (counts.size() < 4096 || counts.count(rgb)) ++counts[rgb];
    }
    ImageContent c;
    if (pixels == 0) return c;
    std::size_t most = 0;
    for (const auto& [rgb, n] : counts) most = std::max(most, n);
    c.covered = 1.0 - double(most) / double(pixels);
    c.distinct = counts.size();
    return c;
}

ImageDiff compare_images(const Image& a, const Image& b, int tolerance) {
    ImageDiff d;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        d.max_difference = 255;
        d.fraction_over = 1.0;
        d.pixels_over = std::size_t(std::max(a.width * a.height, 1));
        return d;
    }
    const std::size_t pixels = std::size_t(a.width) * a.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < std::min(a.channels, 3); ++c) {
            const std::size_t i = p * std::size_t(a.channels) + std::size_t(c);
            worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
        }
        d.max_difference = std::max(d.max_difference, worst);
        if (worst > tolerance) ++d.pixels_over;
    }
    d.fraction_over = pixels ? double(d.pixels_over) / double(pixels) : 0.0;
    return d;
}

std::string save_for_inspection(const std::string& name, const Image& a, const Image& b) {
    const char* env = std::getenv("LUCERNA_TEST_OUTPUT");
    std::filesystem::path dir = env && *env ? env : "test-output";
    std::filesystem::create_directories(dir);
    std::string safe = name;
    for (char& c : safe)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    write_png((dir / (safe + "_a.png")).string(), a);
    if (!b.empty()) write_png((dir / (safe + "_b.png")).string(), b);
    if (a.width == b.width && a.height == b.height && a.channels == b.channels) {
        Image diff = a;
        for (std::size_t i = 0; i < diff.pixels.size(); ++i)
            diff.pixels[i] =
                (i % 4 == 3) ? 255 : std::uint8_t(std::min(255, 16 * std::abs(int(a.pixels[i]) - int(b.pixels[i]))));
        write_png((dir / (safe + "_diff.png")).string(), diff);
    }
    return std::filesystem::absolute(dir).string();
}

double srgb_encode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

int to_srgb_byte(double linear) {
    return int(std::lround(srgb_encode(linear) * 255.0));
}

double srgb_byte_to_linear(int byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Rgb mean_rgb(const Image& image, int x0, int y0, int x1, int y1) {
    Rgb sum;
    int n = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const std::uint8_t* p = image.at(x, y);
            sum.r += p[0], sum.g += p[1], sum.b += p[2];
            ++n;
        }
    if (n) sum.r /= n, sum.g /= n, sum.b /= n;
    return sum;
}

}  // namespace lucerna::test
