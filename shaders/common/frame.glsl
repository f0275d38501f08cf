// Per-frame data shared by every pass. Layout mirrors lucerna::FrameUniforms (src/render/gpu_layouts.hpp).
layout(std140, binding = 0) uniform Frame {
    mat4 u_view;
    mat4 u_proj;
    mat4 u_view_proj;
    mat4 u_inv_view_proj;
    vec4 u_camera_pos;          // xyz
    vec4 u_ambient;             // rgb: ambient light, multiplies the albedo
    vec4 u_dir_direction[4];    // xyz: direction towards the light
    vec4 u_dir_color[4];        // rgb: colour * intensity
    uvec4 u_counts;             // x: point lights, y: directional lights, z: view mode
    vec4 u_viewport;            // width, height, 1/width, 1/height
};

struct PointLight {
    vec4 position_radius;  // xyz position, w radius (no light beyond it)
    vec4 color;            // rgb colour * intensity
};

layout(std430, binding = 1) readonly buffer PointLights {
    PointLight u_point_lights[];
};

// View modes (u_counts.z): what the final image shows.
const uint VIEW_FINAL = 0u;
const uint VIEW_ALBEDO = 1u;
const uint VIEW_NORMAL = 2u;
const uint VIEW_SPECULAR = 3u;
const uint VIEW_DEPTH = 4u;
const uint VIEW_POSITION = 5u;
const uint VIEW_LIGHT_COUNT = 6u;
