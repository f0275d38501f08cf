#include "app/bench/light_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "render/renderer.hpp"

namespace lucerna::bench {

std::vector<glm::vec3> visible_positions(const std::vector<float>& depth, int width, int height,
                                         const glm::mat4& inv_view_proj) {
    std::vector<glm::vec3> positions;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float d = depth[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            if (!(d < 1.0f)) continue;
            // Pixel centre, as gl_FragCoord; depth range [0, 1] -> NDC [-1, 1] (no glClipControl).
            const glm::vec4 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                                (float(y) + 0.5f) / float(height) * 2.0f - 1.0f, d * 2.0f - 1.0f, 1.0f);
            const glm::vec4 world = inv_view_proj * ndc;
            positions.emplace_back(glm::vec3(world) / world.w);
        }
    return positions;
}

std::vector<float> read_depth(const Renderer& renderer) {
    const int w = renderer.width(), h = renderer.height();
    std::vector<float> depth(std::size_t(w) * std::size_t(h));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(renderer.target().framebuffer().depth().id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                      GLsizei(depth.size() * sizeof(float)), depth.data());
    return depth;
}

namespace {

// Lights bucketed in a uniform grid of cells at least `radius` wide: a position only tests the cells its sphere
// touches. With large radii the grid degenerates to a few cells and the count to brute force, which is still exact.
class LightGrid {
public:
    LightGrid(const std::vector<glm::vec3>& lights, float radius) : lights_(lights), radius_(radius) {
        lo_ = glm::vec3(1e30f);
        glm::vec3 hi(-1e30f);
        for (const glm::vec3& p : lights) {
            lo_ = glm::min(lo_, p);
            hi = glm::max(hi, p);
        }
        const glm::vec3 extent = glm::max(hi - lo_, glm::vec3(1e-6f));
        cell_ = std::max(radius, glm::max(extent.x, glm::max(extent.y, extent.z)) / 64.0f);
        for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, int(std::ceil(extent[a] / cell_)) + 1);
        std::vector<int> counts(std::size_t(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
        for (const glm::vec3& p : lights) ++counts[std::size_t(cell_index(cell_of(p))) + 1];
        for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
        start_ = counts;
        sorted_.resize(lights.size());
        for (const glm::vec3& p : lights) sorted_[std::size_t(counts[std::size_t(cell_index(cell_of(p)))]++)] = p;
    }

    int count(const glm::vec3& p) const {
        const float r2 = radius_ * radius_;
        glm::ivec3 a = cell_of(p - glm::vec3(radius_)), b = cell_of(p + glm::vec3(radius_));
        int n = 0;
        for (int z = a.z; z <= b.z; ++z)
            for (int y = a.y; y <= b.y; ++y)
                for (int x = a.x; x <= b.x; ++x) {
                    const int c = cell_index({x, y, z});
                    for (int i = start_[std::size_t(c)]; i < start_[std::size_t(c) + 1]; ++i) {
                        const glm::vec3 d = sorted_[std::size_t(i)] - p;
                        n += glm::dot(d, d) < r2;
                    }
                }
        return n;
    }

private:
    glm::ivec3 cell_of(const glm::vec3& p) const {
        glm::ivec3 c(glm::floor((p - lo_) / cell_));
        return glm::clamp(c, glm::ivec3(0), glm::ivec3(dims_[0] - 1, dims_[1] - 1, dims_[2] - 1));
    }
    int cell_index(const glm::ivec3& c) const { return (c.z * dims_[1] + c.y) * dims_[0] + c.x; }

    const std::vector<glm::vec3>& lights_;
    float radius_;
    glm::vec3 lo_;
    float cell_ = 1;
    int dims_[3] = {1, 1, 1};
    std::vector<int> start_;
    std::vector<glm::vec3> sorted_;
};

}  // namespace

Coverage count_lights(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, float radius) {
    Coverage coverage;
    coverage.pixels = positions.size();
    if (positions.empty() || lights.empty()) return coverage;
    const LightGrid grid(lights, radius);
    const unsigned threads = std::max(1u, std::min(16u, std::thread::hardware_concurrency()));
    std::vector<unsigned long long> sums(threads, 0);
    std::vector<int> maxima(threads, 0);
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            for (std::size_t i = t; i < positions.size(); i += threads) {
                const int n = grid.count(positions[i]);
                sums[t] += unsigned(n);
                maxima[t] = std::max(maxima[t], n);
            }
        });
    for (std::thread& w : workers) w.join();
    unsigned long long total = 0;
    for (unsigned t = 0; t < threads; ++t) {
        total += sums[t];
        coverage.max = std::max(coverage.max, maxima[t]);
    }
    coverage.average = double(total) / double(positions.size());
    return coverage;
}

float radius_for_average(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, double target,
                         float max_radius) {
    if (positions.empty() || lights.empty()) return max_radius;
    std::vector<glm::vec3> sample;
    const std::size_t stride = std::max<std::size_t>(1, positions.size() / 20000);
    for (std::size_t i = 0; i < positions.size(); i += stride) sample.push_back(positions[i]);
    float lo = 0.0f, hi = max_radius;
    if (count_lights(sample, lights, hi).average <= target) return hi;
    for (int iteration = 0; iteration < 24; ++iteration) {
        const float mid = 0.5f * (lo + hi);
        (count_lights(sample, lights, mid).average < target ? lo : hi) = mid;
    }
    return hi;
}

}  // namespace lucerna::bench
