// The split view's figures: the largest channel difference between pictures A and B (bytes, 0..255) and the sum of
// all RGB differences, for the stats panel's max and mean. One invocation per pixel, a shared reduction per 16x16
// group, then one atomic of each per group.
#include "common/bindings.h"

layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = 0) uniform sampler2D u_a;
layout(binding = 1) uniform sampler2D u_b;
layout(std430, binding = BINDING_PICTURE_DIFF) buffer PictureDiff {
    uint u_max;  // bytes
    uint u_sum;  // bytes, over every pixel's three channels
};

shared uint s_max, s_sum;

void main() {
    if (gl_LocalInvocationIndex == 0u) {
        s_max = 0u;
        s_sum = 0u;
    }
    barrier();
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(p, textureSize(u_a, 0)))) {
        uvec3 d = uvec3(abs(texelFetch(u_a, p, 0).rgb - texelFetch(u_b, p, 0).rgb) * 255.0 + 0.5);
        atomicMax(s_max, max(d.r, max(d.g, d.b)));
        atomicAdd(s_sum, d.r + d.g + d.b);
    }
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        atomicMax(u_max, s_max);
        atomicAdd(u_sum, s_sum);
    }
}
