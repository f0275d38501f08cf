// Forward shading: every light in one pass (lights from a storage buffer, any number). With FORWARD_MULTIPASS the
// classic multi-pass variant: pass 0 shades ambient and directional lights, each later pass one point light,
// added with blending. With LIGHT_GRID (tiled and clustered modes) the point-light loop runs over the lights of the
// pixel's light-grid cell (common/light_grid.glsl, built by light_cull.comp) instead of every light.
#include "common/frame.glsl"
#include "common/material.glsl"
#include "common/lighting.glsl"
#include "common/debug_views.glsl"
#ifdef LIGHT_GRID
#include "common/light_grid_shading.glsl"
#endif

in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
    vec4 color;
    vec2 uv1;
} v_in;

layout(location = 0) out vec4 o_color;

#ifdef FORWARD_MULTIPASS
uniform int u_light_index;  // -1: ambient and directional lights
#endif

void main() {
    Surface s = material_surface(v_in.world_position, v_in.normal, v_in.uv, v_in.uv1, v_in.color, v_in.tangent,
                                 gl_FrontFacing);
    vec3 V = view_vector(s.position);
    uint view = u_counts.z;
    if (final_shading(view) && (u_materials[u_material].flags.x & MAT_UNLIT) != 0u) {
#ifdef FORWARD_MULTIPASS
        o_color = vec4(u_light_index < 0 ? s.albedo : vec3(0.0), s.opacity);  // the light passes add nothing
#else
        o_color = vec4(s.albedo, s.opacity);
#endif
    } else if (final_shading(view)) {
#ifdef FORWARD_MULTIPASS
        vec3 c = u_light_index < 0 ? shade_ambient_directional(s, V)
                                   : shade_point_light(s, u_point_lights[u_light_index], V);
#elif defined(LIGHT_GRID)
        vec3 c = shade_ambient_directional(s, V) + light_grid_shade(s, V, gl_FragCoord.xyz);
#else
        vec3 c = shade_ambient_directional(s, V) + shade_every_point_light(s, V);
#endif
        // Forward shades once per pixel and triangle: no pixel of it is shaded per sample.
        if (view == VIEW_MSAA_EDGES) c = msaa_edges_view(c, false);
        o_color = vec4(c, s.opacity);
    } else {
        uint count = 0u;
#ifdef LIGHT_GRID
        if (view == VIEW_LIGHT_COUNT) count = light_grid_reaching(s, gl_FragCoord.xyz);
        if (is_light_grid_view(view)) {
            o_color = vec4(light_grid_view_color(view, s, gl_FragCoord.xyz), 1.0);
            return;
        }
#else
        if (view == VIEW_LIGHT_COUNT)
            for (uint i = 0u; i < u_counts.x; ++i) count += point_light_reaches(s, u_point_lights[i]) ? 1u : 0u;
#endif
        o_color = vec4(debug_view_color(view, s, gl_FragCoord.z, count), 1.0);
    }
}
