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

#ifdef EDGE_BINS
// Plain deferred's edge samples: the coarse bins (render/light_bins.hpp: bins + 1 offsets, then the light indices;
// what light_cull.comp reads), u_bins_x of them per row.
layout(std430, binding = BINDING_LIGHT_GRID_BINS) readonly buffer LightGridBins { uint u_grid_bins[]; };
uniform uint u_bins_x;      // bins per row
uniform uint u_bin_lights;  // where the light indices start (bins + 1)
uint edge_light(uint k) { return u_grid_bins[u_bin_lights + k]; }
#else
uint edge_light(uint k) { return k; }  // every light of the frame
#endif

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
    // volume again; that pass, tried, cost 3.7x this on llvmpipe). With EDGE_BINS the candidates are the lights of
    // the pixel's coarse bin (render/light_bins.hpp, built for this step), not every light of the frame. Two per
    // iteration and the shadowed lights apart, as common/lighting.glsl's shade_every_point_light; a counts the lights
    // that reach (the lightcount view).
    vec4 points = vec4(0.0);
    vec3 V = view_vector(s.position);
#ifdef EDGE_BINS
    uvec2 bin_xy = uvec2(gl_FragCoord.xy) / uint(LIGHT_GRID_BIN_TILES * LIGHT_GRID_TILE_SIZE);
    uint bin = bin_xy.y * u_bins_x + bin_xy.x;
    uint first = u_grid_bins[bin], last = u_grid_bins[bin + 1u];
#else
    uint first = 0u, last = u_counts.x;
#endif
    for (uint k = first; k < last; k += 2u) {
        PointLight a = u_point_lights[edge_light(k)];
        if (point_light_reaches(s, a)) points += vec4(shade_unshadowed_point_light(s, a, V), 1.0);
        if (k + 1u < last) {
            PointLight b = u_point_lights[edge_light(k + 1u)];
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
