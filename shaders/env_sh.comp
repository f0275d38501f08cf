// Environment step 3: the diffuse irradiance as 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001,
// "An Efficient Representation for Irradiance Environment Maps"), projected from every texel of the equirectangular
// map with its exact solid angle ((cos theta0 - cos theta1) dphi), then multiplied by the cosine lobe's band factors
// (pi, 2pi/3, pi/4) and divided by pi: common/environment.glsl evaluates irradiance / pi directly. One work group;
// each invocation sums a stride of texels, then the group adds its sums up.
#include "common/bindings.h"
#include "common/environment_maps.glsl"
#include "common/sh9.glsl"

layout(local_size_x = 256) in;
layout(binding = UNIT_ENV_EQUIRECT) uniform sampler2D u_equirect;
layout(std430, binding = BINDING_ENVIRONMENT_SH) writeonly buffer EnvironmentSH { vec4 u_env_sh[9]; };

shared vec3 partial[256];

void main() {
    ivec2 size = textureSize(u_equirect, 0);
    uint count = uint(size.x * size.y);
    float dphi = 2.0 * ENV_PI / float(size.x);
    vec3 c[9];
    for (int k = 0; k < 9; ++k) c[k] = vec3(0.0);
    for (uint i = gl_LocalInvocationIndex; i < count; i += 256u) {
        ivec2 p = ivec2(int(i % uint(size.x)), int(i / uint(size.x)));
        vec3 L = texelFetch(u_equirect, p, 0).rgb;
        float theta0 = ENV_PI * float(p.y) / float(size.y), theta1 = ENV_PI * float(p.y + 1) / float(size.y);
        L *= (cos(theta0) - cos(theta1)) * dphi;
        float b[9];
        sh9_basis(equirect_direction((vec2(p) + 0.5) / vec2(size)), b);
        for (int k = 0; k < 9; ++k) c[k] += L * b[k];
    }
    const float band[9] = float[9](1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25);
    for (int k = 0; k < 9; ++k) {
        partial[gl_LocalInvocationIndex] = c[k];
        barrier();
        for (uint stride = 128u; stride > 0u; stride >>= 1) {
            if (gl_LocalInvocationIndex < stride)
                partial[gl_LocalInvocationIndex] += partial[gl_LocalInvocationIndex + stride];
            barrier();
        }
        if (gl_LocalInvocationIndex == 0u) u_env_sh[k] = vec4(partial[0] * band[k], 0.0);
        barrier();
    }
}
