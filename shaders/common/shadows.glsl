// Shadows (docs/shadows.md). Cascaded shadow maps for one directional light: the cascade a point falls in by its view
// distance, a normal offset against acne, percentage-closer filtering through the hardware depth comparison, and a
// blend into the next cascade near each cascade's end. The cascades are fitted and texel-snapped on the CPU
// (src/render/shadow_cascades.hpp). Point and spot lights: perspective maps in an atlas of tiles in the same texture's
// later layers (a cube's six faces for a point light, one face for a spot; src/render/shadow_atlas.hpp). Both are
// drawn by the shadow step (src/render/passes/shadow_pass.hpp). Included by common/lighting.glsl, so every mode
// shades with these same functions.
#include "common/frame.glsl"

layout(std140, binding = BINDING_SHADOWS) uniform Shadows {  // mirrors lucerna::ShadowUniforms
    mat4 u_shadow_view_proj[MAX_SHADOW_CASCADES];  // world -> the cascade's clip space (orthographic)
    vec4 u_shadow_splits;  // view distance where each cascade ends
    vec4 u_shadow_texel;   // world size of one texel of each cascade
    vec4 u_shadow_params;  // x normal offset (texels), y depth bias (texels), z blend band (share of a cascade), w map size
    uvec4 u_shadow_info;   // x cascades (0: no shadows), y the shadowed directional light's index, z filter width,
                           // w 1: the last cascade fades out at its end (the shadow distance ends before the scene)
};
layout(std140, binding = BINDING_LOCAL_SHADOWS) uniform LocalShadows {  // mirrors lucerna::LocalShadowUniforms
    mat4 u_face_view_proj[MAX_SHADOW_FACES];  // world -> the face's clip space (perspective, from the light)
    vec4 u_face_rect[MAX_SHADOW_FACES];       // xy the tile's corner in its layer (uv), z its size (uv), w the layer
    vec4 u_local_shadow[MAX_SHADOW_LIGHTS];   // per slot: x first face, y faces (6 a cube, 1 a spot), z world size
                                              // of a texel one unit from the light, w the faces' near plane
    vec4 u_local_params;  // x normal offset (texels), y depth bias (texels), z filter width, w layer size (texels)
    uvec4 u_local_count;  // x: the lights with a shadow slot this frame
    uvec4 u_local_light[MAX_SHADOW_LIGHTS / 4];  // their indices in the point-light buffer, by slot, 4 per row
};
layout(binding = UNIT_SHADOW_MAP) uniform sampler2DArrayShadow u_shadow_map;

// Percentage-closer filtering around uv in `layer`: a width x width texel footprint from hardware-compared bilinear
// taps (each weighs 2x2 texels): width 1 is one tap, 3 is 2x2 taps half a texel either side of the point (4
// lookups), 5 is 4x4 taps (16). Taps stay within lo..hi (a tile of the atlas; the whole layer for a cascade).
float shadow_pcf(vec2 uv, float layer, float ref, uint width, float texel_uv, vec2 lo, vec2 hi) {
    int taps = max(int(width) - 1, 1);  // per side
    float first = -0.5 * float(taps - 1);
    float sum = 0.0;
    for (int y = 0; y < taps; ++y)
        for (int x = 0; x < taps; ++x)
            sum += texture(u_shadow_map, vec4(clamp(uv + (vec2(x, y) + first) * texel_uv, lo, hi), layer, ref));
    return sum / float(taps * taps);
}

bool shadows_on() { return u_shadow_info.x > 0u; }

// The cascade for a view distance (the count when it is past the last: unshadowed there).
uint shadow_cascade(float view_distance) {
    uint n = u_shadow_info.x;
    for (uint i = 0u; i < n; ++i)
        if (view_distance < u_shadow_splits[i]) return i;
    return n;
}

// The share of light reaching `p` in cascade `c` (1 lit, 0 shadowed): the point pushed along its normal by a few
// texels of this cascade (more where the light grazes the surface), then percentage-closer filtering.
float shadow_in_cascade(uint c, vec3 p, vec3 N, vec3 L) {
    float texel = u_shadow_texel[c];
    float ndl = clamp(dot(N, L), 0.0, 1.0);
    vec3 offset_p = p + N * (texel * u_shadow_params.x * (1.0 - 0.5 * ndl));
    vec4 clip = u_shadow_view_proj[c] * vec4(offset_p, 1.0);
    vec3 q = clip.xyz / clip.w * 0.5 + 0.5;
    if (q.z >= 1.0) return 1.0;  // beyond the cascade's far plane: nothing behind can shadow it
    // The depth bias in the map's own depth units: y texels of depth (the orthographic depth is linear).
    float bias = u_shadow_params.y * texel / max(abs(1.0 / u_shadow_view_proj[c][2][2]) * 2.0, 1e-6);
    // Outside the layer the border reads lit (the cascade covers what it must).
    return shadow_pcf(q.xy, float(c), q.z - bias, u_shadow_info.z, 1.0 / u_shadow_params.w, vec2(-1.0), vec2(2.0));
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

// The shadow factor of point or spot light `light` at surface point p with normal N (L towards the light): 1 for a
// light without a shadow slot this frame. A point light's face is the major axis of the direction from the light; a
// spot has one face. The normal offset grows with the distance from the light (a texel's world size does); the depth
// bias is converted into the perspective depth at the point's distance along the face's axis (clip w).
float local_shadow(PointLight light, vec3 p, vec3 N, vec3 L) {
    int slot = ls_shadow_slot(light.color.w);
    if (slot < 0) return 1.0;
    vec4 info = u_local_shadow[slot];
    vec3 centre = light.position_radius.xyz;
    float texel = info.z * length(p - centre);
    float ndl = clamp(dot(N, L), 0.0, 1.0);
    vec3 offset_p = p + N * (texel * u_local_params.x * (1.0 - 0.5 * ndl));
    vec3 v = offset_p - centre;
    uint face = uint(info.x);
    if (info.y > 1.5) {  // a cube: +X, -X, +Y, -Y, +Z, -Z
        vec3 a = abs(v);
        uint axis = a.x >= a.y && a.x >= a.z ? 0u : a.y >= a.z ? 1u : 2u;
        face += axis * 2u + (v[axis] < 0.0 ? 1u : 0u);
    }
    vec4 clip = u_face_view_proj[face] * vec4(offset_p, 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 q = clip.xyz / clip.w * 0.5 + 0.5;
    if (q.z >= 1.0) return 1.0;  // beyond the light's radius: it lights nothing there
    // Window depth is f (w - n) / (w (f - n)): its slope at w is n f / ((f - n) w^2).
    float n = info.w, f = light.position_radius.w;
    float bias = u_local_params.y * texel * n * f / max((f - n) * clip.w * clip.w, 1e-12);
    vec4 rect = u_face_rect[face];
    float texel_uv = 1.0 / u_local_params.w;
    // Taps stay inside the tile (its border texels lie past the face, so a tap near a cube's edge reads this face).
    vec2 lo = rect.xy + 0.5 * texel_uv, hi = rect.xy + rect.z - 0.5 * texel_uv;
    return shadow_pcf(rect.xy + clamp(q.xy, 0.0, 1.0) * rect.z, rect.w, q.z - bias, uint(u_local_params.z), texel_uv,
                      lo, hi);
}
