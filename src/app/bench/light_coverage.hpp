#pragma once
// How many point lights reach each visible pixel, counted exactly on the CPU: the final target's depth buffer is
// read back, every covered pixel's world position is rebuilt with the inverse view-projection (as the deferred
// pass does) and every light within its radius is counted (distance < radius, as the shaders' cut-off).
#include <glm/glm.hpp>
#include <vector>

namespace lucerna {
class Renderer;
}

namespace lucerna::bench {

// World positions of the pixels with geometry (depth < 1), from a depth buffer of width x height, rows bottom-up.
std::vector<glm::vec3> visible_positions(const std::vector<float>& depth, int width, int height,
                                         const glm::mat4& inv_view_proj);
// The renderer's final depth buffer (GL_DEPTH_COMPONENT32F), rows bottom-up.
std::vector<float> read_depth(const Renderer& renderer);

struct Coverage {
    std::size_t pixels = 0;  // covered pixels counted
    double average = 0;      // lights per covered pixel
    int max = 0;             // most lights on one pixel
};

// All lights share one radius. Exhaustive over every position (a uniform grid only skips far cells), threaded.
Coverage count_lights(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, float radius);

// The radius whose average is closest to `target` lights per pixel (bisection on a subsample of the positions),
// no larger than `max_radius`.
float radius_for_average(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& lights, double target,
                         float max_radius);

}  // namespace lucerna::bench
