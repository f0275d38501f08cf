#pragma once
// Image identity for benchmark rows: a hash of the exact bytes and the difference from the reference image, so a
// speed-up is only claimed where the picture is the same.
#include <cstdint>

#include "app/bench/bench_modes.hpp"
#include "core/image.hpp"

namespace lucerna::bench {

// 64-bit FNV-1a of the RGBA bytes.
std::uint64_t fnv1a(const Image& image);

struct ImageCheck {
    std::uint64_t hash = 0;
    bool reference = false;        // this is the reference image itself
    int max_diff = 0;              // largest RGB channel difference from the reference (0..255)
    double mean_diff = 0;          // signed mean RGB difference (image - reference), in 1/255 steps
    double fraction_over_2 = 0;    // pixels with a channel off by more than 2/255
    double fraction_over_tol = 0;  // pixels with a channel off by more than the mode's tolerance
    bool matches = true;           // within the mode's tolerance
};

// Compares `image` with `reference` (same size) under `tolerance`.
ImageCheck check_image(const Image& image, const Image& reference, const ImageTolerance& tolerance);

}  // namespace lucerna::bench
