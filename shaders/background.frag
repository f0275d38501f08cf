// The environment behind everything: drawn after the opaque passes on the pixels no geometry covers (depth test
// LEQUAL at the far plane), before transparent meshes blend over it. Sharp from the source map, or blurred by
// reading a pre-filtered mip (--background-blur).
#include "common/frame.glsl"
#include "common/environment.glsl"
#include "common/environment_maps.glsl"

layout(binding = UNIT_ENV_EQUIRECT) uniform sampler2D u_env_equirect;
uniform float u_blur_lod;  // 0: the source map

layout(location = 0) out vec4 o_color;

void main() {
    // The pixel's ray from its near-plane point to its far-plane point (one direction for an orthographic camera).
    vec2 ndc = gl_FragCoord.xy * u_viewport.zw * 2.0 - 1.0;
    vec4 near = u_inv_view_proj * vec4(ndc, -1.0, 1.0), far = u_inv_view_proj * vec4(ndc, 1.0, 1.0);
    vec3 d = environment_direction(normalize(far.xyz / far.w - near.xyz / near.w));
    vec3 c = u_blur_lod > 0.0 ? textureLod(u_env_prefiltered, d, u_blur_lod).rgb
                              : textureLod(u_env_equirect, equirect_uv(d), 0.0).rgb;
    o_color = vec4(c * u_environment.x, 1.0);
}
