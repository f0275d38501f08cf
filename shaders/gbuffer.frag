// Deferred geometry pass: the material's surface, encoded into the G-buffer. No lighting here.
#include "common/frame.glsl"
#include "common/material.glsl"
#include "common/gbuffer.glsl"

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
    vec4 color;
    vec2 uv1;
} v_in;

layout(location = 0) out vec4 o_albedo;
layout(location = 1) out vec4 o_specular;
layout(location = 2) out vec2 o_normal;

void main() {
    Surface s = material_surface(v_in.world_position, v_in.normal, v_in.uv, v_in.uv1, v_in.color, v_in.tangent,
                                 gl_FrontFacing);
    if (s.model == MODEL_METALLIC_ROUGHNESS) {
        o_albedo = vec4(s.albedo, 1.0);
        o_specular = vec4(s.metallic, s.roughness, s.occlusion, 1.0);
    } else {
        vec2 shininess = encode_shininess(s.shininess);
        o_albedo = vec4(s.albedo, shininess.x);
        o_specular = vec4(s.specular, shininess.y);
    }
    o_normal = encode_normal(s.normal);
}
