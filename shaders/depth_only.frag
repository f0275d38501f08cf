// Depth only (the pipeline state masks colour): the depth pre-pass and the shadow casters. Opaque materials have no
// alpha test. The ALPHA_TEST variant draws MASK materials only (render/draw_items.hpp) and discards where the
// shading steps do (the same base colour alpha against the same cutoff): a pre-pass then hides nothing behind a
// leaf's cut-away texels, and the leaf's shadow has the same holes.
#ifdef ALPHA_TEST
#include "common/material.glsl"

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
    vec4 color;
    vec2 uv1;
} v_in;

void main() {
    MaterialGpu m = u_materials[u_material];
    if (base_color(m, v_in.uv, v_in.uv1, v_in.color).a < m.pbr.w) discard;
}
#else
void main() {}
#endif
