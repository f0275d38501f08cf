// The light grid, mirroring src/render/light_grid.hpp: buffer layouts, cell index, slice formula, cell bounds and
// the sphere test, computed with the same arithmetic so GPU lists equal the CPU reference's
// (src/render/light_culling_reference.hpp). Culling passes define LIGHT_GRID_ACCESS as nothing to write the lists;
// shading passes read them.
#include "common/bindings.h"

#ifndef LIGHT_GRID_ACCESS
#define LIGHT_GRID_ACCESS readonly
#endif

const float LIGHT_GRID_BOUNDS_SLACK = 1e-4;  // light_grid::kBoundsSlack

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
    if (!(view_distance > u_grid_depth.x)) return 0u;
    int k = int(floor(log(view_distance) * u_grid_depth.z + u_grid_depth.w));
    return uint(clamp(k, 0, int(u_grid_dims.z) - 1));
}

uvec2 light_grid_tile(vec2 frag_coord) { return uvec2(frag_coord) / u_grid_dims.w; }

uint light_grid_cell_index(uvec2 tile, uint slice) {
    return (slice * u_grid_dims.y + tile.y) * u_grid_dims.x + tile.x;
}

// The cell a fragment reads: its tile and the slice of its view distance (-z in view space).
uint light_grid_cell(vec2 frag_coord, float view_distance) {
    return light_grid_cell_index(light_grid_tile(frag_coord), light_grid_slice(view_distance));
}

// Shading loops: `for (uint i = 0u; i < light_grid_count(c); ++i) { PointLight l = u_point_lights[light_grid_light(c, i)]; }`
uint light_grid_count(uint cell) { return u_grid_cells[cell].count; }
uint light_grid_light(uint cell, uint i) {
    uint offset = u_grid_cells[cell].offset;
    return offset == LIGHT_GRID_ALL_LIGHTS ? i : u_light_indices[offset + i];
}

float light_grid_slice_start(uint k) {
    if (k == 0u) return u_grid_depth.x;
    if (k >= u_grid_dims.z) return u_grid_depth.y;
    return u_grid_depth.x * pow(u_grid_depth.y / u_grid_depth.x, float(k) / float(u_grid_dims.z));
}

// View-space direction through a tile corner, scaled to z = -1.
vec3 light_grid_corner_ray(uvec2 corner) {
    vec2 px = min(vec2(corner * u_grid_dims.w), u_grid_viewport.xy);
    vec4 q = u_grid_inv_proj * vec4(px / u_grid_viewport.xy * 2.0 - 1.0, -1.0, 1.0);
    vec3 p = q.xyz / q.w;
    return p / -p.z;
}

struct CellBounds {
    vec3 lo, hi;       // AABB of the cell's frustum piece
    vec4 planes[4];    // side planes through the eye, normals inwards: inside when dot(n, p) + w >= 0
};

CellBounds light_grid_tile_bounds(uvec2 tile, float z0, float z1) {
    vec3 rays[4] = vec3[4](light_grid_corner_ray(tile), light_grid_corner_ray(tile + uvec2(1u, 0u)),
                           light_grid_corner_ray(tile + uvec2(1u, 1u)), light_grid_corner_ray(tile + uvec2(0u, 1u)));
    CellBounds c;
    c.lo = vec3(1e30);
    c.hi = vec3(-1e30);
    for (int i = 0; i < 4; ++i) {
        c.lo = min(c.lo, min(rays[i] * z0, rays[i] * z1));
        c.hi = max(c.hi, max(rays[i] * z0, rays[i] * z1));
    }
    float extent = max(max(abs(c.lo.x), abs(c.hi.x)), max(max(abs(c.lo.y), abs(c.hi.y)), z1));
    float slack = LIGHT_GRID_BOUNDS_SLACK * extent;
    c.lo -= vec3(slack);
    c.hi += vec3(slack);
    vec3 centre = rays[0] + rays[1] + rays[2] + rays[3];
    for (int i = 0; i < 4; ++i) {
        vec3 n = cross(rays[i], rays[(i + 1) % 4]);
        float len = length(n);
        if (len < 1e-12) {
            c.planes[i] = vec4(0.0, 0.0, 0.0, 1.0);
            continue;
        }
        n /= len;
        if (dot(n, centre) < 0.0) n = -n;
        c.planes[i] = vec4(n, slack);
    }
    return c;
}

CellBounds light_grid_cluster_bounds(uvec2 tile, uint slice) {
    return light_grid_tile_bounds(tile, light_grid_slice_start(slice), light_grid_slice_start(slice + 1u));
}

// sphere_overlaps_cell of light_grid.hpp: the sphere (view space) touches the AABB and no side plane rejects it.
bool sphere_overlaps_cell(vec3 centre, float radius, CellBounds c) {
    vec3 outside = max(max(c.lo - centre, centre - c.hi), vec3(0.0));
    if (dot(outside, outside) > radius * radius) return false;
    for (int i = 0; i < 4; ++i)
        if (dot(c.planes[i].xyz, centre) + c.planes[i].w < -radius) return false;
    return true;
}
