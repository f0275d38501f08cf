// Blinn-Phong, in linear colour. The one implementation both forward and deferred paths include.
// Mirrored on the CPU by tests/support/blinn_phong.hpp for probe-pixel tests.
#include "common/frame.glsl"
#include "common/surface.glsl"

vec3 blinn_phong(Surface s, vec3 L, vec3 radiance, vec3 V) {
    float ndl = max(dot(s.normal, L), 0.0);
    vec3 H = normalize(L + V);
    float spec = ndl > 0.0 ? pow(max(dot(s.normal, H), 0.0), s.shininess) : 0.0;
    return (s.albedo * ndl + s.specular * spec) * radiance;
}

// Smooth window that reaches exactly zero at the radius, so a light affects only pixels inside its sphere.
float point_attenuation(float distance, float radius) {
    float x = distance / radius;
    float w = clamp(1.0 - x * x, 0.0, 1.0);
    return w * w;
}

vec3 shade_point_light(Surface s, PointLight light, vec3 V) {
    vec3 to_light = light.position_radius.xyz - s.position;
    float d = length(to_light);
    float att = point_attenuation(d, light.position_radius.w);
    if (att <= 0.0) return vec3(0.0);
    return blinn_phong(s, to_light / max(d, 1e-6), light.color.rgb * att, V);
}

bool point_light_reaches(Surface s, PointLight light) {
    return distance(light.position_radius.xyz, s.position) < light.position_radius.w;
}

// Ambient, emission and every directional light.
vec3 shade_ambient_directional(Surface s, vec3 V) {
    vec3 c = u_ambient.rgb * s.albedo + s.emission;
    for (uint i = 0u; i < u_counts.y; ++i) c += blinn_phong(s, normalize(u_dir_direction[i].xyz), u_dir_color[i].rgb, V);
    return c;
}

vec3 view_vector(vec3 position) { return normalize(u_camera_pos.xyz - position); }
