#pragma once
// Reading texture images (TGA raw/RLE 24/32-bit with the origin bit honoured, PNG, JPG) through stb_image.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"
#include "core/image.hpp"

namespace lucerna {

// Loads an image as RGBA8, bottom row first (ready for glTextureSubImage2D with OBJ's v-up UVs).
// Returns nullopt and adds a warning naming the file if it is missing or corrupt.
std::optional<Image> load_image(const std::string& path, Diagnostics& diagnostics);

// Images with more pixels are refused (a corrupt header can claim 2^24 x 2^24).
constexpr long long kMaxImagePixels = 1ll << 28;

// Same, from encoded bytes (glTF data URIs and .glb buffer views, the fuzzer). `name` stands for the file in warnings;
// a name ending in .tga turns on the truncated-TGA check. `max_pixels` lowers the size limit (the fuzzer: a few bytes
// of header may claim 2^28 pixels, which stb_image then allocates, 1 GiB per input).
std::optional<Image> load_image_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                            Diagnostics& diagnostics, long long max_pixels = kMaxImagePixels);

// A visible placeholder for missing textures: a magenta/black checker, 64x64.
Image placeholder_image();

// Decides whether an image in a bump slot is a tangent-space normal map (mostly blue: mean blue high, red and green
// near 0.5) or a height map (grey).
BumpKind classify_bump_image(const Image& image);

}  // namespace lucerna
