// A local light's shape, written once for C++ and GLSL (the rules of common/light_grid_geometry.h): the spot cone's
// packed parameters and the light's bounding sphere. Point and spot lights share one record (PointLight in
// common/frame.glsl, lucerna::PointLightGpu): position and radius, colour and falloff, and `spot`, which holds the
// cone so that the shading needs no branch on the light's type:
//   spot.xyz = axis x scale, spot.w = offset, with axis the unit direction the light shines,
//   scale = 1 / max(cos(inner) - cos(outer), 1e-3), offset = -cos(outer) x scale (KHR_lights_punctual's
//   recommended smooth falloff); the angular attenuation is clamp(dot(spot.xyz, -L) + spot.w, 0, 1)^2, with L the
//   unit vector from the surface towards the light.
// A point light has spot = (0, 0, 0, 1): the attenuation is 1 everywhere.
// color.w holds two small integers as one float: the falloff (LIGHT_FALLOFF_*, bit 0) and the light's shadow slot
// plus one (the rest; 0: no shadows), so that a shadowed light needs no extra bytes in the 48-byte record.
// C++ includes <glm/glm.hpp> before this file (src/render/light_shape.hpp).
#ifndef LUCERNA_LIGHT_SHAPE_H
#define LUCERNA_LIGHT_SHAPE_H

#ifdef __cplusplus
namespace lucerna::light_shape {
using namespace glm;
#define LS_FN inline
#else
#define LS_FN
#endif

LS_FN float ls_pack_falloff(int falloff, int shadow_slot) { return float(falloff + 2 * (shadow_slot + 1)); }
LS_FN int ls_falloff(float w) { return int(w) & 1; }
LS_FN int ls_shadow_slot(float w) { return (int(w) >> 1) - 1; }  // -1: the light casts no shadows

LS_FN vec4 ls_point_spot() { return vec4(0.0f, 0.0f, 0.0f, 1.0f); }

// A spot's record from its unit axis and its cone's half angles as cosines (cos_inner >= cos_outer).
LS_FN vec4 ls_spot(vec3 axis, float cos_inner, float cos_outer) {
    float scale = 1.0f / max(cos_inner - cos_outer, 0.001f);
    return vec4(axis * scale, -cos_outer * scale);
}

LS_FN bool ls_is_spot(vec4 spot) { return spot.x != 0.0f || spot.y != 0.0f || spot.z != 0.0f; }

// The cosine of the outer half angle (where the attenuation reaches 0): -offset / scale.
LS_FN float ls_cos_outer(vec4 spot) { return -spot.w / length(vec3(spot)); }

// The angular attenuation towards unit `to_light` (surface -> light).
LS_FN float ls_spot_attenuation(vec4 spot, vec3 to_light) {
    float a = clamp(dot(vec3(spot), -to_light) + spot.w, 0.0f, 1.0f);
    return a * a;
}

// The smallest simple sphere around what a light reaches (xyz centre, w radius): a point light's whole sphere; a
// spot's cone of length `radius` capped by that sphere: for a half angle up to 45 degrees the sphere through the apex
// and the cap's rim, centre at radius / (2 cos) along the axis; wider, the cap's disk (centre radius cos along the
// axis, radius sin), or the whole sphere when the cone opens past 90 degrees.
LS_FN vec4 ls_bounding_sphere(vec4 position_radius, vec4 spot) {
    vec3 p = vec3(position_radius);
    float r = position_radius.w;
    if (!ls_is_spot(spot)) return position_radius;
    vec3 axis = normalize(vec3(spot));
    float c = ls_cos_outer(spot);
    if (c >= 0.70710678f) {
        float half_chord = r / (2.0f * c);
        return vec4(p + axis * half_chord, half_chord);
    }
    if (c > 0.0f) return vec4(p + axis * (r * c), r * sqrt(max(1.0f - c * c, 0.0f)));
    return position_radius;
}

#ifdef __cplusplus
}  // namespace lucerna::light_shape
#endif
#endif
