// Deferred MSAA, the classification: marks (stencil bit 1; the pass draws with Stencil::Mark) the pixels whose
// samples do not all lie on one surface, which the deferred steps then shade per sample; the rest are shaded once.
// Samples of one triangle in a pixel hold the same G-buffer values (the G-buffer pass shades once per pixel and
// triangle), so the test compares every sample with sample 0:
//   - coverage: some samples are background and others are not;
//   - depth: the samples' window depths do not lie on one plane (window depth is affine in x, y over a triangle):
//     with 4 or more samples, a least-squares plane through them leaves a residual above 1% of their depth range
//     (u_plane_fit is the fit's matrix for the driver's sample positions, made on the CPU); with 2, the step between
//     them is more than twice what the depth's slope across neighbouring pixels explains. A slanted plane passes at
//     any angle and resolution; a surface in front of another does not;
//   - normal: more than ~5 degrees apart (creases, the seams of flat-shaded meshes);
//   - material: albedo, specular or shininess (the alpha bytes) beyond 1.5/255.
// The marked pixels are also appended to a list (BINDING_MSAA_EDGES), from which the per-sample steps draw one point
// per pixel: only those pixels run the per-sample shader (its length is FrameStats::msaa_edge_pixels).
// Only ever built for a multisampled G-buffer (the plan adds MSAA; so does this, for a build of the file alone).
#ifndef MSAA
#define MSAA
#endif
#include "common/gbuffer.glsl"

layout(std430, binding = BINDING_MSAA_EDGES) buffer MsaaEdges {
    uint u_edge_count;  // a DrawArraysIndirectCommand: count, instance count (1), first, base instance
    uint u_edge_instances, u_edge_first, u_edge_base_instance;
    uint u_edge_pixels[];
};

const float kPlaneTolerance = 0.01;  // of the samples' depth range
const float kDepthFloor = 1e-6;      // window depth: ~16 float steps below 1, what the rasterizer's rounding may leave
const float kNormalCos = 0.996;
const float kMaterialTolerance = 1.5 / 255.0;

uniform vec2 u_sample_positions[8];  // within the pixel, 0..1 (glGetMultisamplefv)
uniform mat3 u_plane_fit;            // inverse of the normal equations' matrix of a plane z = a x + b y + c

// Whether the samples' depths lie off one plane (all samples are on geometry).
bool depth_breaks(ivec2 pixel, int n, float d0, float slope) {
    if (n < 4) {
        float d1 = texelFetch(u_gbuffer_depth, pixel, 1).r;
        return abs(d1 - d0) > 2.0 * slope * length(u_sample_positions[1] - u_sample_positions[0]) + kDepthFloor;
    }
    vec3 moments = vec3(0.0);  // sums of x z, y z, z
    float lo = d0, hi = d0;
    for (int i = 0; i < n; ++i) {
        float d = texelFetch(u_gbuffer_depth, pixel, i).r;
        moments += vec3(u_sample_positions[i], 1.0) * d;
        lo = min(lo, d);
        hi = max(hi, d);
    }
    vec3 plane = u_plane_fit * moments;
    float tolerance = kPlaneTolerance * (hi - lo) + kDepthFloor;
    for (int i = 0; i < n; ++i) {
        float d = texelFetch(u_gbuffer_depth, pixel, i).r;
        if (abs(dot(plane, vec3(u_sample_positions[i], 1.0)) - d) > tolerance) return true;
    }
    return false;
}

bool differs(vec4 a, vec4 b) {
    return any(greaterThan(abs(a - b), vec4(kMaterialTolerance)));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int n = textureSamples(u_gbuffer_depth);
    float d0 = texelFetch(u_gbuffer_depth, pixel, 0).r;
    // The depth's slope across neighbouring pixels (before any discard: derivatives need the whole quad).
    float slope = abs(dFdxFine(d0)) + abs(dFdyFine(d0));
    bool background0 = d0 >= 1.0;
    vec3 n0 = decode_normal(texelFetch(u_gbuffer_normal, pixel, 0).xy);
    vec4 a0 = texelFetch(u_gbuffer_albedo, pixel, 0);
    vec4 s0 = texelFetch(u_gbuffer_specular, pixel, 0);
    bool edge = false;
    for (int i = 1; i < n && !edge; ++i) {
        float d = texelFetch(u_gbuffer_depth, pixel, i).r;
        if ((d >= 1.0) != background0) {
            edge = true;
        } else if (!background0) {
            edge = dot(decode_normal(texelFetch(u_gbuffer_normal, pixel, i).xy), n0) < kNormalCos ||
                   differs(texelFetch(u_gbuffer_albedo, pixel, i), a0) ||
                   differs(texelFetch(u_gbuffer_specular, pixel, i), s0);
        }
    }
    if (!edge && !background0) edge = depth_breaks(pixel, n, d0, slope);
    if (!edge) discard;
    // A rasterizer may split the full-screen triangle (guard-band clipping): a pixel on the seam is then shaded once
    // per part, each covering some of its samples. The part that covers sample 0 lists it.
    if ((gl_SampleMaskIn[0] & 1) != 0) u_edge_pixels[atomicAdd(u_edge_count, 1u)] = uint(pixel.x) | (uint(pixel.y) << 16);
}
