// Deferred resolve: ambient and directional lights from the G-buffer plus the accumulated point lights, written to
// the final target. Pixels without deferred geometry are left alone.
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/lighting.glsl"
#include "common/gbuffer.glsl"
#include "common/debug_views.glsl"

layout(binding = UNIT_LIGHT_ACCUMULATION) uniform sampler2D u_light_accumulation;

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_gbuffer_depth, pixel, 0).r;
    if (depth >= 1.0) discard;
    Surface s = gbuffer_surface(pixel, gl_FragCoord.xy, depth);
    vec4 points = texelFetch(u_light_accumulation, pixel, 0);
    uint view = u_counts.z;
    if (view == VIEW_FINAL) {
        o_color = vec4(shade_ambient_directional(s, view_vector(s.position)) + points.rgb, 1.0);
    } else {
        o_color = vec4(debug_view_color(view, s, depth, uint(points.a + 0.5)), 1.0);
    }
}
