#pragma once
// The sRGB transfer function (IEC 61966-2-1), per channel in 0..1: MTL colours read as sRGB, background colours given
// on the command line, straight-alpha PNGs, tone-mapped thumbnails.
#include <cmath>

namespace lucerna {

inline float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline float linear_to_srgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace lucerna
