// Deferred resolve: ambient and directional lights from the G-buffer plus the accumulated point lights, written to
// the final target. Pixels without deferred geometry are left alone. With LIGHT_GRID (tiled- and clustered-deferred)
// there is no accumulation target: the pixel loops over its light-grid cell's lights here.
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/lighting.glsl"
#include "common/gbuffer.glsl"
#include "common/debug_views.glsl"
#ifdef LIGHT_GRID
#include "common/light_grid_shading.glsl"
#endif

layout(binding = UNIT_LIGHT_ACCUMULATION) uniform sampler2D u_light_accumulation;

layout(early_fragment_tests) in;  // uncovered pixels fail the depth test before shading (ComposePass::kState)

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_gbuffer_depth, pixel, 0).r;
    if (depth >= 1.0) discard;
    Surface s = gbuffer_surface(pixel, gl_FragCoord.xy, depth);
    uint view = u_counts.z;
#ifdef LIGHT_GRID
    vec4 points = vec4(0.0);
    if (view == VIEW_FINAL) points.rgb = light_grid_shade(s, view_vector(s.position), gl_FragCoord.xy);
    if (view == VIEW_LIGHT_COUNT) points.a = float(light_grid_reaching(s, gl_FragCoord.xy));
    if (is_light_grid_view(view)) {
        o_color = vec4(light_grid_view_color(view, s, gl_FragCoord.xy), 1.0);
        return;
    }
#else
    vec4 points = texelFetch(u_light_accumulation, pixel, 0);
#endif
    if (view == VIEW_FINAL) {
        o_color = vec4(shade_ambient_directional(s, view_vector(s.position)) + points.rgb, 1.0);
    } else {
        o_color = vec4(debug_view_color(view, s, depth, uint(points.a + 0.5)), 1.0);
    }
}
