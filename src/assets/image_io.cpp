// Texture files through stb_image (its implementation lives in Debian's libstb). stb decodes top row first (for TGA it
// honours the header's origin bit to get there); we flip rows while copying, which keeps stb's global and per-thread
// flip flags out of it, so loading is thread-safe.
#include "assets/image_io.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace lucerna {

namespace {

// Refuse pictures whose decoded size would be absurd (a corrupt header can claim 2^24 x 2^24).
constexpr long long kMaxPixels = 1ll << 28;

std::string stb_reason() {
    const char* r = stbi_failure_reason();
    return r ? r : "unknown reason";
}

struct StbPixels {
    stbi_uc* data = nullptr;
    ~StbPixels() { stbi_image_free(data); }
};

}  // namespace

std::optional<Image> load_image(const std::string& path, Diagnostics& diagnostics) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        diagnostics.warn(path, 0, std::filesystem::exists(path, ec) ? "texture is not a file" : "texture not found");
        return std::nullopt;
    }
    int w = 0, h = 0, channels = 0;
    if (!stbi_info(path.c_str(), &w, &h, &channels)) {
        diagnostics.warn(path, 0, "cannot read texture: " + stb_reason());
        return std::nullopt;
    }
    if (w <= 0 || h <= 0 || (long long)w * h > kMaxPixels) {
        diagnostics.warn(path, 0, "texture size " + std::to_string(w) + "x" + std::to_string(h) + " is not supported");
        return std::nullopt;
    }
    StbPixels pixels;
    pixels.data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!pixels.data) {
        diagnostics.warn(path, 0, "cannot decode texture: " + stb_reason());
        return std::nullopt;
    }
    Image image(w, h, 4);
    const std::size_t row = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y)
        std::memcpy(image.pixels.data() + std::size_t(h - 1 - y) * row, pixels.data + std::size_t(y) * row, row);
    return image;
}

Image placeholder_image() {
    constexpr int kSize = 64, kCell = 8;
    Image image(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            std::uint8_t* p = image.at(x, y);
            const bool magenta = ((x / kCell) + (y / kCell)) % 2 == 0;
            p[0] = magenta ? 255 : 0;
            p[1] = 0;
            p[2] = magenta ? 255 : 0;
            p[3] = 255;
        }
    return image;
}

BumpKind classify_bump_image(const Image& image) {
    if (image.empty() || image.channels < 3 || image.pixels.size() < std::size_t(image.width) * image.height * image.channels)
        return image.empty() ? BumpKind::Unknown : BumpKind::HeightMap;
    // A sample grid of at most ~256x256 pixels is plenty for channel means.
    const int step_x = std::max(1, image.width / 256), step_y = std::max(1, image.height / 256);
    double sum[3] = {0, 0, 0};
    long long n = 0;
    for (int y = 0; y < image.height; y += step_y)
        for (int x = 0; x < image.width; x += step_x) {
            const std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) sum[c] += p[c];
            ++n;
        }
    const double r = sum[0] / (255.0 * n), g = sum[1] / (255.0 * n), b = sum[2] / (255.0 * n);
    // Tangent-space normals point mostly along +Z: blue high and well above red and green, which sit near 0.5 (or
    // near 0.73, the same value sRGB-encoded, as in Nanosuit's maps). Height maps are grey: no channel dominates.
    auto near_half = [](double c) { return std::fabs(c - 0.5) < 0.2 || std::fabs(c - 0.735) < 0.1; };
    const bool normal = b > 0.6 && b > std::max(r, g) + 0.12 && near_half(r) && near_half(g);
    return normal ? BumpKind::NormalMap : BumpKind::HeightMap;
}

}  // namespace lucerna
