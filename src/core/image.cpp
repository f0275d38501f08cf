#include "core/image.hpp"

#include <stb_image_write.h>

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

}  // namespace lucerna
