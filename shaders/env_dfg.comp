// The split-sum DFG table (Karis 2013) in Filament's form for multiple-scattering compensation (Fdez-Aguera 2019,
// "A Multiple-Scattering Microfacet Model for Real-Time Image-based Lighting"): for N.V (x) and perceptual roughness
// (y) at the texel centre, x = the GGX specular albedo's Fresnel part, y = its whole for F0 = 1, so that the specular
// albedo for F0 is mix(x, y, F0) and the compensation factor 1 + F0 (1 / y - 1). Made once per renderer.
#include "common/environment_maps.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rg32f, binding = 0) writeonly uniform image2D u_dfg;
uniform int u_size;
uniform uint u_samples;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= u_size || id.y >= u_size) return;
    float ndv = (float(id.x) + 0.5) / float(u_size);
    float roughness = (float(id.y) + 0.5) / float(u_size);
    float alpha = roughness * roughness, a2 = alpha * alpha;
    vec3 V = vec3(sqrt(1.0 - ndv * ndv), 0.0, ndv);
    vec2 r = vec2(0.0);
    for (uint i = 0u; i < u_samples; ++i) {
        vec3 H = ggx_half_vector(hammersley(i, u_samples), alpha);
        float vdh = dot(V, H);
        vec3 L = 2.0 * vdh * H - V;
        float ndl = L.z;
        if (ndl <= 0.0 || vdh <= 0.0) continue;
        float vis = 0.5 / (ndl * sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * sqrt(ndl * ndl * (1.0 - a2) + a2));
        float v = vis * ndl * vdh / H.z;
        float fc = pow(1.0 - vdh, 5.0);
        r += vec2(v * fc, v);
    }
    imageStore(u_dfg, id, vec4(r * 4.0 / float(u_samples), 0.0, 0.0));
}
