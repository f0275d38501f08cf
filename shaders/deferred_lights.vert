// Point- and spot-light volumes: one instance per light, a unit icosphere scaled to enclose the light's bounding
// sphere (a spot's cone is enclosed by a smaller one, common/light_shape.h).
#include "common/frame.glsl"

layout(location = 0) in vec3 a_position;

uniform float u_volume_scale;  // icosphere inradius correction so the mesh encloses the sphere

flat out uint v_light;

void main() {
    PointLight light = u_point_lights[gl_InstanceID];
    vec4 bounds = ls_bounding_sphere(light.position_radius, light.spot);
    vec3 world = bounds.xyz + a_position * bounds.w * u_volume_scale;
    v_light = uint(gl_InstanceID);
    gl_Position = u_view_proj * vec4(world, 1.0);
}
