#pragma once
// The bench's side of light coverage: the final depth buffer read back, and the light radius chosen for a target
// number of lights per covered pixel. The exact count itself is render/light_coverage (the culling reference).
#include <glm/glm.hpp>
#include <vector>

namespace lucerna {}

namespace lucerna::bench {

// The renderer's final depth buffer (GL_DEPTH_COMPONENT32F), rows bottom-up.

// The radius (one for every light) whose average over `positions` is closest to `target` lights per position, by
// bisection on a subsample, no larger than `max_radius`.
float radius_for_average(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, double target,
                         float max_radius);

}  // namespace lucerna::bench
