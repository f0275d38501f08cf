// Test harness (tests/gl/gbuffer_encoding_test.cpp), no copy of any formula: pass 0 stores the real
// encode_normal of common/gbuffer.glsl into an image of the G-buffer normal target's format (GBUFFER_NORMAL_FORMAT:
// rg16 as the target, or rg8), pass 1 reads it back and runs the real decode_normal.
layout(local_size_x = 64) in;
#include "common/gbuffer.glsl"
layout(std430, binding = 10) readonly buffer Directions { vec4 u_directions[]; };
layout(std430, binding = 11) writeonly buffer Decoded { vec4 u_decoded[]; };
layout(binding = 0, GBUFFER_NORMAL_FORMAT) uniform image2D u_encoded;
uniform uint u_count;
uniform int u_pass;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    ivec2 p = ivec2(int(i % 512u), int(i / 512u));
    if (u_pass == 0)
        imageStore(u_encoded, p, vec4(encode_normal(u_directions[i].xyz), 0.0, 0.0));
    else
        u_decoded[i] = vec4(decode_normal(imageLoad(u_encoded, p).xy), 0.0);
}
