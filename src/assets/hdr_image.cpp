// Radiance .hdr files through stb_image (decoding) and stb_image_write (writing), both from Debian's libstb. Rows stay
// in the file's order: the header's "-Y H +X W" (the only layout stb reads) means the first scanline is the top one.
#include "assets/hdr_image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "assets/file_bytes.hpp"
#include "core/error.hpp"

namespace lucerna {

namespace {

// Where stb's header parse leaves off: it reads lines (up to '\n' or the end of the data), the signature and header
// lines until an empty one, then the resolution line; the pixels follow. Only called once stbi_info accepted the
// header, so the lines are there.
std::size_t hdr_pixel_offset(const std::uint8_t* d, std::size_t size) {
    std::size_t p = 0;
    // One stb token; true if it is empty. stb compares the token as a C string, so a line starting with a NUL byte
    // is empty to it (and ends the header), and it takes a line's last byte before the end of the data as the end.
    auto line = [&]() {
        if (p >= size) return true;
        const bool empty = d[p] == '\n' || d[p] == '\0' || p + 1 == size;
        while (p < size && d[p] != '\n') ++p;
        if (p < size) ++p;
        return empty;
    };
    while (!line()) {
    }
    line();  // "-Y H +X W"
    return p;
}

enum class ScanlineCheck { Fine, Truncated, ZeroRun, Mixed };

// Walks the pixel data the way stbi__hdr_load reads it and says whether it is all there. stb pads data that ends
// early instead of failing (flat pixels: stale bytes; run-length counts and values: zeros, and a zero count makes it
// loop forever). Errors stb reports itself (a scanline length other than the width, a run past the end of the
// scanline) are left to it: it stops there.
ScanlineCheck check_scanlines(const std::uint8_t* d, std::size_t size, std::size_t p, int width, int height) {
    const std::size_t flat_bytes = std::size_t(width) * std::size_t(height) * 4;
    if (width < 8 || width >= 32768) return size - p >= flat_bytes ? ScanlineCheck::Fine : ScanlineCheck::Truncated;
    for (int j = 0; j < height; ++j) {
        if (size - p < 4) return ScanlineCheck::Truncated;
        if (d[p] != 2 || d[p + 1] != 2 || (d[p + 2] & 0x80)) {
            // A flat scanline: stb then reads the whole image flat from here, restarting at row 0.
            if (j > 0) return ScanlineCheck::Mixed;
            return size - p >= flat_bytes ? ScanlineCheck::Fine : ScanlineCheck::Truncated;
        }
        if ((d[p + 2] << 8 | d[p + 3]) != width) return ScanlineCheck::Fine;
        p += 4;
        for (int channel = 0; channel < 4; ++channel)
            for (int i = 0; i < width;) {
                if (p >= size) return ScanlineCheck::Truncated;
                int count = d[p++];
                const bool run = count > 128;  // a run: count - 128 copies of the next byte; else count literal bytes
                if (run) count -= 128;
                if (count == 0) return ScanlineCheck::ZeroRun;
                if (count > width - i) return ScanlineCheck::Fine;
                const std::size_t bytes = run ? 1 : std::size_t(count);
                if (size - p < bytes) return ScanlineCheck::Truncated;
                p += bytes;
                i += count;
            }
    }
    return ScanlineCheck::Fine;
}

struct StbFloats {
    float* data = nullptr;
    ~StbFloats() { stbi_image_free(data); }
};

std::string size_text(long long w, long long h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

std::size_t clear_invalid_texels(FloatImage& image) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
        bool texel_bad = false;
        for (std::size_t c = i; c < i + 3; ++c)
            if (!std::isfinite(image.rgb[c]) || image.rgb[c] < 0.0f) {
                image.rgb[c] = 0.0f;  // only the bad component: a filter's small negative lobe keeps its texel
                texel_bad = true;
            }
        bad += texel_bad;
    }
    return bad;
}

std::optional<FloatImage> load_hdr_image(const std::string& path, Diagnostics& diagnostics, long long max_pixels) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        diagnostics.warn(
            path, 0, std::filesystem::exists(path, ec) ? "environment map is not a file" : "environment map not found");
        return std::nullopt;
    }
    std::vector<std::uint8_t> bytes;
    if (!read_file_bytes(path, bytes)) {
        diagnostics.warn(path, 0, "cannot read environment map");
        return std::nullopt;
    }
    return load_hdr_from_memory(bytes.data(), bytes.size(), path, diagnostics, max_pixels);
}

std::optional<FloatImage> load_hdr_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                               Diagnostics& diagnostics, long long max_pixels) {
    if (size == 0 || data == nullptr) {
        diagnostics.warn(name, 0, "environment map is empty");
        return std::nullopt;
    }
    if (size > std::size_t(std::numeric_limits<int>::max())) {
        diagnostics.warn(name, 0, "environment map file too large");
        return std::nullopt;
    }
    const int length = int(size);
    if (!stbi_is_hdr_from_memory(data, length)) {
        diagnostics.warn(name, 0, "not a Radiance .hdr file");
        return std::nullopt;
    }
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &w, &h, &channels)) {
        diagnostics.warn(name, 0, "cannot read .hdr header (stb_image reads only FORMAT=32-bit_rle_rgbe, -Y H +X W)");
        return std::nullopt;
    }
    if (w <= 0 || h <= 0) {
        diagnostics.warn(name, 0, ".hdr image size " + size_text(w, h) + " is empty");
        return std::nullopt;
    }
    const long long limit = std::min(max_pixels, kMaxHdrPixels);
    if ((long long)w * h > limit) {
        diagnostics.warn(name, 0,
                         ".hdr image size " + size_text(w, h) + " (" + std::to_string((long long)w * h) +
                             " pixels) is over the limit of " + std::to_string(limit) + " pixels");
        return std::nullopt;
    }
    switch (check_scanlines(data, size, hdr_pixel_offset(data, size), w, h)) {
        case ScanlineCheck::Fine:
            break;
        case ScanlineCheck::Truncated:
            diagnostics.warn(name, 0, ".hdr file is truncated (its pixel data ends early)");
            return std::nullopt;
        case ScanlineCheck::ZeroRun:
            diagnostics.warn(name, 0, ".hdr file is corrupt (a zero-length run in its run-length data)");
            return std::nullopt;
        case ScanlineCheck::Mixed:
            diagnostics.warn(name, 0, ".hdr file mixes run-length and flat scanlines, which stb_image cannot decode");
            return std::nullopt;
    }
    StbFloats pixels;
    pixels.data = stbi_loadf_from_memory(data, length, &w, &h, &channels, 3);
    if (!pixels.data) {
        diagnostics.warn(name, 0, "cannot decode .hdr file: " + stb_failure_text());
        return std::nullopt;
    }
    FloatImage image;
    image.width = w;
    image.height = h;
    image.rgb.assign(pixels.data, pixels.data + std::size_t(w) * std::size_t(h) * 3);
    if (const std::size_t bad = clear_invalid_texels(image))
        diagnostics.warn(name, 0, std::to_string(bad) + " texels were NaN, infinite or negative; set to 0");
    if (std::none_of(image.rgb.begin(), image.rgb.end(), [](float v) { return v > 0.0f; })) {
        diagnostics.warn(name, 0, "environment map is all black");
        return std::nullopt;
    }
    return image;
}

void write_hdr(const std::string& path, const FloatImage& image) {
    if (image.empty()) throw Error(path, 0, "cannot write an empty image");
    if (image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
        throw Error(path, 0, "cannot write .hdr: the pixel data does not match the image size");
    // stb_image_write converts mantissas to bytes: a negative one, or an exponent past 2^127, would not fit.
    constexpr float kLargest = 1e38f;
    std::vector<float> rgb(image.rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) {
        const float v = image.rgb[i];
        if (!std::isfinite(v)) throw Error(path, 0, "cannot write a NaN or infinite texel to .hdr");
        rgb[i] = std::clamp(v, 0.0f, kLargest);
    }
    if (!stbi_write_hdr(path.c_str(), image.width, image.height, 3, rgb.data()))
        throw Error(path, 0, "cannot write .hdr (is the folder there and writable?)");
}

}  // namespace lucerna
