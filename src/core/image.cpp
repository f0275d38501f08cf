#include "core/image.hpp"

#include <stb_image_write.h>

#include <algorithm>

#include "core/error.hpp"

namespace lucerna {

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
