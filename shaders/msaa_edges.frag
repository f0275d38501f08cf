// Deferred MSAA, the classification: marks (stencil bit 1; the pass draws with Stencil::Mark) the pixels whose
// samples do not all lie on one surface, which the deferred steps then shade per sample; the rest are shaded once.
// Samples of one triangle in a pixel hold the same G-buffer values (the G-buffer pass shades once per pixel and
// triangle), so the test compares every sample with sample 0:
//   - coverage: some samples are background and others are not;
//   - depth: view distances more than 1% apart (a surface in front of another; a plane seen at under ~6 degrees from
//     grazing can pass this too, which costs per-sample shading there, never a wrong pixel);
//   - normal: more than ~5 degrees apart (creases, the seams of flat-shaded meshes);
//   - material: albedo, specular or shininess (the alpha bytes) beyond 1.5/255.
// The marked pixels are counted by an occlusion query (FrameStats::msaa_edge_pixels).
#include "common/gbuffer.glsl"

const float kDepthTolerance = 0.01;
const float kNormalCos = 0.996;
const float kMaterialTolerance = 1.5 / 255.0;

// Distance along the view axis (perspective or orthographic).
float view_distance(float depth) {
    float z_ndc = depth * 2.0 - 1.0;
    if (u_proj[2][3] == 0.0) return abs((z_ndc - u_proj[3][2]) / u_proj[2][2]);
    return abs(u_proj[3][2] / (z_ndc + u_proj[2][2]));
}

bool differs(vec4 a, vec4 b) {
    return any(greaterThan(abs(a - b), vec4(kMaterialTolerance)));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int n = textureSamples(u_gbuffer_depth);
    float d0 = texelFetch(u_gbuffer_depth, pixel, 0).r;
    bool background0 = d0 >= 1.0;
    float z0 = view_distance(d0);
    vec3 n0 = decode_normal(texelFetch(u_gbuffer_normal, pixel, 0).xy);
    vec4 a0 = texelFetch(u_gbuffer_albedo, pixel, 0);
    vec4 s0 = texelFetch(u_gbuffer_specular, pixel, 0);
    bool edge = false;
    for (int i = 1; i < n && !edge; ++i) {
        float d = texelFetch(u_gbuffer_depth, pixel, i).r;
        if ((d >= 1.0) != background0) {
            edge = true;
        } else if (!background0) {
            edge = abs(view_distance(d) - z0) > kDepthTolerance * z0 ||
                   dot(decode_normal(texelFetch(u_gbuffer_normal, pixel, i).xy), n0) < kNormalCos ||
                   differs(texelFetch(u_gbuffer_albedo, pixel, i), a0) ||
                   differs(texelFetch(u_gbuffer_specular, pixel, i), s0);
        }
    }
    if (!edge) discard;
}
