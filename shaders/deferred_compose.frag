// Deferred resolve: ambient and directional lights from the G-buffer plus the accumulated point lights, written to
// the final target. Pixels without deferred geometry are left alone. With LIGHT_GRID (tiled- and clustered-deferred)
// there is no accumulation target: the pixel loops over its light-grid cell's lights here. With MSAA, once per pixel
// where its samples agree (the stencil leaves out the others) and PER_SAMPLE at the pixels the classification listed,
// drawn as points (msaa_edge_points.vert; gbuffer.glsl).
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/lighting.glsl"
#include "common/gbuffer.glsl"
#include "common/debug_views.glsl"
#ifdef LIGHT_GRID
#include "common/light_grid_shading.glsl"
#endif

// One sample per pixel, with MSAA too (the volumes shade the pixels whose samples agree once).
layout(binding = UNIT_LIGHT_ACCUMULATION) uniform sampler2D u_light_accumulation;

layout(early_fragment_tests) in;  // uncovered pixels fail the depth test before shading (ComposePass::kState)

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_depth(pixel);
    if (depth >= 1.0) discard;
    Surface s = gbuffer_surface(pixel, gbuffer_frag_coord(), depth);
    uint view = u_counts.z;
#ifdef LIGHT_GRID
    vec4 points = vec4(0.0);
    if (final_shading(view)) points.rgb = light_grid_shade(s, view_vector(s.position), vec3(gl_FragCoord.xy, depth));
    if (view == VIEW_LIGHT_COUNT) points.a = float(light_grid_reaching(s, vec3(gl_FragCoord.xy, depth)));
    if (is_light_grid_view(view)) {
        o_color = vec4(light_grid_view_color(view, s, vec3(gl_FragCoord.xy, depth)), 1.0);
        return;
    }
#elif defined(PER_SAMPLE)
    // Plain deferred at a marked pixel: the light volumes shaded it once per pixel only where its samples agree, so
    // each sample here adds every light that reaches it (what a per-sample volume pass would, without drawing every
    // volume again).
    vec4 points = vec4(0.0);
    vec3 V = view_vector(s.position);
    // (Two per iteration and the shadowed lights apart, as common/lighting.glsl's shade_every_point_light; a for
    // the lightcount view counts every light that reaches.)
    for (uint i = 0u; i < u_counts.x; i += 2u) {
        PointLight a = u_point_lights[i];
        if (point_light_reaches(s, a)) points += vec4(shade_unshadowed_point_light(s, a, V), 1.0);
        if (i + 1u < u_counts.x) {
            PointLight b = u_point_lights[i + 1u];
            if (point_light_reaches(s, b)) points += vec4(shade_unshadowed_point_light(s, b, V), 1.0);
        }
    }
    points.rgb += shade_shadowed_lights(s, V);
#else
    vec4 points = texelFetch(u_light_accumulation, pixel, 0);
#endif
    if (final_shading(view)) {
        vec3 c = shade_ambient_directional(s, view_vector(s.position)) + points.rgb;
#ifdef PER_SAMPLE
        if (view == VIEW_MSAA_EDGES) c = msaa_edges_view(c, true);
#else
        if (view == VIEW_MSAA_EDGES) c = msaa_edges_view(c, false);
#endif
        o_color = vec4(c, 1.0);
    } else {
        o_color = vec4(debug_view_color(view, s, depth, uint(points.a + 0.5)), 1.0);
    }
}
