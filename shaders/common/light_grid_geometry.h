// The light grid's geometry, written once for C++ and GLSL (like bindings.h): the slice formula, the cell index,
// the corner lines (through the eye for a perspective projection, parallel to -Z for an orthographic one), a tile's
// bounds, the sphere-vs-cell test and the view distance of a depth value. The CPU grid
// (src/render/light_grid.hpp, which includes this inside namespace lucerna::light_grid_geometry) and the shaders
// (common/light_grid.glsl, light_cull.comp) call these same functions, so both sides run the same float operations
// in the same order and the GPU's lists equal the CPU reference's (docs/light-culling.md).
//
// Rules that keep it valid in both languages: by-value parameters only (no uniforms, references or arrays), GLSL
// constructor syntax (vec3(x), int(x)), float literals with an `f` suffix, no swizzles (vec3(v) truncates a vec4 in
// both), functions marked LG_FN and constants LG_CONST. C++ includes <cstdint> and <glm/glm.hpp> before this file
// (the shader loader would read any #include here, even one under #ifdef).
#ifndef LUCERNA_LIGHT_GRID_GEOMETRY_H
#define LUCERNA_LIGHT_GRID_GEOMETRY_H

#ifdef __cplusplus
namespace lucerna::light_grid_geometry {
using namespace glm;
using uint = std::uint32_t;
#define LG_FN inline
#define LG_CONST inline constexpr
#else
#define LG_FN
#define LG_CONST const
#endif

// Relative slack added to every cell's bounds so that float differences between the pass that builds the lists and
// the shader that picks a pixel's cell can only add lights, never lose one.
LG_CONST float LG_BOUNDS_SLACK = 1e-4f;
// Tight clusters (bounded by their pixels' depths): a pixel bounds the clusters of its view distance x (1 -+ this),
// so that the slice the shading computes from the same depth, in another program, is always one it bounded.
LG_CONST float LG_SLICE_MARGIN = 1e-5f;

// A cell's view-space bounds: the AABB of its frustum piece and its four side planes (through the eye, normals
// pointing inwards). Both are conservative; a sphere must pass both to be listed.
struct CellBounds {
    vec3 lo;
    vec3 hi;
    vec4 planes[4];  // xyz normal, w offset: inside when dot(n, p) + w >= 0
};

// Cell index of tile `tile` (of `tiles` = tiles_x, tiles_y) in depth slice `slice`.
LG_FN uint lg_cell_index(uvec2 tile, uint slice, uvec2 tiles) { return (slice * tiles.y + tile.y) * tiles.x + tile.x; }

// Slice of a view distance: floor(log(z) * scale + bias), clamped to [0, slices - 1] (0 at or before near, and for
// NaN). scale = slices / log(far / near), bias = -slices * log(near) / log(far / near).
LG_FN uint lg_slice_of(float view_distance, float near_plane, float scale, float bias, uint slices) {
    if (!(view_distance > near_plane)) return 0u;
    int k = int(floor(log(view_distance) * scale + bias));
    return uint(clamp(k, 0, int(slices) - 1));
}

// View distance where slice k starts: near * (far / near)^(k / slices); k >= slices gives far.
LG_FN float lg_slice_start(uint k, uint slices, float near_plane, float far_plane) {
    if (k == 0u) return near_plane;
    if (k >= slices) return far_plane;
    return near_plane * pow(far_plane / near_plane, float(k) / float(slices));
}

// An orthographic projection keeps w: its inverse's last row is (0, 0, 0, 1). A perspective one divides by -z.
LG_FN bool lg_orthographic(mat4 inv_proj) {
    return inv_proj[0][3] == 0.0f && inv_proj[1][3] == 0.0f && inv_proj[2][3] == 0.0f && inv_proj[3][3] == 1.0f;
}

// A tile corner's line in view space is origin + ray * d at view distance d. The ray: through the eye and corner
// `corner` (in tiles; clamped to the viewport's edge), scaled to z = -1, or (orthographic) straight down -Z.
LG_FN vec3 lg_corner_ray(mat4 inv_proj, vec2 viewport, uint tile_size, uvec2 corner) {
    if (lg_orthographic(inv_proj)) return vec3(0.0f, 0.0f, -1.0f);
    vec2 px = min(vec2(corner * tile_size), viewport);
    vec4 q = inv_proj * vec4(px / viewport * 2.0f - 1.0f, -1.0f, 1.0f);
    vec3 p = vec3(q) / q.w;
    return p / -p.z;
}

// The origin: the eye (0) for a perspective projection, the corner's x, y at z = 0 for an orthographic one.
LG_FN vec3 lg_corner_origin(mat4 inv_proj, vec2 viewport, uint tile_size, uvec2 corner) {
    if (!lg_orthographic(inv_proj)) return vec3(0.0f);
    vec2 px = min(vec2(corner * tile_size), viewport);
    vec4 q = inv_proj * vec4(px / viewport * 2.0f - 1.0f, -1.0f, 1.0f);
    return vec3(q.x, q.y, 0.0f);
}

// Side plane through the corner lines a (oa + ra d) and b (ob + rb d), normal towards `centre` (a point inside the
// tile); `slack` added to the offset. Through the eye (perspective: oa = ob = 0) it is cross(ra, rb) with offset
// slack, the float operations unchanged by the origins. Degenerate (impossible with ceil-divided tiles): a plane
// that rejects nothing.
LG_FN vec4 lg_side_plane(vec3 oa, vec3 ra, vec3 ob, vec3 rb, vec3 centre, float slack) {
    vec3 n = cross(ra, (ob + rb) - oa);
    float len = length(n);
    if (len < 1e-12f) return vec4(0.0f, 0.0f, 0.0f, 1.0f);
    n /= len;
    if (dot(n, centre - oa) < 0.0f) n = -n;
    return vec4(n, slack - dot(n, oa));
}

// Bounds of the tile with corner lines (o0, r0)..(o3, r3) (counter-clockwise from the bottom-left) between view
// distances z0 <= z1, grown by LG_BOUNDS_SLACK times the largest coordinate.
LG_FN CellBounds lg_tile_bounds(vec3 o0, vec3 r0, vec3 o1, vec3 r1, vec3 o2, vec3 r2, vec3 o3, vec3 r3, float z0,
                                float z1) {
    CellBounds c;
    vec3 a0 = o0 + r0 * z0, a1 = o1 + r1 * z0, a2 = o2 + r2 * z0, a3 = o3 + r3 * z0;
    vec3 b0 = o0 + r0 * z1, b1 = o1 + r1 * z1, b2 = o2 + r2 * z1, b3 = o3 + r3 * z1;
    c.lo = min(min(min(a0, b0), min(a1, b1)), min(min(a2, b2), min(a3, b3)));
    c.hi = max(max(max(a0, b0), max(a1, b1)), max(max(a2, b2), max(a3, b3)));
    float extent = max(max(abs(c.lo.x), abs(c.hi.x)), max(max(abs(c.lo.y), abs(c.hi.y)), z1));
    float slack = LG_BOUNDS_SLACK * extent;
    c.lo -= vec3(slack);
    c.hi += vec3(slack);
    vec3 centre = (o0 + r0) + (o1 + r1) + (o2 + r2) + (o3 + r3);  // 4x the tile's centre at d = 1 (0 + r: exact)
    centre = centre * 0.25f;
    c.planes[0] = lg_side_plane(o0, r0, o1, r1, centre, slack);
    c.planes[1] = lg_side_plane(o1, r1, o2, r2, centre, slack);
    c.planes[2] = lg_side_plane(o2, r2, o3, r3, centre, slack);
    c.planes[3] = lg_side_plane(o3, r3, o0, r0, centre, slack);
    return c;
}

// The culling test: the sphere (view space) touches the cell's AABB and is not wholly outside any side plane.
// Conservative: a point of the cell within `radius` of `centre` always passes.
LG_FN bool lg_sphere_overlaps_cell(vec3 centre, float radius, CellBounds c) {
    vec3 outside = max(max(c.lo - centre, centre - c.hi), vec3(0.0f));
    if (dot(outside, outside) > radius * radius) return false;
    for (int i = 0; i < 4; ++i)
        if (dot(vec3(c.planes[i]), centre) + c.planes[i].w < -radius) return false;
    return true;
}

// A spot's cone (view-space apex, unit axis, cosine of its half angle up to 90 degrees, length `range`) against the
// sphere around the cell's AABB (Wronski's cone-sphere test). Conservative: cos x perpendicular - along x sin is never
// more than the distance from the sphere's centre to the cone, so a cell the cone touches always passes. Applied
// after lg_sphere_overlaps_cell with the cone's bounding sphere, it drops the cells beside a narrow cone.
LG_FN bool lg_cone_overlaps_cell(vec3 apex, vec3 axis, float cos_half, float range, CellBounds c) {
    vec3 centre = (c.lo + c.hi) * 0.5f;
    vec3 half_size = (c.hi - c.lo) * 0.5f;
    float r = length(half_size);
    vec3 v = centre - apex;
    float along = dot(v, axis);
    float perpendicular = sqrt(max(dot(v, v) - along * along, 0.0f));
    float sin_half = sqrt(max(1.0f - cos_half * cos_half, 0.0f));
    if (cos_half * perpendicular - along * sin_half > r) return false;  // beside the cone
    if (along > r + range) return false;                                 // beyond its reach
    return along >= -r;                                                  // not behind the apex
}

// View distance (-z in view space) of a window-space depth in [0, 1] (OpenGL's default depth range).
LG_FN float lg_view_distance_from_depth(float depth, mat4 inv_proj) {
    vec4 q = inv_proj * vec4(0.0f, 0.0f, depth * 2.0f - 1.0f, 1.0f);
    return -q.z / q.w;
}

#undef LG_FN
#undef LG_CONST
#ifdef __cplusplus
}  // namespace lucerna::light_grid_geometry
#endif

#endif
