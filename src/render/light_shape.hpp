#pragma once
// The spot cone's packing and a local light's bounding sphere, shared with GLSL (shaders/common/light_shape.h).
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "common/light_shape.h"  // needs glm first

namespace lucerna {
using light_shape::ls_bounding_sphere;
using light_shape::ls_falloff;
using light_shape::ls_pack_falloff;
using light_shape::ls_point_spot;
using light_shape::ls_shadow_slot;
using light_shape::ls_spot;
using light_shape::ls_spot_attenuation;

// A spot's record from its axis (any length but 0) and half angles in radians, kept to 0 <= inner <= outer <= pi/2.
inline glm::vec4 spot_record(glm::vec3 axis, float inner, float outer) {
    outer = std::clamp(outer, 0.0f, 1.57079633f);
    inner = std::clamp(inner, 0.0f, outer);
    return ls_spot(glm::normalize(axis), std::cos(inner), std::cos(outer));
}
}  // namespace lucerna
