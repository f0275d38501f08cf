#include "scene/procedural_textures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lucerna {

namespace {
void put(Image& image, int x, int y, glm::u8vec4 c) {
    std::uint8_t* p = image.at(x, y);
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
}

std::uint8_t to_byte(float v) {
    return std::uint8_t(std::clamp(std::lround(v * 255.0f), 0L, 255L));
}

// Height of the brick field at texel (x, y): 1 on brick faces, falling to 0 in the mortar, with a bevel. Also
// returns which brick it is so colours can vary per brick.
float brick_height(const BrickPattern& p, float x, float y, int& brick_id) {
    const float brick_h = float(p.size) / float(p.rows), brick_w = float(p.size) / float(p.columns);
    const int row = int(std::floor(y / brick_h));
    const float shift = (row % 2) ? brick_w * 0.5f : 0.0f;
    const float bx = std::fmod(x + shift + float(p.size), brick_w), by = std::fmod(y, brick_h);
    const int column = int(std::floor((x + shift) / brick_w));
    brick_id = row * 131 + column * 17;
    const float gap = p.mortar * brick_h;
    const float edge = std::min({bx, brick_w - bx, by, brick_h - by});
    const float bevel = gap * 1.5f;
    return std::clamp((edge - gap * 0.5f) / bevel, 0.0f, 1.0f);
}

float hash01(int n) {
    unsigned h = unsigned(n) * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return float(h & 0xffffu) / 65535.0f;
}
}  // namespace

Image make_checker(int size, int cells, glm::u8vec4 a, glm::u8vec4 b) {
    Image image(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) put(image, x, y, (((x * cells / size) + (y * cells / size)) % 2) ? b : a);
    return image;
}

Image make_solid(int size, glm::u8vec4 color) {
    Image image(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) put(image, x, y, color);
    return image;
}

Image make_constant_normal_map(int size, glm::vec3 n) {
    n = glm::normalize(n);
    return make_solid(size, {to_byte(n.x * 0.5f + 0.5f), to_byte(n.y * 0.5f + 0.5f), to_byte(n.z * 0.5f + 0.5f), 255});
}

Image make_brick_diffuse(const BrickPattern& p) {
    Image image(p.size, p.size, 4);
    for (int y = 0; y < p.size; ++y)
        for (int x = 0; x < p.size; ++x) {
            int id = 0;
            const float h = brick_height(p, float(x) + 0.5f, float(y) + 0.5f, id);
            const float shade = 0.75f + 0.35f * hash01(id) + 0.08f * (hash01(x * 7 + y * 3001) - 0.5f);
            const glm::vec3 brick = glm::vec3(0.62f, 0.26f, 0.18f) * shade;
            const glm::vec3 mortar(0.55f, 0.53f, 0.5f);
            const glm::vec3 c = glm::mix(mortar, brick, std::min(1.0f, h * 3.0f));
            put(image, x, y, {to_byte(c.r), to_byte(c.g), to_byte(c.b), 255});
        }
    return image;
}

Image make_brick_normal(const BrickPattern& p) {
    Image image(p.size, p.size, 4);
    std::vector<float> height(std::size_t(p.size) * p.size);
    int id = 0;
    for (int y = 0; y < p.size; ++y)
        for (int x = 0; x < p.size; ++x)
            height[std::size_t(y) * p.size + x] = brick_height(p, float(x) + 0.5f, float(y) + 0.5f, id);
    auto h = [&](int x, int y) { return height[std::size_t((y + p.size) % p.size) * p.size + (x + p.size) % p.size]; };
    const float strength = 4.0f;  // height units per texel of slope
    for (int y = 0; y < p.size; ++y)
        for (int x = 0; x < p.size; ++x) {
            // Central differences; +x and +y (up in the texture) are the tangent and bitangent (OpenGL convention).
            const float dx = (h(x + 1, y) - h(x - 1, y)) * 0.5f * strength;
            const float dy = (h(x, y + 1) - h(x, y - 1)) * 0.5f * strength;
            const glm::vec3 n = glm::normalize(glm::vec3(-dx, -dy, 1.0f));
            put(image, x, y, {to_byte(n.x * 0.5f + 0.5f), to_byte(n.y * 0.5f + 0.5f), to_byte(n.z * 0.5f + 0.5f), 255});
        }
    return image;
}

Image make_brick_specular(const BrickPattern& p) {
    Image image(p.size, p.size, 4);
    for (int y = 0; y < p.size; ++y)
        for (int x = 0; x < p.size; ++x) {
            int id = 0;
            const float h = brick_height(p, float(x) + 0.5f, float(y) + 0.5f, id);
            const float s = h > 0.3f ? 0.55f + 0.3f * hash01(id + 7) : 0.02f;
            put(image, x, y, {to_byte(s), to_byte(s), to_byte(s), 255});
        }
    return image;
}

}  // namespace lucerna
