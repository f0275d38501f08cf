#include "app/bench/image_check.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"
#include "core/fnv1a.hpp"

namespace lucerna::bench {

std::uint64_t fnv1a(const Image& image) {
    Fnv1a hash;
    hash.add_bytes(image.pixels.data(), image.pixels.size());
    return hash.value;
}

ImageCheck check_image(const Image& image, const Image& reference, const ImageTolerance& tolerance) {
    if (image.width != reference.width || image.height != reference.height || image.channels != reference.channels)
        throw Error("bench: images of different sizes cannot be compared");
    ImageCheck check;
    check.hash = fnv1a(image);
    const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
    const int channels = image.channels;
    std::size_t over2 = 0, over_tol = 0;
    long long signed_sum = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int diff = 0;
        for (int c = 0; c < std::min(channels, 3); ++c) {
            const std::size_t i = p * std::size_t(channels) + std::size_t(c);
            const int d = int(image.pixels[i]) - int(reference.pixels[i]);
            signed_sum += d;
            diff = std::max(diff, std::abs(d));
        }
        check.max_diff = std::max(check.max_diff, diff);
        over2 += diff > 2;
        over_tol += diff > tolerance.channel;
    }
    check.mean_diff = pixels ? double(signed_sum) / double(pixels * std::size_t(std::min(channels, 3))) : 0.0;
    check.fraction_over_2 = pixels ? double(over2) / double(pixels) : 0.0;
    check.fraction_over_tol = pixels ? double(over_tol) / double(pixels) : 0.0;
    check.matches = check.fraction_over_tol <= tolerance.fraction;
    return check;
}

}  // namespace lucerna::bench
