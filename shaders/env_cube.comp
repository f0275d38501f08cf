// Environment step 1: the equirectangular map into the faces of a cube map (mip 0; the chain is generated after).
// Each texel averages u_subsamples^2 lookups so that a sharp map (a sun a few texels wide) keeps its energy at the
// cube's resolution.
#include "common/bindings.h"
#include "common/environment_maps.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_ENV_EQUIRECT) uniform sampler2D u_equirect;
layout(rgba16f, binding = 0) writeonly uniform imageCube u_cube;
uniform int u_size;
uniform int u_subsamples;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size) return;
    vec3 sum = vec3(0.0);
    int n = u_subsamples;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            vec2 st = (vec2(id.xy) + (vec2(x, y) + 0.5) / float(n)) / float(u_size);
            sum += textureLod(u_equirect, equirect_uv(cube_direction(id.z, st)), 0.0).rgb;
        }
    imageStore(u_cube, id, vec4(sum / float(n * n), 1.0));
}
