#pragma once
// The CPU twin of shaders/common/lighting.glsl, for probe-pixel tests. Written from the formulas, not from the
// shader's text, so a wrong shader does not agree with it by construction.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "support/point_falloff.hpp"

namespace lucerna::test {

struct CpuSurface {
    glm::dvec3 position, normal, albedo, specular;
    double shininess = 32.0;
};

inline glm::dvec3 cpu_blinn_phong(const CpuSurface& s, glm::dvec3 L, glm::dvec3 radiance, glm::dvec3 eye) {
    const glm::dvec3 V = glm::normalize(eye - s.position);
    const double ndl = std::max(glm::dot(s.normal, L), 0.0);
    const glm::dvec3 H = glm::normalize(L + V);
    const double spec = ndl > 0.0 ? std::pow(std::max(glm::dot(s.normal, H), 0.0), s.shininess) : 0.0;
    return (s.albedo * ndl + s.specular * spec) * radiance;
}

// Point light whose falloff reaches zero at the radius.
inline glm::dvec3 cpu_point_light(const CpuSurface& s, glm::dvec3 light_pos, double radius, glm::dvec3 color,
                                  glm::dvec3 eye, CpuFalloff falloff = CpuFalloff::Window) {
    const glm::dvec3 to_light = light_pos - s.position;
    const double d = glm::length(to_light);
    return cpu_blinn_phong(s, to_light / d, color * cpu_point_falloff(d, radius, falloff), eye);
}

}  // namespace lucerna::test
