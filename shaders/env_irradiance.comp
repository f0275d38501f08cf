// Environment step 3: the diffuse irradiance / pi as a small cube map, by direct integration of the source cube's
// mip with u_source_size texels per face: every output texel sums L * max(0, n . l) * solid angle over every source
// texel. Exact up to the source's resolution, where 9 spherical harmonics were off by 6-9% of the peak around a
// sharp light (Ramamoorthi & Hanrahan's band limit; docs/environment.md). The work group loads the source in chunks of
// 64 texels into shared memory (radiance times solid angle, direction), so each texel's direction and solid angle
// are computed once per group, not once per output texel.
#include "common/environment_maps.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = 0) uniform writeonly imageCube u_out;
layout(rgba16f, binding = 1) uniform readonly imageCube u_source;
uniform int u_size;         // output face size
uniform int u_source_size;  // source face size (the source cube's mip that is read)

shared vec4 chunk_radiance[64];   // rgb: L * solid angle; a: the solid angle
shared vec3 chunk_direction[64];

// The solid angle of the source texel at face coordinates c in [-1, 1]^2 (its centre), texel width 2 / size: the
// differential d(omega) = dA / (1 + u^2 + v^2)^(3/2); the sum is normalised by the total below.
float texel_solid_angle(vec2 c, float size) {
    float r2 = 1.0 + dot(c, c);
    return (4.0 / (size * size)) / (r2 * sqrt(r2));
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    bool inside = id.x < u_size && id.y < u_size;
    vec3 n = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(u_size));
    vec3 sum = vec3(0.0);
    float total = 0.0;  // the solid angles' sum: 4 pi up to the differential's error, which the ratio removes
    int per_face = u_source_size * u_source_size, count = 6 * per_face;
    uint local = gl_LocalInvocationIndex;
    for (int base = 0; base < count; base += 64) {
        int i = base + int(local);
        if (i < count) {
            int face = i / per_face, texel = i - face * per_face;
            ivec2 p = ivec2(texel % u_source_size, texel / u_source_size);
            vec2 st = (vec2(p) + 0.5) / float(u_source_size);
            float omega = texel_solid_angle(st * 2.0 - 1.0, float(u_source_size));
            chunk_radiance[local] = vec4(imageLoad(u_source, ivec3(p, face)).rgb * omega, omega);
            chunk_direction[local] = cube_direction(face, st);
        } else {
            chunk_radiance[local] = vec4(0.0);
            chunk_direction[local] = vec3(0.0);
        }
        barrier();
        int chunk = min(64, count - base);
        for (int k = 0; k < chunk; ++k) {
            sum += chunk_radiance[k].rgb * max(dot(n, chunk_direction[k]), 0.0);
            total += chunk_radiance[k].a;
        }
        barrier();
    }
    // (1 / pi) * integral of L cos over the sphere, with the solid angles scaled to sum to 4 pi.
    if (inside) imageStore(u_out, id, vec4(sum * (4.0 / total), 1.0));
}
