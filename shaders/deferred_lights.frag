// Point-light volumes: shade the G-buffer pixel with one light, added into a float accumulation target.
// Back faces are drawn with depth test GEQUAL, so a pixel is touched only where the scene surface lies in front of
// the volume's far side — this stays correct with the camera inside the volume. With MSAA the G-buffer is
// multisampled and read at sample 0 (gbuffer.glsl); the accumulation has one sample per pixel and the pixels whose
// samples differ are left out by the stencil (compose-edges lights them per sample).
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/lighting.glsl"
#include "common/gbuffer.glsl"

flat in uint v_light;

// Depth and stencil tested before shading (the pass writes neither): with MSAA the per-sample pass then never runs
// for the pixels the stencil leaves out, despite the discards below.
layout(early_fragment_tests) in;

layout(location = 0) out vec4 o_light;  // rgb: light, a: 1 per light that reaches the pixel (light count view)

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = gbuffer_depth(pixel);
    if (depth >= 1.0) discard;  // background
    Surface s = gbuffer_surface(pixel, gbuffer_frag_coord(), depth);
    PointLight light = u_point_lights[v_light];
    if (!point_light_reaches(s, light)) discard;
    o_light = vec4(shade_point_light(s, light, view_vector(s.position)), 1.0);
}
