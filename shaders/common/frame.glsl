// Per-frame data shared by every pass. Layout mirrors lucerna::FrameUniforms (src/render/gpu_layouts.hpp).
#include "common/bindings.h"
#include "common/light_shape.h"

layout(std140, binding = BINDING_FRAME) uniform Frame {
    mat4 u_view;
    mat4 u_proj;
    mat4 u_view_proj;
    mat4 u_inv_view_proj;
    vec4 u_camera_pos;          // the eye as a homogeneous point: (eye, 1), or (towards the camera, 0) orthographic
    vec4 u_ambient;             // rgb: ambient light, multiplies the albedo
    vec4 u_dir_direction[MAX_DIRECTIONAL_LIGHTS];  // xyz: direction towards the light
    vec4 u_dir_color[MAX_DIRECTIONAL_LIGHTS];      // rgb: colour * intensity
    uvec4 u_counts;             // x: point lights, y: directional lights, z: view mode, w: ENV_* flags
    vec4 u_viewport;            // width, height, 1/width, 1/height
    vec4 u_environment;         // x: intensity, y, z: cos, sin of its rotation about +Y, w: pre-filtered mips - 1
};

// Unit vector from `position` (world) towards the viewer: towards the eye, or the one view direction of an
// orthographic camera (its eye is at infinity: u_camera_pos.w = 0).
vec3 view_vector(vec3 position) { return normalize(u_camera_pos.xyz - position * u_camera_pos.w); }

struct PointLight {         // point and spot lights
    vec4 position_radius;  // xyz position, w radius (no light beyond it)
    vec4 color;            // rgb colour * intensity, w LIGHT_FALLOFF_*
    vec4 spot;             // the cone, packed (common/light_shape.h); (0, 0, 0, 1) for a point light
};

layout(std430, binding = BINDING_POINT_LIGHTS) readonly buffer PointLights {
    PointLight u_point_lights[];
};
