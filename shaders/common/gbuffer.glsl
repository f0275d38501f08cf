// G-buffer layout (16 bytes per pixel, docs/gbuffer.md):
//   0  SRGB8_ALPHA8   albedo.rgb (sRGB)    | a: shininess, high byte of 16 bits
//   1  SRGB8_ALPHA8   specular.rgb (sRGB)  | a: shininess, low byte
//      glTF metallic-roughness surfaces: 0 holds the base colour, 1 metallic, roughness, occlusion, and the
//      shininess code 65535 (both alpha bytes 255, which Blinn-Phong never writes) marks the model
//   2  RG16           octahedral normal (world space, 16 bits per component)
//   depth DEPTH32F    position is reconstructed from it
#include "common/frame.glsl"
#include "common/surface.glsl"

const float GBUFFER_MAX_SHININESS = 2048.0;

vec2 oct_sign(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec2 encode_normal(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 p = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * oct_sign(n.xy);
    return p * 0.5 + 0.5;
}

vec3 decode_normal(vec2 e) {
    vec2 f = e * 2.0 - 1.0;
    vec3 n = vec3(f, 1.0 - abs(f.x) - abs(f.y));
    float t = clamp(-n.z, 0.0, 1.0);
    n.xy -= t * oct_sign(n.xy);
    return normalize(n);
}

// Shininess in 16 bits split over two 8-bit alpha channels (0.03 steps up to 2048).
vec2 encode_shininess(float s) {
    // 65535 is the metallic-roughness marker: Blinn-Phong stops one step short of it.
    float q = min(floor(clamp(s / GBUFFER_MAX_SHININESS, 0.0, 1.0) * 65535.0 + 0.5), 65534.0);
    float hi = floor(q / 256.0);
    return vec2(hi, q - hi * 256.0) / 255.0;
}

float decode_shininess(float hi, float lo) {
    float q = floor(hi * 255.0 + 0.5) * 256.0 + floor(lo * 255.0 + 0.5);
    return q / 65535.0 * GBUFFER_MAX_SHININESS;
}

// MSAA: the G-buffer is multisampled. A pixel's samples that lie on one surface hold the same values (the G-buffer
// pass shades once per pixel and triangle), so a pass shading the pixel once reads sample 0 (and the mean depth of its
// samples, the depth at the pixel centre on a plane); PER_SAMPLE passes (the pixels whose samples differ, marked in
// the stencil) run once per sample and read their own.
#ifdef MSAA
layout(binding = UNIT_GBUFFER_ALBEDO) uniform sampler2DMS u_gbuffer_albedo;
layout(binding = UNIT_GBUFFER_SPECULAR) uniform sampler2DMS u_gbuffer_specular;
layout(binding = UNIT_GBUFFER_NORMAL) uniform sampler2DMS u_gbuffer_normal;
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2DMS u_gbuffer_depth;
#ifdef PER_SAMPLE
#define GBUFFER_SAMPLE gl_SampleID
#else
#define GBUFFER_SAMPLE 0
#endif
#define GBUFFER_FETCH(map, pixel) texelFetch(map, pixel, GBUFFER_SAMPLE)
#else
layout(binding = UNIT_GBUFFER_ALBEDO) uniform sampler2D u_gbuffer_albedo;
layout(binding = UNIT_GBUFFER_SPECULAR) uniform sampler2D u_gbuffer_specular;
layout(binding = UNIT_GBUFFER_NORMAL) uniform sampler2D u_gbuffer_normal;
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2D u_gbuffer_depth;
#define GBUFFER_FETCH(map, pixel) texelFetch(map, pixel, 0)
#endif

// The depth a pass shades the pixel (or, PER_SAMPLE, the sample) at.
float gbuffer_depth(ivec2 pixel) {
#if defined(MSAA) && !defined(PER_SAMPLE)
    // Where any sample is background the pixel is marked (it never reaches here but as all background).
    int n = textureSamples(u_gbuffer_depth);
    float sum = 0.0;
    for (int i = 0; i < n; ++i) sum += texelFetch(u_gbuffer_depth, pixel, i).r;
    return sum / float(n);
#else
    return GBUFFER_FETCH(u_gbuffer_depth, pixel).r;
#endif
}

// The window position that depth belongs to: the pixel centre, or PER_SAMPLE the sample's position. A macro, not a
// function: it names fragment-only built-ins, and compute shaders include this file too (it expands only where used).
#ifdef PER_SAMPLE
#define gbuffer_frag_coord() (floor(gl_FragCoord.xy) + gl_SamplePosition)
#else
#define gbuffer_frag_coord() (gl_FragCoord.xy)
#endif

// World position of a pixel from its depth.
vec3 reconstruct_position(vec2 frag_coord, float depth) {
    vec4 ndc = vec4(frag_coord * u_viewport.zw * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    vec4 world = u_inv_view_proj * ndc;
    return world.xyz / world.w;
}

// The surface stored at a pixel (the same Surface the forward pass shades).
Surface gbuffer_surface(ivec2 pixel, vec2 frag_coord, float depth) {
    vec4 a = GBUFFER_FETCH(u_gbuffer_albedo, pixel);
    vec4 s = GBUFFER_FETCH(u_gbuffer_specular, pixel);
    Surface surface;
    surface.albedo = a.rgb;
    surface.specular = s.rgb;
    surface.shininess = max(decode_shininess(a.a, s.a), 1.0);
    surface.normal = decode_normal(GBUFFER_FETCH(u_gbuffer_normal, pixel).xy);
    surface.position = reconstruct_position(frag_coord, depth);
    surface.emission = vec3(0.0);
    surface.opacity = 1.0;
    surface.model = surface_model(a.a == 1.0 && s.a == 1.0);
    if (surface.model == MODEL_METALLIC_ROUGHNESS) {
        surface.metallic = s.r;
        surface.roughness = s.g;
        surface.occlusion = s.b;
        surface.specular = vec3(0.04);  // materials with other F0s or weights are drawn forward
        surface.specular_weight = 1.0;
        surface.shininess = 1.0;
    } else {
        surface.specular_weight = 1.0;
        surface.metallic = 0.0;
        surface.roughness = 0.0;
        surface.occlusion = 1.0;
    }
    return surface;
}
