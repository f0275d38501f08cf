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

#ifdef ALPHA_TO_COVERAGE
// MSAA pre-pass: the same coverage the forward step gives the fragment (common/material.glsl), as alpha.
layout(location = 0) out vec4 o_coverage;
#endif

void main() {
    MaterialGpu m = u_materials[u_material];
#ifdef ALPHA_TO_COVERAGE
    float coverage = mask_coverage(base_color(m, v_in.uv, v_in.uv1, v_in.color).a, m.pbr.w);
    if (coverage <= 0.0) discard;
    o_coverage = vec4(0.0, 0.0, 0.0, coverage);
#else
    if (base_color(m, v_in.uv, v_in.uv1, v_in.color).a < m.pbr.w) discard;
#endif
}
#else
void main() {}
#endif
