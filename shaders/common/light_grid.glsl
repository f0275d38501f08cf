// The light grid's buffers (layouts mirrored by src/render/light_grid.hpp, whose static_asserts pin them) and the
// shared geometry of common/light_grid_geometry.h bound to this frame's uniforms: the same functions the CPU grid
// calls, so GPU lists equal the CPU reference's (tests/support/light_oracle.hpp). Culling passes define
// LIGHT_GRID_ACCESS as nothing to write the lists; shading passes read them.
#include "common/bindings.h"
#include "common/light_grid_geometry.h"

#ifndef LIGHT_GRID_ACCESS
#define LIGHT_GRID_ACCESS readonly
#endif

layout(std140, binding = BINDING_LIGHT_GRID) uniform LightGrid {  // LightGridUniforms
    mat4 u_grid_inv_proj;
    uvec4 u_grid_dims;     // tiles_x, tiles_y, slices, tile_size
    vec4 u_grid_depth;     // near, far, slice scale, slice bias
    uvec4 u_grid_counts;   // index capacity, cell count
    vec4 u_grid_viewport;  // width, height, 1/width, 1/height
};

struct LightGridCell {
    uint offset;  // into u_light_indices, or LIGHT_GRID_ALL_LIGHTS
    uint count;
};

layout(std430, binding = BINDING_LIGHT_GRID_CELLS) LIGHT_GRID_ACCESS buffer LightGridCells { LightGridCell u_grid_cells[]; };
layout(std430, binding = BINDING_LIGHT_GRID_INDICES) LIGHT_GRID_ACCESS buffer LightGridIndices { uint u_light_indices[]; };
layout(std430, binding = BINDING_LIGHT_GRID_COUNTERS) LIGHT_GRID_ACCESS buffer LightGridCounters {
    uint u_grid_requested;  // the allocation counter (runs past the capacity: the measured need)
    uint u_grid_overflowed_cells;
    uint u_grid_max_cell_count;
    uint u_grid_pad;
};

uint light_grid_slice(float view_distance) {
    return lg_slice_of(view_distance, u_grid_depth.x, u_grid_depth.z, u_grid_depth.w, u_grid_dims.z);
}

uvec2 light_grid_tile(vec2 frag_coord) { return uvec2(frag_coord) / u_grid_dims.w; }

uint light_grid_cell_index(uvec2 tile, uint slice) { return lg_cell_index(tile, slice, u_grid_dims.xy); }

// The cell a fragment reads: its tile and the slice of its view distance (-z in view space).
uint light_grid_cell(vec2 frag_coord, float view_distance) {
    return light_grid_cell_index(light_grid_tile(frag_coord), light_grid_slice(view_distance));
}

float light_grid_slice_start(uint k) { return lg_slice_start(k, u_grid_dims.z, u_grid_depth.x, u_grid_depth.y); }

vec3 light_grid_corner_ray(uvec2 corner) {
    return lg_corner_ray(u_grid_inv_proj, u_grid_viewport.xy, u_grid_dims.w, corner);
}

vec3 light_grid_corner_origin(uvec2 corner) {
    return lg_corner_origin(u_grid_inv_proj, u_grid_viewport.xy, u_grid_dims.w, corner);
}

CellBounds light_grid_tile_bounds(uvec2 tile, float z0, float z1) {
    uvec2 t1 = tile + uvec2(1u, 0u), t2 = tile + uvec2(1u, 1u), t3 = tile + uvec2(0u, 1u);
    return lg_tile_bounds(light_grid_corner_origin(tile), light_grid_corner_ray(tile), light_grid_corner_origin(t1),
                          light_grid_corner_ray(t1), light_grid_corner_origin(t2), light_grid_corner_ray(t2),
                          light_grid_corner_origin(t3), light_grid_corner_ray(t3), z0, z1);
}

CellBounds light_grid_cluster_bounds(uvec2 tile, uint slice) {
    return light_grid_tile_bounds(tile, light_grid_slice_start(slice), light_grid_slice_start(slice + 1u));
}

float light_grid_view_distance(float depth) { return lg_view_distance_from_depth(depth, u_grid_inv_proj); }
