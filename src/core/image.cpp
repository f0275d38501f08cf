#include "core/image.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/srgb.hpp"

namespace lucerna {

void unpremultiply_srgb(Image& image) {
    if (image.channels != 4) return;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        const int a = image.pixels[i + 3];
        if (a == 0 || a == 255) continue;
        for (int c = 0; c < 3; ++c) {
            const float straight = std::min(srgb_to_linear(image.pixels[i + c] / 255.0f) * 255.0f / float(a), 1.0f);
            image.pixels[i + c] = std::uint8_t(std::lround(linear_to_srgb(straight) * 255.0f));
        }
    }
}

void write_png(const std::string& path, const Image& image) {
    if (image.empty()) throw Error(path, 0, "cannot write an empty image");
    // stb writes top row first; our rows are bottom-up, so start at the last row with a negative stride.
    const int stride = image.width * image.channels;
    const std::uint8_t* last_row = image.pixels.data() + std::size_t(image.height - 1) * stride;
    if (!stbi_write_png(path.c_str(), image.width, image.height, image.channels, last_row, -stride))
        throw Error(path, 0, "cannot write PNG (is the folder there and writable?)");
}

void write_jpg(const std::string& path, const Image& image, int quality) {
    if (image.empty()) throw Error(path, 0, "cannot write an empty image");
    // stb's JPEG writer takes no stride: flip the rows into a top-down copy.
    const std::size_t stride = std::size_t(image.width) * image.channels;
    std::vector<std::uint8_t> top_down(image.pixels.size());
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixels.data() + std::size_t(image.height - 1 - y) * stride, stride,
                    top_down.data() + std::size_t(y) * stride);
    if (!stbi_write_jpg(path.c_str(), image.width, image.height, image.channels, top_down.data(), quality))
        throw Error(path, 0, "cannot write JPEG (is the folder there and writable?)");
}

}  // namespace lucerna
