// libFuzzer target: any bytes as a texture file through our image loader (stb_image behind our TGA truncation check
// and size limits), once named .tga and once .png. Failing is a warning; a decoded image must be consistent.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "assets/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::uint8_t> bytes(data, data + size);
    for (const char* name : {"fuzz.tga", "fuzz.png"}) {
        lucerna::Diagnostics diagnostics;
        const auto image = lucerna::load_image_from_memory(bytes.data(), bytes.size(), name, diagnostics);
        if (image) {
            if (image->width <= 0 || image->height <= 0 || image->channels != 4) __builtin_trap();
            if (image->pixels.size() != std::size_t(image->width) * std::size_t(image->height) * 4) __builtin_trap();
        } else if (diagnostics.empty()) {
            __builtin_trap();  // a refusal always says why
        }
    }
    return 0;
}
