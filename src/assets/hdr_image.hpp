#pragma once
// Radiance RGBE (.hdr) images, the usual file format of environment maps, as linear float RGB through stb_image.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace lucerna {

// Linear float RGB image, row 0 = TOP of the picture (for an equirectangular map: the zenith row). Unlike Image
// (bottom row first, ready for OpenGL), this keeps the file's order: .hdr files and equirect maths are top-down.
struct FloatImage {
    int width = 0, height = 0;
    std::vector<float> rgb;  // width * height * 3
    bool empty() const { return width <= 0 || height <= 0; }
    glm::vec3 at(int x, int y) const;  // no bounds check beyond an assert
};

inline glm::vec3 FloatImage::at(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    const float* p = rgb.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    return {p[0], p[1], p[2]};
}

// Larger maps are refused before decoding (16k x 8k would be 1.5 GiB of floats).
constexpr long long kMaxHdrPixels = 8192ll * 4096;

// Reads a Radiance RGBE .hdr through stb_image (stbi_loadf). Returns nullopt and adds a warning naming the file when
// it is missing, empty, not a Radiance file ("not a Radiance .hdr file"), truncated, zero-sized, or over max_pixels
// (checked from the header before decoding; max_pixels can lower kMaxHdrPixels, not raise it). stb_image does not
// notice truncated pixel data (it fills the rest with zeros or stale bytes, and can loop forever on a run-length
// scanline that ends early), so the scanlines are walked here first; files that switch from run-length to flat
// scanlines part way (stb would decode them shifted) and zero-length runs (stb never finishes those) are refused as
// corrupt. Non-finite or negative texels are set to 0 with one warning saying how many. A map is accepted only if some
// texel is > 0 (an all-black map: warning, nullopt).
std::optional<FloatImage> load_hdr_image(const std::string& path, Diagnostics& diagnostics,
                                         long long max_pixels = kMaxHdrPixels);
// Same from encoded bytes; `name` stands for the file in warnings.
std::optional<FloatImage> load_hdr_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                               Diagnostics& diagnostics, long long max_pixels = kMaxHdrPixels);

// Sets every NaN, infinite or negative component to 0 and returns how many texels had one. The loader runs it on
// each map (RGBE itself cannot encode such values: its largest is 255 * 2^119, under FLT_MAX; this guards against
// the decoder, and tools that make FloatImages in code can use it too).
std::size_t clear_invalid_texels(FloatImage& image);

// Writes a .hdr (stbi_write_hdr: run-length scanlines for widths 8..32767, flat otherwise), for tests and for tools.
// Negative components are written as 0 and values over RGBE's range as its largest; throws lucerna::Error naming the
// path for an empty or inconsistent image, a NaN or infinite texel, or a failed write.
void write_hdr(const std::string& path, const FloatImage& image);

}  // namespace lucerna
