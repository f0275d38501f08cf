#pragma once
// A CPU-side 8-bit image, rows stored bottom-up (OpenGL's convention: row 0 is the bottom of the picture), so
// textures upload and framebuffers read back without flips. PNG files are written top-down as usual.
#include <cstdint>
#include <string>
#include <vector>

namespace lucerna {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;                  // 1..4
    std::vector<std::uint8_t> pixels;  // width * height * channels, bottom row first

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0) {}

    bool empty() const { return width == 0 || height == 0; }
    std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * channels; }
    const std::uint8_t* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * channels; }
};

// Turns colours premultiplied by alpha (what blending over a transparent background leaves) into straight alpha, as
// PNG wants: each sRGB-encoded channel is decoded, divided by alpha and encoded again. Alpha 0 and 255 are unchanged.
void unpremultiply_srgb(Image& image);

// Writes a PNG (throws lucerna::Error naming the path on failure).
void write_png(const std::string& path, const Image& image);
// Writes a baseline JPEG of quality 1..100 (alpha is dropped; throws lucerna::Error naming the path on failure).
void write_jpg(const std::string& path, const Image& image, int quality = 95);

}  // namespace lucerna
