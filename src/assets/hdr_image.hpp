#pragma once
// PLACEHOLDER (replaced by branch env-cpu at merge).
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace lucerna {
struct FloatImage {
    int width = 0, height = 0;
    std::vector<float> rgb;
    bool empty() const { return width <= 0 || height <= 0; }
    glm::vec3 at(int x, int y) const {
        const float* p = rgb.data() + (std::size_t(y) * width + x) * 3;
        return {p[0], p[1], p[2]};
    }
};
}  // namespace lucerna
