#include "support/supersample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "support/image_compare.hpp"

namespace lucerna::test {

Image box_down(const Image& big, int factor) {
    const int w = big.width / factor, h = big.height / factor;
    Image small(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) {
                double sum = 0.0;
                for (int dy = 0; dy < factor; ++dy)
                    for (int dx = 0; dx < factor; ++dx) {
                        const int v = big.at(x * factor + dx, y * factor + dy)[c];
                        sum += c < 3 ? srgb_byte_to_linear(v) : v / 255.0;
                    }
                sum /= double(factor * factor);
                small.at(x, y)[c] = std::uint8_t(c < 3 ? to_srgb_byte(sum) : int(sum * 255.0 + 0.5));
            }
    return small;
}

namespace {
// View distance of window depth `d` (-1: background).
float view_depth(float d, const Camera& camera) {
    const float n = camera.near_plane, f = camera.far_plane;
    return d >= 1.0f ? -1.0f : n * f / (f - d * (f - n));
}
}  // namespace

std::vector<bool> straddled_pixels(const std::vector<float>& big_depth, int big_width, int big_height, int factor,
                                   const Camera& camera) {
    const int w = big_width / factor, h = big_height / factor;
    std::vector<bool> mask(std::size_t(w) * std::size_t(h), false);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float lo = 1e30f, hi = -1.0f;
            bool background = false, geometry = false;
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx) {
                    const std::size_t i =
                        std::size_t(y * factor + dy) * std::size_t(big_width) + std::size_t(x * factor + dx);
                    const float z = view_depth(big_depth[i], camera);
                    if (z < 0.0f) {
                        background = true;
                        continue;
                    }
                    geometry = true;
                    lo = std::min(lo, z);
                    hi = std::max(hi, z);
                }
            mask[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                (background && geometry) || (geometry && hi > 1.1f * lo);
        }
    return mask;
}

std::vector<bool> silhouettes(const std::vector<float>& depth, int width, int height, const Camera& camera) {
    auto view_depth = [&](int x, int y) {
        return lucerna::test::view_depth(depth[std::size_t(y) * std::size_t(width) + std::size_t(x)], camera);
    };
    std::vector<bool> edge(std::size_t(width) * std::size_t(height), false);
    for (int y = 1; y < height - 1; ++y)
        for (int x = 1; x < width - 1; ++x) {
            const float z = view_depth(x, y);
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const float o = view_depth(x + dx, y + dy);
                if ((z < 0.0f) != (o < 0.0f) || (z > 0.0f && std::abs(z - o) > 0.1f * std::min(z, o)))
                    edge[std::size_t(y) * std::size_t(width) + std::size_t(x)] = true;
            }
        }
    return edge;
}

double masked_difference(const Image& image, const Image& reference, const std::vector<bool>& mask) {
    double sum = 0.0;
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            if (!mask[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]) continue;
            ++count;
            for (int c = 0; c < 3; ++c) sum += std::abs(image.at(x, y)[c] - reference.at(x, y)[c]) / 3.0;
        }
    return count > 0 ? sum / count : 0.0;
}

}  // namespace lucerna::test
