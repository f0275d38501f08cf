// Light culling (docs/light-culling.md): one work group per screen tile. The group first lists the lights
// that touch its tile's frustum in shared memory, then writes the cell lists with the overflow policy of
// src/render/light_grid.hpp (a cell that does not fit the index buffer loops over every light; counted).
//   LIGHT_GRID_TILED: the tile's depth range comes from the depth buffer (depth pre-pass or G-buffer); one cell per
//   tile, none for a tile without covered pixels.
//   otherwise (clustered): the tile's frustum near..far, then each depth slice's cluster tests the tile's lights.
// Both use the shared test of common/light_grid.glsl, so the lists equal the CPU reference's.
#define LIGHT_GRID_ACCESS  // this pass writes the lists
#include "common/frame.glsl"
#include "common/light_grid.glsl"

#ifdef LIGHT_GRID_TILED
layout(local_size_x = LIGHT_GRID_TILE_SIZE, local_size_y = LIGHT_GRID_TILE_SIZE) in;  // one invocation per pixel
const uint GROUP_SIZE = uint(LIGHT_GRID_TILE_SIZE * LIGHT_GRID_TILE_SIZE);
#else
// One invocation per depth slice (and 32 to share the tile's pre-cull): fewer idle invocations than 16x16, which
// matters on CPU drivers.
#if LIGHT_GRID_SLICES > 32
#error "light_cull.comp: one invocation per slice needs LIGHT_GRID_SLICES <= 32"
#endif
layout(local_size_x = 32) in;
const uint GROUP_SIZE = 32u;
#endif
const uint SHARED_LIGHTS = 1024u;  // tile pre-list; a tile touched by more lights tests every light per cell

shared uint s_count;
shared uint s_lights[SHARED_LIGHTS];
#ifndef LIGHT_GRID_TILED
shared vec4 s_spheres[SHARED_LIGHTS];  // view-space centre and radius of s_lights[k]
#endif
#ifdef LIGHT_GRID_TILED
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2D u_depth;
shared uint s_min_bits, s_max_bits;  // positive floats: their bits order like the values
#endif

float view_distance(float depth) {
    vec4 q = u_grid_inv_proj * vec4(0.0, 0.0, depth * 2.0 - 1.0, 1.0);
    return -q.z / q.w;
}

// Reserves `count` entries for `cell`; returns the offset or LIGHT_GRID_ALL_LIGHTS when they do not fit.
uint reserve(uint cell, uint count) {
    uint offset = atomicAdd(u_grid_requested, count);
    atomicMax(u_grid_max_cell_count, count);
    if (offset + count > u_grid_counts.x) {
        u_grid_cells[cell] = LightGridCell(LIGHT_GRID_ALL_LIGHTS, u_counts.x);
        atomicAdd(u_grid_overflowed_cells, 1u);
        return LIGHT_GRID_ALL_LIGHTS;
    }
    u_grid_cells[cell] = LightGridCell(offset, count);
    return offset;
}

// A cell whose candidates did not fit shared memory loops over every light (counted like an overflow).
uint fall_back(uint cell, uint count) {
    atomicAdd(u_grid_requested, count);
    atomicMax(u_grid_max_cell_count, count);
    u_grid_cells[cell] = LightGridCell(LIGHT_GRID_ALL_LIGHTS, u_counts.x);
    atomicAdd(u_grid_overflowed_cells, 1u);
    return LIGHT_GRID_ALL_LIGHTS;
}

vec3 view_centre(uint light) { return (u_view * vec4(u_point_lights[light].position_radius.xyz, 1.0)).xyz; }

void main() {
    uvec2 tile = gl_WorkGroupID.xy;
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        s_count = 0u;
#ifdef LIGHT_GRID_TILED
        s_min_bits = 0x7F7FFFFFu;  // FLT_MAX
        s_max_bits = 0u;
#endif
    }
    barrier();
#ifdef LIGHT_GRID_TILED
    uvec2 px = gl_GlobalInvocationID.xy;
    if (all(lessThan(px, uvec2(u_grid_viewport.xy)))) {
        float d = texelFetch(u_depth, ivec2(px), 0).r;
        if (d < 1.0) {
            uint z = floatBitsToUint(max(view_distance(d), u_grid_depth.x));
            atomicMin(s_min_bits, z);
            atomicMax(s_max_bits, z);
        }
    }
    barrier();
    uint cell = light_grid_cell_index(tile, 0u);
    if (s_max_bits == 0u) {  // no covered pixel: no light needed
        if (local == 0u) u_grid_cells[cell] = LightGridCell(0u, 0u);
        return;
    }
    CellBounds tile_bounds = light_grid_tile_bounds(tile, uintBitsToFloat(s_min_bits), uintBitsToFloat(s_max_bits));
#else
    CellBounds tile_bounds = light_grid_tile_bounds(tile, u_grid_depth.x, u_grid_depth.y);
#endif
    for (uint i = local; i < u_counts.x; i += GROUP_SIZE) {
        if (sphere_overlaps_cell(view_centre(i), u_point_lights[i].position_radius.w, tile_bounds)) {
            uint k = atomicAdd(s_count, 1u);
            if (k < SHARED_LIGHTS) {
                s_lights[k] = i;
#ifndef LIGHT_GRID_TILED
                s_spheres[k] = vec4(view_centre(i), u_point_lights[i].position_radius.w);
#endif
            }
        }
    }
    barrier();
    uint tile_count = s_count;
    bool fits = tile_count <= SHARED_LIGHTS;
#ifdef LIGHT_GRID_TILED
    // The tile bounds are the cell: its list is the pre-list.
    if (local == 0u) s_min_bits = fits ? reserve(cell, tile_count) : fall_back(cell, tile_count);
    barrier();
    uint offset = s_min_bits;
    if (offset == LIGHT_GRID_ALL_LIGHTS) return;
    for (uint i = local; i < tile_count; i += GROUP_SIZE) u_light_indices[offset + i] = s_lights[i];
#else
    // One invocation per depth slice tests the tile's lights against its cluster.
    uint slice = local;
    if (slice < u_grid_dims.z) {
        CellBounds b = light_grid_cluster_bounds(tile, slice);
        uint cell = light_grid_cell_index(tile, slice);
        uint n = 0u;
        uint candidates = fits ? tile_count : u_counts.x;
        for (uint j = 0u; j < candidates; ++j) {
            vec4 l = fits ? s_spheres[j] : vec4(view_centre(j), u_point_lights[j].position_radius.w);
            if (sphere_overlaps_cell(l.xyz, l.w, b)) ++n;
        }
        uint offset = reserve(cell, n);
        if (offset != LIGHT_GRID_ALL_LIGHTS) {
            uint k = 0u;
            for (uint j = 0u; j < candidates && k < n; ++j) {
                vec4 l = fits ? s_spheres[j] : vec4(view_centre(j), u_point_lights[j].position_radius.w);
                if (sphere_overlaps_cell(l.xyz, l.w, b)) u_light_indices[offset + k++] = fits ? s_lights[j] : j;
            }
        }
    }
#endif
}
