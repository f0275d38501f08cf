#include "render/light_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "render/light_shape.hpp"

namespace lucerna {

glm::vec3 reconstruct_position(glm::vec2 frag_coord, float depth, glm::ivec2 viewport_size,
                               const glm::mat4& inv_view_proj) {
    const glm::vec2 inv_size = 1.0f / glm::vec2(viewport_size);
    const glm::vec4 ndc(frag_coord * inv_size * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
    const glm::vec4 world = inv_view_proj * ndc;
    return glm::vec3(world) / world.w;
}

std::size_t SurfaceImage::covered_count() const {
    return std::size_t(std::count(covered.begin(), covered.end(), std::uint8_t(1)));
}

std::vector<glm::vec3> SurfaceImage::covered_positions() const {
    std::vector<glm::vec3> out;
    out.reserve(covered_count());
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (covered[i]) out.push_back(positions[i]);
    return out;
}

SurfaceImage surface_from_depth(const DepthImage& image, const glm::mat4& inv_view_proj) {
    const int width = image.width, height = image.height;
    const std::vector<float>& depth = image.depth;
    SurfaceImage surface;
    surface.width = width;
    surface.height = height;
    const std::size_t n = std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0));
    surface.positions.assign(n, glm::vec3(0.0f));
    surface.covered.assign(n, 0);
    if (depth.size() < n) return surface;  // nothing to read: every pixel uncovered
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = surface.index(x, y);
            if (!(depth[i] < 1.0f)) continue;
            surface.positions[i] =
                reconstruct_position({float(x) + 0.5f, float(y) + 0.5f}, depth[i], {width, height}, inv_view_proj);
            surface.covered[i] = 1;
        }
    return surface;
}

LightBuckets::LightBuckets(std::vector<LightSphere> lights) : lights_(std::move(lights)) {
    if (lights_.empty()) {
        start_.assign(2, 0);
        return;
    }
    lo_ = glm::vec3(INFINITY);
    glm::vec3 hi(-INFINITY);
    for (const LightSphere& l : lights_) {
        lo_ = glm::min(lo_, l.position);
        hi = glm::max(hi, l.position);
        max_radius_ = std::max(max_radius_, l.radius);
    }
    const glm::vec3 extent = glm::max(hi - lo_, glm::vec3(1e-6f));
    // At most 64 cells along the longest side; never narrower than the largest radius.
    cell_ = std::max(max_radius_, glm::max(extent.x, glm::max(extent.y, extent.z)) / 64.0f);
    for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, int(std::ceil(extent[a] / cell_)) + 1);
    std::vector<int> counts(std::size_t(dims_.x * dims_.y * dims_.z) + 1, 0);
    for (const LightSphere& l : lights_) ++counts[std::size_t(cell_index(cell_of(l.position))) + 1];
    for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    start_ = counts;
    sorted_.resize(lights_.size());
    for (std::size_t i = 0; i < lights_.size(); ++i)
        sorted_[std::size_t(counts[std::size_t(cell_index(cell_of(lights_[i].position)))]++)] = int(i);
}

glm::ivec3 LightBuckets::cell_of(const glm::vec3& p) const {
    const glm::ivec3 c(glm::floor((p - lo_) / cell_));
    return glm::clamp(c, glm::ivec3(0), dims_ - 1);
}

template <typename Visit>
void LightBuckets::visit(const glm::vec3& p, Visit&& visit) const {
    if (lights_.empty()) return;
    const glm::ivec3 a = cell_of(p - glm::vec3(max_radius_)), b = cell_of(p + glm::vec3(max_radius_));
    for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
            for (int x = a.x; x <= b.x; ++x) {
                const int c = cell_index({x, y, z});
                for (int i = start_[std::size_t(c)]; i < start_[std::size_t(c) + 1]; ++i) {
                    const int light = sorted_[std::size_t(i)];
                    const LightSphere& l = lights_[std::size_t(light)];
                    const glm::vec3 d = l.position - p;
                    if (glm::dot(d, d) < l.radius * l.radius &&
                        ls_spot_attenuation(l.spot, d / std::max(std::sqrt(glm::dot(d, d)), 1e-6f)) > 0.0f)
                        visit(light);
                }
            }
}

int LightBuckets::count_at(const glm::vec3& p) const {
    int n = 0;
    visit(p, [&](int) { ++n; });
    return n;
}

void LightBuckets::lights_at(const glm::vec3& p, std::vector<int>& out) const {
    visit(p, [&](int light) { out.push_back(light); });
}

namespace {

// Runs count(i) for i in [0, n) on a few threads; returns the sum and the maximum.
template <typename Count>
std::pair<unsigned long long, int> sum_and_max(std::size_t n, Count&& count) {
    const unsigned threads = std::max(1u, std::min(16u, std::thread::hardware_concurrency()));
    std::vector<unsigned long long> sums(threads, 0);
    std::vector<int> maxima(threads, 0);
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            for (std::size_t i = t; i < n; i += threads) {
                const int c = count(i);
                sums[t] += unsigned(c);
                maxima[t] = std::max(maxima[t], c);
            }
        });
    for (std::thread& w : workers) w.join();
    std::pair<unsigned long long, int> out{0, 0};
    for (unsigned t = 0; t < threads; ++t) {
        out.first += sums[t];
        out.second = std::max(out.second, maxima[t]);
    }
    return out;
}

}  // namespace

CoverageStats count_lights(const std::vector<glm::vec3>& positions, const std::vector<LightSphere>& lights) {
    CoverageStats stats;
    stats.pixels = positions.size();
    if (positions.empty() || lights.empty()) return stats;
    const LightBuckets grid(lights);
    const auto [total, most] =
        sum_and_max(positions.size(), [&](std::size_t i) { return grid.count_at(positions[i]); });
    stats.average = double(total) / double(positions.size());
    stats.max = most;
    return stats;
}

LightsPerPixel lights_per_pixel(const SurfaceImage& surface, const std::vector<LightSphere>& lights) {
    LightsPerPixel out;
    out.width = surface.width;
    out.height = surface.height;
    out.counts.assign(surface.positions.size(), 0);
    out.stats.pixels = surface.covered_count();
    if (out.stats.pixels == 0 || lights.empty()) return out;
    const LightBuckets grid(lights);
    const auto [total, most] = sum_and_max(surface.positions.size(), [&](std::size_t i) {
        return out.counts[i] = surface.covered[i] ? grid.count_at(surface.positions[i]) : 0;
    });
    out.stats.average = double(total) / double(out.stats.pixels);
    out.stats.max = most;
    return out;
}

std::vector<int> lights_reaching_rect(const SurfaceImage& surface, const LightBuckets& grid, PixelRect rect) {
    const int x0 = std::max(rect.x, 0), y0 = std::max(rect.y, 0);
    const int x1 = std::min(rect.x + rect.width, surface.width), y1 = std::min(rect.y + rect.height, surface.height);
    std::vector<int> found;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = surface.index(x, y);
            if (surface.covered[i]) grid.lights_at(surface.positions[i], found);
        }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
}

}  // namespace lucerna
