// Test kernel (tests/gl/light_grid_gpu_test.cpp): one invocation per cluster culls every light with the shared
// light_grid.glsl test and packs its list with the overflow policy of src/render/light_grid.hpp. The real culling
// passes (work groups per tile, shared memory) come with the culled render modes; this checks the GLSL mirror.
layout(local_size_x = 64) in;
#include "common/bindings.h"
struct PointLight { vec4 position_radius; vec4 color; };
layout(std430, binding = BINDING_POINT_LIGHTS) readonly buffer PointLights { PointLight u_point_lights[]; };
#include "common/light_grid.glsl"
uniform mat4 u_view;
uniform uint u_light_count;
void main() {
    uint cell = gl_GlobalInvocationID.x;
    if (cell >= u_grid_counts.y) return;
    uint tiles = u_grid_dims.x * u_grid_dims.y;
    uint slice = cell / tiles, t = cell % tiles;
    CellBounds b = light_grid_cluster_bounds(uvec2(t % u_grid_dims.x, t / u_grid_dims.x), slice);
    uint count = 0u;
    for (uint i = 0u; i < u_light_count; ++i) {
        vec4 l = u_point_lights[i].position_radius;
        if (lg_sphere_overlaps_cell((u_view * vec4(l.xyz, 1.0)).xyz, l.w, b)) ++count;
    }
    uint offset = atomicAdd(u_grid_requested, count);
    atomicMax(u_grid_max_cell_count, count);
    if (offset + count > u_grid_counts.x) {
        u_grid_cells[cell] = LightGridCell(LIGHT_GRID_ALL_LIGHTS, u_light_count);
        atomicAdd(u_grid_overflowed_cells, 1u);
        return;
    }
    uint n = 0u;
    for (uint i = 0u; i < u_light_count; ++i) {
        vec4 l = u_point_lights[i].position_radius;
        if (lg_sphere_overlaps_cell((u_view * vec4(l.xyz, 1.0)).xyz, l.w, b)) u_light_indices[offset + n++] = i;
    }
    u_grid_cells[cell] = LightGridCell(offset, count);
}
