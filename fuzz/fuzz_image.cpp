// libFuzzer target: any bytes as a texture file through our image loader (stb_image behind our TGA truncation check
// and size limits), named .tga and, when the TGA check refused it, named .png too (otherwise both names take the same
// path through the loader, so the second decode would only cost time). Failing is a warning; a decoded image must be
// consistent. Images over 2^20 pixels (4 MiB decoded) are refused here, not at the library's 2^28: otherwise a
// 20-byte header claiming 16384 x 16384 makes stb_image allocate 1 GiB per input, which under ASan is most of the
// fuzzing time and memory. The refusal path for bigger sizes is the same comparison, so nothing goes untested.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "assets/image_io.hpp"

namespace {

constexpr long long kFuzzMaxPixels = 1ll << 20;

// True when the TGA truncation check refused the input.
bool decode(const std::vector<std::uint8_t>& bytes, const char* name) {
    lucerna::Diagnostics diagnostics;
    const auto image = lucerna::load_image_from_memory(bytes.data(), bytes.size(), name, diagnostics, kFuzzMaxPixels);
    if (image) {
        if (image->width <= 0 || image->height <= 0 || image->channels != 4) __builtin_trap();
        if (image->pixels.size() != std::size_t(image->width) * std::size_t(image->height) * 4) __builtin_trap();
        return false;
    }
    if (diagnostics.empty()) __builtin_trap();  // a refusal always says why
    return diagnostics.items().front().message.find("TGA file is truncated") != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::uint8_t> bytes(data, data + size);
    if (decode(bytes, "fuzz.tga")) decode(bytes, "fuzz.png");
    return 0;
}
