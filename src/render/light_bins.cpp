#include "render/light_bins.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lucerna {

namespace {

struct TileRect {
    int x0, y0, x1, y1;  // inclusive; empty when x0 > x1
};

TileRect tile_rect(const glm::vec4& s, const glm::mat4& proj, float near_plane, int tiles_x, int tiles_y, int tile_size,
                   int width, int height) {
    const TileRect all{0, 0, tiles_x - 1, tiles_y - 1};
    const glm::vec3 c(s);
    const float r = s.w;
    if (!(-c.z - r > near_plane)) return all;  // reaches the near plane or behind it (also NaN): everywhere
    // The box's corners in clip space: the centre's image plus or minus the radius times each of the first three
    // columns (one matrix product instead of eight; the one-tile margin below absorbs the different rounding).
    const glm::vec4 qc = proj * glm::vec4(c, 1.0f);
    const glm::vec4 ax = r * proj[0], ay = r * proj[1], az = r * proj[2];
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 q = qc + (k & 1 ? ax : -ax) + (k & 2 ? ay : -ay) + (k & 4 ? az : -az);
        const glm::vec2 ndc = glm::vec2(q) / q.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    // NDC to pixels to tiles, one tile of margin for rounding.
    const auto tile_x = [&](float ndc) {
        return int(std::floor((ndc * 0.5f + 0.5f) * float(width) / float(tile_size)));
    };
    const auto tile_y = [&](float ndc) {
        return int(std::floor((ndc * 0.5f + 0.5f) * float(height) / float(tile_size)));
    };
    TileRect t{tile_x(lo.x) - 1, tile_y(lo.y) - 1, tile_x(hi.x) + 1, tile_y(hi.y) + 1};
    t.x0 = std::max(t.x0, 0);
    t.y0 = std::max(t.y0, 0);
    t.x1 = std::min(t.x1, tiles_x - 1);
    t.y1 = std::min(t.y1, tiles_y - 1);
    return t;
}

}  // namespace

// A stable LSD radix sort on the distance's float bits made monotonic as unsigned integers, four passes of 8 bits.
std::vector<std::uint32_t> sort_by_view_distance(std::span<const glm::vec4> spheres) {
    const std::size_t n = spheres.size();
    std::vector<std::uint32_t> keys(n), keys_out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float d = std::isnan(spheres[i].z) ? INFINITY : -spheres[i].z + 0.0f;  // + 0: -0 becomes +0
        std::uint32_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        keys[i] = bits & 0x80000000u ? ~bits : bits | 0x80000000u;
    }
    std::vector<std::uint32_t> order(n), scratch(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
    for (int shift = 0; shift < 32; shift += 8) {
        std::uint32_t start[257] = {};
        for (std::size_t i = 0; i < n; ++i) ++start[((keys[i] >> shift) & 0xffu) + 1];
        for (int b = 0; b < 256; ++b) start[b + 1] += start[b];
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t at = start[(keys[i] >> shift) & 0xffu]++;
            keys_out[at] = keys[i];
            scratch[at] = order[i];
        }
        keys.swap(keys_out);
        order.swap(scratch);
    }
    return order;
}

void bin_lights(std::span<const glm::vec4> spheres, const glm::mat4& proj, float near_plane, int tiles_x, int tiles_y,
                int tile_size, int width, int height, LightBins& out) {
    const int n = LightBins::kBinTiles;
    out.bins_x = (tiles_x + n - 1) / n;
    out.bins_y = (tiles_y + n - 1) / n;
    const std::size_t bins = std::size_t(out.bins_x) * std::size_t(out.bins_y);
    std::vector<TileRect> rects;
    rects.reserve(spheres.size());
    std::vector<std::uint32_t> counts(bins + 1, 0);
    // Nearest first: filling the bins in this order leaves every bin's list sorted by view distance (-z).
    const std::vector<std::uint32_t> order = sort_by_view_distance(spheres);
    float max_radius = 0.0f;
    for (const glm::vec4& s : spheres) {
        max_radius = std::max(max_radius, s.w);
        TileRect t = tile_rect(s, proj, near_plane, tiles_x, tiles_y, tile_size, width, height);
        if (t.x0 <= t.x1 && t.y0 <= t.y1) t = {t.x0 / n, t.y0 / n, t.x1 / n, t.y1 / n};
        rects.push_back(t);
        for (int by = t.y0; by <= t.y1; ++by)
            for (int bx = t.x0; bx <= t.x1; ++bx) ++counts[std::size_t(by * out.bins_x + bx)];
    }
    out.packed.assign(bins + 1, 0);
    std::uint32_t total = 0;
    for (std::size_t b = 0; b < bins; ++b) {
        out.packed[b] = total;
        total += counts[b];
    }
    out.packed[bins] = total;
    out.packed.resize(bins + 1 + total + 1);
    std::vector<std::uint32_t> cursor(out.packed.begin(), out.packed.begin() + std::ptrdiff_t(bins));
    for (const std::uint32_t i : order) {
        const TileRect& t = rects[i];
        for (int by = t.y0; by <= t.y1; ++by)
            for (int bx = t.x0; bx <= t.x1; ++bx)
                out.packed[bins + 1 + cursor[std::size_t(by * out.bins_x + bx)]++] = i;
    }
    out.max_radius = max_radius;
    std::memcpy(&out.packed.back(), &max_radius, sizeof max_radius);
}

}  // namespace lucerna
