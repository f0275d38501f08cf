// FXAA, written here after Timothy Lottes' FXAA 3.11 "quality" algorithm (NVIDIA 2011): find pixels on a luma edge,
// tell whether the edge runs across or along the pixel rows, walk along it both ways to its ends, and sample the
// picture shifted across the edge by how far the pixel is from the nearer end (a long, shallow edge gets a smooth
// ramp); pixels whose luma stands out of their neighbourhood (sub-pixel features) are blended as well. Luma comes
// from the step's first draw (fxaa_luma.frag, perceptual, R8); the picture is read through its sRGB decode, so the
// final blend is bilinear in linear light.
#include "common/bindings.h"

layout(binding = UNIT_PICTURE) uniform sampler2D u_picture;
layout(binding = UNIT_FXAA_LUMA) uniform sampler2D u_luma;
uniform vec2 u_texel;  // 1 / picture size

layout(location = 0) out vec4 o_color;

// FXAA 3.11's fastest quality preset, 10 (3 search steps each way: 1.5, 3 and a long jump of 12 pixels), and its
// default thresholds.
const float kEdgeThreshold = 0.166;      // contrast (share of the local maximum) below which nothing is done
const float kEdgeThresholdMin = 0.0833;  // and an absolute floor, so dark noise stays untouched
const float kSubpixel = 0.75;            // how much sub-pixel aliasing is removed (0 none, 1 softest)
const int kSteps = 3;
const float kStepSize[kSteps] = float[](1.5, 3.0, 12.0);

float luma_at(vec2 uv) {  // between pixels: bilinear
    return textureLod(u_luma, uv, 0.0).r;
}
float luma_near(ivec2 p, ivec2 offset) {  // a neighbour: fetched, no filtering
    return texelFetch(u_luma, clamp(p + offset, ivec2(0), textureSize(u_luma, 0) - 1), 0).r;
}

void main() {
    vec2 uv = gl_FragCoord.xy * u_texel;  // the pixel's centre
    ivec2 p = ivec2(gl_FragCoord.xy);
    float m = texelFetch(u_luma, p, 0).r;
    float n = luma_near(p, ivec2(0, 1)), s = luma_near(p, ivec2(0, -1));
    float e = luma_near(p, ivec2(1, 0)), w = luma_near(p, ivec2(-1, 0));
    float hi = max(m, max(max(n, s), max(e, w))), lo = min(m, min(min(n, s), min(e, w)));
    float range = hi - lo;
    if (range < max(kEdgeThresholdMin, hi * kEdgeThreshold)) {
        o_color = texelFetch(u_picture, p, 0);
        return;
    }
    float ne = luma_near(p, ivec2(1, 1)), sw = luma_near(p, ivec2(-1, -1));
    float nw = luma_near(p, ivec2(-1, 1)), se = luma_near(p, ivec2(1, -1));

    // Sub-pixel aliasing: how far the centre is from its neighbourhood's (weighted) average, against the contrast.
    float average = (2.0 * (n + s + e + w) + (ne + nw + se + sw)) / 12.0;
    float sub = smoothstep(0.0, 1.0, clamp(abs(average - m) / range, 0.0, 1.0));
    float sub_offset = sub * sub * kSubpixel;

    // A horizontal edge (luma changing from row to row) when the second differences across rows dominate.
    float across_rows = abs(-2.0 * w + nw + sw) + 2.0 * abs(-2.0 * m + n + s) + abs(-2.0 * e + ne + se);
    float across_columns = abs(-2.0 * n + nw + ne) + 2.0 * abs(-2.0 * m + e + w) + abs(-2.0 * s + sw + se);
    bool horizontal = across_rows >= across_columns;

    // The side of the pixel the edge is on: the neighbour with the steeper gradient.
    float l1 = horizontal ? s : w, l2 = horizontal ? n : e;
    float g1 = l1 - m, g2 = l2 - m;
    bool first_steeper = abs(g1) >= abs(g2);
    float gradient = 0.25 * max(abs(g1), abs(g2));
    float step_across = horizontal ? u_texel.y : u_texel.x;
    float edge_luma;
    if (first_steeper) {
        step_across = -step_across;
        edge_luma = 0.5 * (l1 + m);
    } else {
        edge_luma = 0.5 * (l2 + m);
    }

    // Walk along the edge, half a pixel towards it, both ways until the luma leaves the edge's average.
    vec2 on_edge = uv + (horizontal ? vec2(0.0, 0.5 * step_across) : vec2(0.5 * step_across, 0.0));
    vec2 along = horizontal ? vec2(u_texel.x, 0.0) : vec2(0.0, u_texel.y);
    vec2 uv1 = on_edge - along * kStepSize[0], uv2 = on_edge + along * kStepSize[0];
    float end1 = luma_at(uv1) - edge_luma, end2 = luma_at(uv2) - edge_luma;
    bool done1 = abs(end1) >= gradient, done2 = abs(end2) >= gradient;
    for (int i = 1; i < kSteps && !(done1 && done2); ++i) {
        if (!done1) {
            uv1 -= along * kStepSize[i];
            end1 = luma_at(uv1) - edge_luma;
            done1 = abs(end1) >= gradient;
        }
        if (!done2) {
            uv2 += along * kStepSize[i];
            end2 = luma_at(uv2) - edge_luma;
            done2 = abs(end2) >= gradient;
        }
    }
    float d1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    float d2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    bool nearer1 = d1 < d2;
    float offset = 0.5 - min(d1, d2) / (d1 + d2);
    // Only where the luma at the nearer end goes the other way from the centre's (else the pixel is past the edge's
    // step and stays as it is).
    bool centre_darker = m < edge_luma;
    bool ramp = ((nearer1 ? end1 : end2) < 0.0) != centre_darker;
    float shift = max(ramp ? offset : 0.0, sub_offset);
    vec2 at = uv + (horizontal ? vec2(0.0, shift * step_across) : vec2(shift * step_across, 0.0));
    o_color = textureLod(u_picture, at, 0.0);
}
