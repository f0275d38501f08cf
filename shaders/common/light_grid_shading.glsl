// Shading with the light grid: the point lights of the pixel's cell (its tile, and its depth slice in a cluster
// grid; a tile grid has one slice) instead of every light. Included by forward.frag and deferred_compose.frag when
// LIGHT_GRID is defined, after common/lighting.glsl and common/debug_views.glsl.
#include "common/light_grid.glsl"

// `frag`: the pixel's window position and depth (gl_FragCoord, or the G-buffer's depth in deferred). Tight clusters
// (u_grid_counts.w, light_cull.comp's LIGHT_GRID_TIGHT) are bounded by the depths the culling pass read, so the slice
// comes from that same depth; otherwise from the surface's view distance.
uint light_grid_pixel_cell(Surface s, vec3 frag) {
    float view_distance = u_grid_counts.w != 0u ? light_grid_view_distance(frag.z) : -(u_view * vec4(s.position, 1.0)).z;
    return light_grid_cell(frag.xy, view_distance);
}

// The pixel's list, read once. A frame without point lights runs no culling pass (the lists are stale): empty.
LightGridCell light_grid_pixel_list(Surface s, vec3 frag) {
    if (u_counts.x == 0u) return LightGridCell(0u, 0u);
    return u_grid_cells[light_grid_pixel_cell(s, frag)];
}

vec3 light_grid_shade(Surface s, vec3 V, vec3 frag) {
    LightGridCell cell = light_grid_pixel_list(s, frag);
    if (cell.offset == LIGHT_GRID_ALL_LIGHTS) return shade_every_point_light(s, V);  // the list did not fit
    // Two per iteration and the shadowed lights apart, as shade_every_point_light (common/lighting.glsl).
    vec3 c = vec3(0.0);
    for (uint i = 0u; i < cell.count; i += 2u) {
        c += shade_unshadowed_point_light(s, u_point_lights[u_light_indices[cell.offset + i]], V);
        if (i + 1u < cell.count)
            c += shade_unshadowed_point_light(s, u_point_lights[u_light_indices[cell.offset + i + 1u]], V);
    }
    return c + shade_shadowed_lights(s, V);
}

// The `lightcount` view keeps its meaning: lights of the cell that actually reach the pixel.
uint light_grid_reaching(Surface s, vec3 frag) {
    LightGridCell cell = light_grid_pixel_list(s, frag);
    uint count = 0u;
    for (uint i = 0u; i < cell.count; ++i) {
        uint light = cell.offset == LIGHT_GRID_ALL_LIGHTS ? i : u_light_indices[cell.offset + i];
        count += point_light_reaches(s, u_point_lights[light]) ? 1u : 0u;
    }
    return count;
}

// The views only the light grid can show (later view ids are ordinary surface views).
bool is_light_grid_view(uint view) {
    return view == VIEW_GRID_LIGHTS || view == VIEW_GRID_SLICES;
}

// Heat map of list lengths (light_count_color: black 0, blue, green, red at 32+; its legend is a pass of its own,
// grid_legend.frag, over the whole picture), or the cluster slice in alternating hues.
vec3 light_grid_view_color(uint view, Surface s, vec3 frag) {
    if (view == VIEW_GRID_SLICES) {
        uint slice = light_grid_slice(-(u_view * vec4(s.position, 1.0)).z);
        vec3 hues[4] = vec3[4](vec3(0.9, 0.3, 0.2), vec3(0.2, 0.7, 0.3), vec3(0.2, 0.4, 0.9), vec3(0.9, 0.8, 0.2));
        return srgb_to_linear(hues[slice % 4u] * (0.5 + 0.5 * float(slice) / float(max(u_grid_dims.z, 1u))));
    }
    return srgb_to_linear(light_count_color(light_grid_pixel_list(s, frag).count));
}
