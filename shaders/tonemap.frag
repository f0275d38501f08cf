// Exposure and tone mapping, the frame's last pass: the linear HDR target (RGBA16F) into the sRGB output, which
// encodes on write. Runs only when exposure != 0 or a tone map is chosen, and never for debug views.
// MSAA (the resolve step): the multisampled colour, each sample exposed, tone mapped and clamped to the display's
// range, then the samples averaged in linear light. Tone mapping before averaging keeps an edge between a bright
// highlight and a dark surface as smooth as one between mid tones (averaging HDR values first lets one sample of
// 20.0 turn the whole pixel white). Without HDR the same step averages the sRGB samples in linear light.
#include "common/bindings.h"

#ifdef MSAA
layout(binding = UNIT_HDR_COLOR) uniform sampler2DMS u_hdr;
#else
layout(binding = UNIT_HDR_COLOR) uniform sampler2D u_hdr;
#endif
uniform float u_exposure_scale;  // 2^EV
uniform int u_tonemap;           // TONEMAP_*

layout(location = 0) out vec4 o_color;

// ACES filmic, Stephen Hill's fit of the RRT + ODT (sRGB primaries in and out).
vec3 tonemap_aces(vec3 c) {
    const mat3 to_aces = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 from_aces = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    c = to_aces * c;
    vec3 a = c * (c + 0.0245786) - 0.000090537;
    vec3 b = c * (0.983729 * c + 0.4329510) + 0.238081;
    return clamp(from_aces * (a / b), 0.0, 1.0);
}

// Khronos PBR Neutral: colours below 0.76 pass unchanged (after a small toe offset), highlights compress to 1 and
// desaturate towards white.
vec3 tonemap_khronos_neutral(vec3 c) {
    const float start = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(c.r, min(c.g, c.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    float peak = max(c.r, max(c.g, c.b));
    if (peak < start) return c;
    const float d = 1.0 - start;
    float new_peak = 1.0 - d * d / (peak + d - start);
    c *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(c, vec3(new_peak), g);
}

vec3 display(vec3 hdr) {
    vec3 c = max(hdr, vec3(0.0)) * u_exposure_scale;
    if (u_tonemap == TONEMAP_ACES) c = tonemap_aces(c);
    else if (u_tonemap == TONEMAP_KHRONOS_NEUTRAL) c = tonemap_khronos_neutral(c);
    return c;
}

void main() {
#ifdef MSAA
    int n = textureSamples(u_hdr);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < n; ++i) {
        vec4 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), i);
        sum += vec4(clamp(display(hdr.rgb), 0.0, 1.0), hdr.a);
    }
    o_color = sum / float(n);
#else
    vec4 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0);
    o_color = vec4(display(hdr.rgb), hdr.a);
#endif
}
