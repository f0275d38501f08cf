// Light culling (docs/light-culling.md): one work group per screen tile. The group first lists the lights
// that touch its tile's frustum in shared memory, then writes the cell lists with the overflow policy of
// src/render/light_grid.hpp (a cell that does not fit the index buffer loops over every light; counted).
//   LIGHT_GRID_TILED: the tile's depth range comes from the depth buffer (depth pre-pass or G-buffer); one cell per
//   tile, none for a tile without covered pixels.
//   otherwise (clustered): the tile's frustum near..far, then each depth slice's cluster tests the tile's lights.
//   LIGHT_GRID_TIGHT (clustered, with the opaque depth: a depth pre-pass or the G-buffer, no transparent meshes and
//   no MSAA in the frame): only the clusters that covered pixels fall into get lights (Olsson's occupied clusters),
//   each bounded by those pixels' depth range instead of its whole slice, and the tile's pre-list by its range.
// Both use the shared geometry and test of common/light_grid_geometry.h, so the lists equal the CPU reference's.
// Cost on CPU drivers (llvmpipe) is what shaped this: small groups (barriers switch every 8-lane batch), lights in
// view space once per frame (u_grid_spheres, uploaded by the pass), one global atomic per tile rather than per cell,
// and none at all for an empty cell.
#define LIGHT_GRID_ACCESS  // this pass writes the lists
#include "common/frame.glsl"
#include "common/light_grid.glsl"

layout(std430, binding = BINDING_LIGHT_GRID_SPHERES) readonly buffer LightGridSpheres {
    vec4 u_grid_spheres[];  // view-space centre and radius of u_point_lights[i]'s bounding sphere
};
layout(std430, binding = BINDING_LIGHT_GRID_CONES) readonly buffer LightGridCones {
    vec4 u_grid_cones[];  // 2 per light: view-space apex and radius, axis and cos(outer half angle) (-2: a point light)
};

// Light i (its bounding sphere `l`) may reach the cell: the sphere test, then for a spot the cone test (only in
// frames with spots: u_grid_counts.z, uniform, so other frames read no cone).
bool light_touches(uint i, vec4 l, CellBounds bounds) {
    if (!lg_sphere_overlaps_cell(l.xyz, l.w, bounds)) return false;
    if (u_grid_counts.z == 0u) return true;
    vec4 axis = u_grid_cones[2u * i + 1u];
    if (axis.w < -1.5) return true;
    vec4 apex = u_grid_cones[2u * i];
    return lg_cone_overlaps_cell(apex.xyz, axis.xyz, axis.w, apex.w, bounds);
}
// Coarse bins of 8x8 tiles (src/render/light_bins.hpp, built on the CPU): bins + 1 offsets, then the light indices
// of each bin. A tile tests only its bin's lights: a superset of those that can touch it.
layout(std430, binding = BINDING_LIGHT_GRID_BINS) readonly buffer LightGridBins { uint u_grid_bins[]; };
const uint BIN_TILES = uint(LIGHT_GRID_BIN_TILES);

#ifdef LIGHT_GRID_TILED
// 8x8 invocations, each reading 2x2 pixels of the 16x16 tile.
#if LIGHT_GRID_TILE_SIZE != 16
#error "light_cull.comp: the tiled group reads 2x2 pixels per invocation of an 8x8 group"
#endif
layout(local_size_x = 64) in;
const uint GROUP_SIZE = 64u;
#else
// One invocation per depth slice (and 32 to share the tile's pre-cull).
#if LIGHT_GRID_SLICES > 32
#error "light_cull.comp: one invocation per slice needs LIGHT_GRID_SLICES <= 32"
#endif
layout(local_size_x = 32) in;
const uint GROUP_SIZE = 32u;
#endif
const uint SHARED_LIGHTS = 1024u;  // tile pre-list; a tile touched by more lights falls back (counted)

shared uint s_count;
shared uint s_lights[SHARED_LIGHTS];
shared uint s_bin_begin, s_bin_end;  // the tile's part of its bin (first_beyond)
shared uint s_total, s_offset, s_max;  // the tile's entries over all its cells, its base offset, its longest list
#ifndef LIGHT_GRID_TILED
shared CellBounds s_bounds[LIGHT_GRID_SLICES];
shared uint s_slice_count[LIGHT_GRID_SLICES], s_slice_offset[LIGHT_GRID_SLICES];
#ifdef LIGHT_GRID_TIGHT
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2D u_depth;
// Per slice and for the whole tile, the raw depth range of the covered pixels (positive floats: bits order as values).
shared uint s_lo_bits[LIGHT_GRID_SLICES], s_hi_bits[LIGHT_GRID_SLICES];
shared uint s_tile_lo_bits, s_tile_hi_bits;
bool occupied(uint k) { return s_lo_bits[k] != floatBitsToUint(1.0); }
#else
bool occupied(uint k) { return true; }
#endif
#endif
#ifdef LIGHT_GRID_TILED
#ifdef MSAA
// Multisampled depth: the tile's range spans every sample (an edge pixel's samples may lie on different surfaces).
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2DMS u_depth;
#else
layout(binding = UNIT_GBUFFER_DEPTH) uniform sampler2D u_depth;
#endif
shared uint s_min_bits, s_max_bits;  // raw depth in [0, 1): positive floats, whose bits order like the values
#endif

// The bounds of a tile between two raw depths (as float bits), each no nearer than the near plane.
CellBounds depth_bounds(uvec2 tile, uint lo_bits, uint hi_bits) {
    float z0 = max(light_grid_view_distance(uintBitsToFloat(lo_bits)), u_grid_depth.x);
    float z1 = max(light_grid_view_distance(uintBitsToFloat(hi_bits)), u_grid_depth.x);
    return light_grid_tile_bounds(tile, z0, z1);
}

// In a bin's sorted lights [lo, hi): the first whose view distance is >= d (after: > d), by bisection.
uint first_beyond(uint bin_lights, uint lo, uint hi, float d, bool after) {
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        float m = -u_grid_spheres[u_grid_bins[bin_lights + mid]].z;
        if (after ? m <= d : m < d)
            lo = mid + 1u;
        else
            hi = mid;
    }
    return lo;
}

// Reserves the tile's `total` entries with one global atomic (none when it has none): the tile's base offset, or
// LIGHT_GRID_ALL_LIGHTS when they do not fit (then every cell of the tile falls back to all lights).
uint reserve_tile(uint total, uint longest, uint cells_with_lights, bool fits) {
    if (total == 0u && fits) return 0u;
    uint offset = atomicAdd(u_grid_requested, total);
    atomicMax(u_grid_max_cell_count, longest);
    if (!fits || offset + total > u_grid_counts.x) {
        atomicAdd(u_grid_overflowed_cells, cells_with_lights);
        return LIGHT_GRID_ALL_LIGHTS;
    }
    return offset;
}

void main() {
    uvec2 tile = gl_WorkGroupID.xy;
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        s_count = 0u;
        s_total = 0u;
        s_max = 0u;
#ifdef LIGHT_GRID_TILED
        s_min_bits = floatBitsToUint(1.0);
        s_max_bits = 0u;
#endif
    }
    barrier();
#ifdef LIGHT_GRID_TILED
    // Min/max of the raw depth (monotonic in view distance), converted once: two shared atomics per invocation.
    uvec2 base = tile * uint(LIGHT_GRID_TILE_SIZE) + 2u * uvec2(local % 8u, local / 8u);
    float lo = 1.0, hi = -1.0;
    for (uint k = 0u; k < 4u; ++k) {
        uvec2 px = base + uvec2(k & 1u, k >> 1u);
        if (all(lessThan(px, uvec2(u_grid_viewport.xy)))) {
#ifdef MSAA
            for (int i = 0; i < textureSamples(u_depth); ++i) {
                float d = texelFetch(u_depth, ivec2(px), i).r;
#else
            {
                float d = texelFetch(u_depth, ivec2(px), 0).r;
#endif
                if (d < 1.0) {
                    lo = min(lo, d);
                    hi = max(hi, d);
                }
            }
        }
    }
    if (hi >= 0.0) {
        atomicMin(s_min_bits, floatBitsToUint(lo));
        atomicMax(s_max_bits, floatBitsToUint(hi));
    }
    barrier();
    uint cell = light_grid_cell_index(tile, 0u);
    if (s_min_bits == floatBitsToUint(1.0)) {  // no covered pixel: no light needed
        if (local == 0u) u_grid_cells[cell] = LightGridCell(0u, 0u);
        return;
    }
    CellBounds tile_bounds = depth_bounds(tile, s_min_bits, s_max_bits);
#elif defined(LIGHT_GRID_TIGHT)
    // Which clusters the tile's covered pixels fall into, and their depth ranges: 8 pixels per invocation.
    if (local < u_grid_dims.z) {
        s_lo_bits[local] = floatBitsToUint(1.0);
        s_hi_bits[local] = 0u;
    }
    if (local == 0u) {
        s_tile_lo_bits = floatBitsToUint(1.0);
        s_tile_hi_bits = 0u;
    }
    barrier();
    for (uint j = local; j < uint(LIGHT_GRID_TILE_SIZE * LIGHT_GRID_TILE_SIZE); j += GROUP_SIZE) {
        uvec2 px = tile * uint(LIGHT_GRID_TILE_SIZE) + uvec2(j % uint(LIGHT_GRID_TILE_SIZE), j / uint(LIGHT_GRID_TILE_SIZE));
        if (any(greaterThanEqual(px, uvec2(u_grid_viewport.xy)))) continue;
        float d = texelFetch(u_depth, ivec2(px), 0).r;
        if (!(d < 1.0)) continue;
        float z = light_grid_view_distance(d);
        uint bits = floatBitsToUint(d);
        uint k0 = light_grid_slice(z * (1.0 - LG_SLICE_MARGIN)), k1 = light_grid_slice(z * (1.0 + LG_SLICE_MARGIN));
        for (uint k = k0; k <= k1; ++k) {
            atomicMin(s_lo_bits[k], bits);
            atomicMax(s_hi_bits[k], bits);
        }
        atomicMin(s_tile_lo_bits, bits);
        atomicMax(s_tile_hi_bits, bits);
    }
    barrier();
    if (s_tile_lo_bits == floatBitsToUint(1.0)) {  // no covered pixel: no cluster needs a light
        for (uint k = local; k < u_grid_dims.z; k += GROUP_SIZE)
            u_grid_cells[light_grid_cell_index(tile, k)] = LightGridCell(0u, 0u);
        return;
    }
    CellBounds tile_bounds = depth_bounds(tile, s_tile_lo_bits, s_tile_hi_bits);
#else
    CellBounds tile_bounds = light_grid_tile_bounds(tile, u_grid_depth.x, u_grid_depth.y);
#endif
    uint bins_x = (u_grid_dims.x + BIN_TILES - 1u) / BIN_TILES, bins_y = (u_grid_dims.y + BIN_TILES - 1u) / BIN_TILES;
    uint bin = (tile.y / BIN_TILES) * bins_x + tile.x / BIN_TILES;
    uint bin_lights = bins_x * bins_y + 1u;  // where the index part starts
    // The bin's lights come sorted by the view distance of their centres, and the largest radius follows the lists
    // (render/light_bins.hpp): only lights within that radius of the tile bounds' depth range can pass the test.
    // One invocation bisects (all 64 doing the same dependent loads cost more than the tests they save, at 1024
    // lights on llvmpipe).
    if (local == 0u) {
        uint lo = u_grid_bins[bin], hi = u_grid_bins[bin + 1u];
        float reach = uintBitsToFloat(u_grid_bins[bin_lights + u_grid_bins[bins_x * bins_y]]) * 1.001 + 1e-6;
        lo = first_beyond(bin_lights, lo, hi, -tile_bounds.hi.z - reach, false);
        s_bin_begin = lo;
        s_bin_end = first_beyond(bin_lights, lo, hi, -tile_bounds.lo.z + reach, true);
    }
    barrier();
    uint bin_end = s_bin_end;
    for (uint b = s_bin_begin + local; b < bin_end; b += GROUP_SIZE) {
        uint i = u_grid_bins[bin_lights + b];
        vec4 l = u_grid_spheres[i];
        if (light_touches(i, l, tile_bounds)) {
            uint k = atomicAdd(s_count, 1u);
            if (k < SHARED_LIGHTS) s_lights[k] = i;
        }
    }
    barrier();
    uint tile_count = s_count;
    bool fits = tile_count <= SHARED_LIGHTS;
#ifdef LIGHT_GRID_TILED
    // The tile bounds are the cell: its list is the pre-list.
    if (local == 0u) {
        s_offset = reserve_tile(tile_count, tile_count, 1u, fits);
        u_grid_cells[cell] = s_offset == LIGHT_GRID_ALL_LIGHTS ? LightGridCell(LIGHT_GRID_ALL_LIGHTS, u_counts.x)
                                                                : LightGridCell(s_offset, tile_count);
    }
    barrier();
    uint offset = s_offset;
    if (offset == LIGHT_GRID_ALL_LIGHTS) return;
    for (uint i = local; i < tile_count; i += GROUP_SIZE) u_light_indices[offset + i] = s_lights[i];
#else
    // Each light is tested against the clusters of the slices its depth range spans (one slice of margin either
    // side, so the log slice formula never skips a cluster the test would pass), counted per slice, then written
    // after one reservation for the whole tile. The slices' bounds are built once, by one invocation each.
    uint slices = u_grid_dims.z;
    if (local < slices) {
#ifdef LIGHT_GRID_TIGHT
        if (occupied(local)) s_bounds[local] = depth_bounds(tile, s_lo_bits[local], s_hi_bits[local]);
#else
        s_bounds[local] = light_grid_cluster_bounds(tile, local);
#endif
        s_slice_count[local] = 0u;
    }
    barrier();
    uint candidates = fits ? tile_count : u_counts.x;
    for (uint j = local; j < candidates; j += GROUP_SIZE) {
        uint light = fits ? s_lights[j] : j;
        vec4 l = u_grid_spheres[light];
        uint s0 = light_grid_slice(-l.z - l.w), s1 = min(light_grid_slice(-l.z + l.w) + 1u, slices - 1u);
        for (uint k = s0 > 0u ? s0 - 1u : 0u; k <= s1; ++k)
            if (occupied(k) && light_touches(light, l, s_bounds[k])) atomicAdd(s_slice_count[k], 1u);
    }
    barrier();
    uint slice = local;
    uint n = slice < slices ? s_slice_count[slice] : 0u;
    uint start = 0u;
    if (n > 0u) {
        start = atomicAdd(s_total, n);
        atomicMax(s_max, n);
    }
    barrier();
    if (local == 0u) s_offset = reserve_tile(s_total, s_max, 0u, true);
    barrier();
    if (slice < slices) {
        uint cell = light_grid_cell_index(tile, slice);
        uint offset = s_offset == LIGHT_GRID_ALL_LIGHTS ? LIGHT_GRID_ALL_LIGHTS : s_offset + start;
        if (n == 0u) {
            u_grid_cells[cell] = LightGridCell(0u, 0u);
        } else if (offset == LIGHT_GRID_ALL_LIGHTS) {
            u_grid_cells[cell] = LightGridCell(LIGHT_GRID_ALL_LIGHTS, u_counts.x);
            atomicAdd(u_grid_overflowed_cells, 1u);
        } else {
            u_grid_cells[cell] = LightGridCell(offset, n);
        }
        s_slice_offset[slice] = offset;
        s_slice_count[slice] = 0u;  // now the write cursor
    }
    barrier();
    if (s_offset == LIGHT_GRID_ALL_LIGHTS) return;
    for (uint j = local; j < candidates; j += GROUP_SIZE) {
        uint light = fits ? s_lights[j] : j;
        vec4 l = u_grid_spheres[light];
        uint s0 = light_grid_slice(-l.z - l.w), s1 = min(light_grid_slice(-l.z + l.w) + 1u, slices - 1u);
        for (uint k = s0 > 0u ? s0 - 1u : 0u; k <= s1; ++k)
            if (occupied(k) && light_touches(light, l, s_bounds[k]))
                u_light_indices[s_slice_offset[k] + atomicAdd(s_slice_count[k], 1u)] = light;
    }
#endif
}
