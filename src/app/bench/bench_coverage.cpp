#include "app/bench/bench_coverage.hpp"

#include <algorithm>

#include "render/light_coverage.hpp"
#include "render/renderer.hpp"

namespace lucerna::bench {

float radius_for_average(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, double target,
                         float max_radius) {
    if (positions.empty() || lights.empty()) return max_radius;
    std::vector<glm::vec3> sample;
    const std::size_t stride = std::max<std::size_t>(1, positions.size() / 20000);
    for (std::size_t i = 0; i < positions.size(); i += stride) sample.push_back(positions[i]);
    const auto average = [&](float radius) {
        std::vector<LightSphere> spheres;
        spheres.reserve(lights.size());
        for (const glm::vec3& p : lights) spheres.push_back({p, radius});
        return count_lights(sample, spheres).average;
    };
    float lo = 0.0f, hi = max_radius;
    if (average(hi) <= target) return hi;
    for (int iteration = 0; iteration < 24; ++iteration) {
        const float mid = 0.5f * (lo + hi);
        (average(mid) < target ? lo : hi) = mid;
    }
    return hi;
}

}  // namespace lucerna::bench
