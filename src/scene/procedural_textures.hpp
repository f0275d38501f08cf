#pragma once
// Textures generated in code (RGBA8, bottom row first), so the demo scene and the tests need no downloaded data.
#include <glm/glm.hpp>

#include "core/image.hpp"

namespace lucerna {

// `cells` x `cells` checker of `size` pixels, starting with colour `a` at the bottom-left.
Image make_checker(int size, int cells, glm::u8vec4 a, glm::u8vec4 b);
// One colour everywhere.
Image make_solid(int size, glm::u8vec4 color);
// A tangent-space normal map whose every texel is the unit normal `n` (encoded n * 0.5 + 0.5).
Image make_constant_normal_map(int size, glm::vec3 n);

// Running-bond bricks: rows of `rows` bricks high and `columns` wide over the texture.
struct BrickPattern {
    int size = 256;
    int rows = 8;
    int columns = 4;
    float mortar = 0.06f;  // fraction of a brick's height
};
Image make_brick_diffuse(const BrickPattern& pattern);   // sRGB colours with per-brick variation
Image make_brick_normal(const BrickPattern& pattern);    // OpenGL (+Y) normal map from the bevelled height field
Image make_brick_specular(const BrickPattern& pattern);  // bricks slightly glossy, mortar matte

}  // namespace lucerna
