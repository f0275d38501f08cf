// Texture files through stb_image (its implementation lives in Debian's libstb). stb decodes top row first (for TGA it
// honours the header's origin bit to get there); we flip rows while copying, which keeps stb's global and per-thread
// flip flags out of it, so loading is thread-safe.
#include "assets/image_io.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "assets/file_bytes.hpp"

namespace lucerna {

namespace {

bool has_tga_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".tga";
}

// stb_image pads a TGA whose data ends early with zeros instead of failing; check the data is all there.
bool tga_truncated(const std::uint8_t* d, std::size_t d_size) {
    if (d_size < 18) return true;
    const std::size_t colormap = d[1] ? std::size_t(d[5] | d[6] << 8) * ((d[7] + 7u) / 8u) : 0;
    const std::size_t width = d[12] | d[13] << 8, height = d[14] | d[15] << 8;
    const std::size_t pixel_bytes = (d[16] + 7u) / 8u, pixels = width * height;
    std::size_t p = 18 + d[0] + colormap;
    switch (d[2]) {
        case 1:
        case 2:
        case 3:
            return p + pixels * pixel_bytes > d_size;
        case 9:
        case 10:
        case 11:
            break;
        default:
            return false;  // not a TGA type stb reads; it reports that itself
    }
    // RLE: walk the packet headers. A packet is a run (one pixel repeated) or raw (count pixels).
    for (std::size_t done = 0; done < pixels;) {
        if (p >= d_size) return true;
        const std::uint8_t header = d[p++];
        const std::size_t count = (header & 0x7fu) + 1u;
        p += header & 0x80u ? pixel_bytes : count * pixel_bytes;
        if (p > d_size) return true;
        done += count;
    }
    return false;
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
    std::vector<std::uint8_t> bytes;
    if (!read_file_bytes(path, bytes)) {
        diagnostics.warn(path, 0, "cannot read texture file");
        return std::nullopt;
    }
    return load_image_from_memory(bytes.data(), bytes.size(), path, diagnostics);
}

std::optional<Image> load_image_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                            Diagnostics& diagnostics, long long max_pixels) {
    const std::string& path = name;
    if (size == 0 || data == nullptr) {
        diagnostics.warn(path, 0, "texture data is empty");
        return std::nullopt;
    }
    if (size > std::size_t(std::numeric_limits<int>::max())) {
        diagnostics.warn(path, 0, "texture file too large");
        return std::nullopt;
    }
    const int length = int(size);
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &w, &h, &channels)) {
        diagnostics.warn(path, 0, "cannot read texture: " + stb_failure_text());
        return std::nullopt;
    }
    if (w <= 0 || h <= 0 || (long long)w * h > std::min(max_pixels, kMaxImagePixels)) {
        diagnostics.warn(path, 0, "texture size " + std::to_string(w) + "x" + std::to_string(h) + " is not supported");
        return std::nullopt;
    }
    if (has_tga_extension(path) && tga_truncated(data, size)) {
        diagnostics.warn(path, 0, "TGA file is truncated (its pixel data ends early)");
        return std::nullopt;
    }
    StbPixels pixels;
    pixels.data = stbi_load_from_memory(data, length, &w, &h, &channels, 4);
    if (!pixels.data) {
        diagnostics.warn(path, 0, "cannot decode texture: " + stb_failure_text());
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
    if (image.empty() || image.channels < 3 ||
        image.pixels.size() < std::size_t(image.width) * image.height * image.channels)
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
