// Cascaded shadow maps for one directional light (docs/shadows.md): the cascade a point falls in by its view
// distance, a normal offset against acne, percentage-closer filtering through the hardware depth comparison, and a
// blend into the next cascade near each cascade's end. The cascades are fitted and texel-snapped on the CPU
// (src/render/shadow_cascades.hpp); the map is drawn by the shadow step (src/render/passes/shadow_pass.hpp).
// Included by common/lighting.glsl, so every mode shades with these same functions.
#include "common/frame.glsl"

layout(std140, binding = BINDING_SHADOWS) uniform Shadows {  // mirrors lucerna::ShadowUniforms
    mat4 u_shadow_view_proj[MAX_SHADOW_CASCADES];  // world -> the cascade's clip space (orthographic)
    vec4 u_shadow_splits;  // view distance where each cascade ends
    vec4 u_shadow_texel;   // world size of one texel of each cascade
    vec4 u_shadow_params;  // x normal offset (texels), y depth bias (texels), z blend band (share of a cascade), w map size
    uvec4 u_shadow_info;   // x cascades (0: no shadows), y the shadowed directional light's index, z filter width,
                           // w 1: the last cascade fades out at its end (the shadow distance ends before the scene)
};
layout(binding = UNIT_SHADOW_MAP) uniform sampler2DArrayShadow u_shadow_map;

bool shadows_on() { return u_shadow_info.x > 0u; }

// The cascade for a view distance (the count when it is past the last: unshadowed there).
uint shadow_cascade(float view_distance) {
    uint n = u_shadow_info.x;
    for (uint i = 0u; i < n; ++i)
        if (view_distance < u_shadow_splits[i]) return i;
    return n;
}

// The share of light reaching `p` in cascade `c` (1 lit, 0 shadowed): the point pushed along its normal by a few
// texels of this cascade (more where the light grazes the surface), then percentage-closer filtering over a width x
// width texel footprint from hardware-compared bilinear taps (each weighs 2x2 texels): width 1 is one tap, 3 is 2x2
// taps half a texel either side of the point (4 lookups), 5 is 4x4 taps (16).
float shadow_in_cascade(uint c, vec3 p, vec3 N, vec3 L) {
    float texel = u_shadow_texel[c];
    float ndl = clamp(dot(N, L), 0.0, 1.0);
    vec3 offset_p = p + N * (texel * u_shadow_params.x * (1.0 - 0.5 * ndl));
    vec4 clip = u_shadow_view_proj[c] * vec4(offset_p, 1.0);
    vec3 q = clip.xyz / clip.w * 0.5 + 0.5;
    if (q.z >= 1.0) return 1.0;  // beyond the cascade's far plane: nothing behind can shadow it
    // The depth bias in the map's own depth units: y texels of depth (the orthographic depth is linear).
    float bias = u_shadow_params.y * texel / max(abs(1.0 / u_shadow_view_proj[c][2][2]) * 2.0, 1e-6);
    float ref = q.z - bias;
    int taps = max(int(u_shadow_info.z) - 1, 1);  // per side
    float step_uv = 1.0 / u_shadow_params.w;
    float first = -0.5 * float(taps - 1);
    float sum = 0.0;
    for (int y = 0; y < taps; ++y)
        for (int x = 0; x < taps; ++x)
            sum += texture(u_shadow_map, vec4(q.xy + (vec2(x, y) + first) * step_uv, float(c), ref));
    return sum / float(taps * taps);
}

// The shadow factor of directional light `light` at surface point p with normal N (towards the light L).
float directional_shadow(uint light, vec3 p, vec3 N, vec3 L) {
    if (!shadows_on() || light != u_shadow_info.y) return 1.0;
    float d = -(u_view * vec4(p, 1.0)).z;
    uint c = shadow_cascade(d);
    if (c >= u_shadow_info.x) return 1.0;
    float s = shadow_in_cascade(c, p, N, L);
    // Near the cascade's end, fade into the next one (or, where the shadow distance ends before the scene, into no
    // shadow) so no step shows.
    bool last = c + 1u >= u_shadow_info.x;
    if (last && u_shadow_info.w == 0u) return s;
    float start = c == 0u ? 0.0 : u_shadow_splits[c - 1u];
    float end = u_shadow_splits[c];
    float band = (end - start) * u_shadow_params.z;
    float t = band > 0.0 ? clamp((d - (end - band)) / band, 0.0, 1.0) : 0.0;
    if (t > 0.0) {
        float next = last ? 1.0 : shadow_in_cascade(c + 1u, p, N, L);
        s = mix(s, next, t);
    }
    return s;
}
