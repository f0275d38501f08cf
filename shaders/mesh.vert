// Vertex stage for every mesh pass (forward, G-buffer).
#include "common/frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;
layout(location = 4) in vec4 a_color;  // glTF COLOR_0 (white where the mesh has none)
layout(location = 5) in vec2 a_uv1;    // glTF TEXCOORD_1

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
#ifdef SHADOW_CASTER
uniform mat4 u_shadow_caster_view_proj;  // the cascade being drawn (shadow step)
#endif

out VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
    vec4 color;
    vec2 uv1;
} v_out;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_out.world_position = world.xyz;
    v_out.normal = u_normal_matrix * a_normal;
    v_out.uv = a_uv;
    v_out.tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
    v_out.color = a_color;
    v_out.uv1 = a_uv1;
#ifdef SHADOW_CASTER
    gl_Position = u_shadow_caster_view_proj * world;
#else
    gl_Position = u_view_proj * world;
#endif
}
