#pragma once
// The CPU twin of the glTF BRDF in shaders/common/lighting.glsl (glTF 2.0 specification, appendix B), for
// probe-pixel tests. Written from the specification's formulas, in double precision.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "support/point_falloff.hpp"

namespace lucerna::test {

struct CpuPbrSurface {
    glm::dvec3 position, normal, base_color;
    double metallic = 1.0, roughness = 1.0, occlusion = 1.0;
    glm::dvec3 emission{0.0};
    // KHR_materials_specular's weight (the F0 stays 0.04 here).
    double specular_weight = 1.0;
    // KHR_materials_clearcoat: weight 0 = no coat; its normal is `normal`.
    double clearcoat = 0.0, clearcoat_roughness = 0.0;
};

inline double cpu_ggx_specular(double ndl, double ndv, double ndh, double alpha) {
    constexpr double pi = 3.14159265358979323846;
    const double a2 = std::max(alpha * alpha, 1e-8);
    const double d = ndh * ndh * (a2 - 1.0) + 1.0;
    const double vis =
        0.5 / (ndl * std::sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * std::sqrt(ndl * ndl * (1.0 - a2) + a2));
    return a2 / (pi * d * d) * vis;
}

// The clearcoat's share of what leaves the surface: clearcoat x Schlick(0.04, N.V) (the spec's fresnel_coat).
inline double cpu_clearcoat_weight(const CpuPbrSurface& s, glm::dvec3 eye) {
    const double ndv = std::clamp(glm::dot(s.normal, glm::normalize(eye - s.position)), 0.0, 1.0);
    return s.clearcoat * (0.04 + 0.96 * std::pow(1.0 - ndv, 5.0));
}

inline glm::dvec3 cpu_gltf_brdf(const CpuPbrSurface& s, glm::dvec3 L, glm::dvec3 radiance, glm::dvec3 eye) {
    constexpr double pi = 3.14159265358979323846;
    const glm::dvec3 N = s.normal, V = glm::normalize(eye - s.position);
    const double ndl = glm::dot(N, L);
    if (ndl <= 0.0) return glm::dvec3(0.0);
    const double ndv = std::max(std::abs(glm::dot(N, V)), 1e-4);
    const glm::dvec3 H = glm::normalize(L + V);
    const double ndh = std::max(glm::dot(N, H), 0.0), vdh = std::max(glm::dot(V, H), 0.0);
    const double x = std::pow(1.0 - vdh, 5.0);
    const glm::dvec3 F = glm::mix(s.specular_weight * (0.04 + 0.96 * x) * glm::dvec3(1.0),
                                  s.base_color + (1.0 - s.base_color) * x, s.metallic);
    const glm::dvec3 diffuse = (1.0 - F) * (1.0 - s.metallic) * s.base_color / pi;
    const glm::dvec3 base = (diffuse + F * cpu_ggx_specular(ndl, ndv, ndh, s.roughness * s.roughness)) * radiance * ndl;
    if (s.clearcoat <= 0.0) return base;
    const glm::dvec3 coat =
        cpu_ggx_specular(ndl, ndv, ndh, s.clearcoat_roughness * s.clearcoat_roughness) * radiance * ndl;
    return glm::mix(base, coat, cpu_clearcoat_weight(s, eye));
}

inline glm::dvec3 cpu_gltf_point_light(const CpuPbrSurface& s, glm::dvec3 light_pos, double radius, glm::dvec3 color,
                                       glm::dvec3 eye, CpuFalloff falloff = CpuFalloff::Window) {
    const glm::dvec3 to_light = light_pos - s.position;
    const double d = glm::length(to_light);
    return cpu_gltf_brdf(s, to_light / d, color * cpu_point_falloff(d, radius, falloff), eye);
}

}  // namespace lucerna::test
