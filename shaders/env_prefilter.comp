// Environment step 2: one mip of the GGX pre-filtered cube map (Karis 2013, "Real Shading in Unreal Engine 4": the
// split sum with N = V = R), perceptual roughness u_roughness. Importance-sampled half vectors; each sample reads the
// source cube at the mip whose texel solid angle matches the sample's (GPU Gems 3, ch. 20, "filtered importance
// sampling"), so few samples give a smooth lobe. No extra mip bias (GPU Gems adds +1 to hide noise): with 256 samples
// the texels stay within 1% of a Monte-Carlo reference on smooth maps (tests/gl/environment_test.cpp), where +1
// blurred rough mips by 4-5%. Roughness 0 is the source itself, at this mip's resolution.
#include "common/bindings.h"
#include "common/environment_maps.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_ENV_PREFILTERED) uniform samplerCube u_source;  // the source cube with its mip chain
layout(rgba16f, binding = 0) writeonly uniform imageCube u_level;
uniform int u_size;           // this mip's face size
uniform float u_source_size;  // the source's face size at mip 0
uniform float u_source_mips;  // its mip count
uniform float u_roughness;
uniform uint u_samples;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size) return;
    vec3 N = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(u_size));
    if (u_roughness == 0.0) {
        imageStore(u_level, id, vec4(textureLod(u_source, N, log2(u_source_size / float(u_size))).rgb, 1.0));
        return;
    }
    float alpha = u_roughness * u_roughness;
    float texel_solid_angle = 4.0 * ENV_PI / (6.0 * u_source_size * u_source_size);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < u_samples; ++i) {
        vec3 H = around(ggx_half_vector(hammersley(i, u_samples), alpha), N);
        vec3 L = 2.0 * dot(N, H) * H - N;
        float ndl = dot(N, L);
        if (ndl <= 0.0) continue;
        // N = V: pdf(L) = D(h) (n.h) / (4 v.h) = D / 4.
        float pdf = ggx_distribution(max(dot(N, H), 0.0), alpha) * 0.25;
        float sample_solid_angle = 1.0 / (float(u_samples) * pdf + 1e-6);
        float lod = clamp(0.5 * log2(sample_solid_angle / texel_solid_angle), 0.0, u_source_mips - 1.0);
        sum += textureLod(u_source, L, lod).rgb * ndl;
        weight += ndl;
    }
    imageStore(u_level, id, vec4(sum / max(weight, 1e-6), 1.0));
}
