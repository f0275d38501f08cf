// Deferred MSAA, the per-sample steps: one point per pixel the classification listed (msaa_edges.frag), at the
// pixel's centre and one pixel wide, so it covers exactly that pixel's samples. On the far plane like the full-screen
// triangle: depth test GREATER (with depth clamp) reaches the samples that geometry covers.
#include "common/frame.glsl"

layout(std430, binding = BINDING_MSAA_EDGES) readonly buffer MsaaEdges {
    uint u_edge_count, u_edge_instances, u_edge_first, u_edge_base_instance;
    uint u_edge_pixels[];
};

void main() {
    uint packed_pixel = u_edge_pixels[gl_VertexID];
    vec2 pixel = vec2(float(packed_pixel & 0xffffu), float(packed_pixel >> 16)) + 0.5;
    gl_Position = vec4(pixel * u_viewport.zw * 2.0 - 1.0, 1.0, 1.0);
    gl_PointSize = 1.0;
}
