// libFuzzer target: any bytes as a Radiance .hdr file through our loader (stb_image behind our scanline walk and size
// limits). Failing is a warning; a decoded map must be consistent: its size within the limit, width * height * 3
// floats, all finite and >= 0, some > 0. A hang (stb spins forever on a zero-length run) shows as libFuzzer's timeout.
// Maps over 2^16 pixels are refused here, not at the library's 8192 x 4096: a header's claim alone allocates nothing
// (the walk refuses pixel data that is not there before stb allocates), but run-length data describes up to 127
// texels of a channel in 2 bytes, so a 64 KiB input can decode to a million texels, 24 MiB between stb's buffer and
// ours, each scanned by instrumented loops: time spent on size, not coverage. The refusal above the limit is the
// same comparison, so nothing goes untested.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "assets/hdr_image.hpp"

namespace {
constexpr long long kFuzzMaxPixels = 1ll << 16;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lucerna::Diagnostics diagnostics;
    const auto image = lucerna::load_hdr_from_memory(data, size, "fuzz.hdr", diagnostics, kFuzzMaxPixels);
    if (!image) {
        if (diagnostics.empty()) __builtin_trap();  // a refusal always says why
        return 0;
    }
    if (image->empty() || (long long)image->width * image->height > kFuzzMaxPixels) __builtin_trap();
    if (image->rgb.size() != std::size_t(image->width) * std::size_t(image->height) * 3) __builtin_trap();
    bool lit = false;
    for (float v : image->rgb) {
        if (!std::isfinite(v) || v < 0.0f) __builtin_trap();
        lit = lit || v > 0.0f;
    }
    if (!lit) __builtin_trap();  // all-black maps are refused
    return 0;
}
