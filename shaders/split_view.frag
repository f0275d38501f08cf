// The viewer's split view (app/viewer/split_view.hpp): picture A left of the divider and B right of it, a thin line
// between, or the difference |A - B| x gain over the whole window. Both pictures are read as their stored sRGB
// bytes (RGBA8 views) and written as bytes: what each side shows is exactly what `lucerna render` writes.
layout(binding = 0) uniform sampler2D u_a;
layout(binding = 1) uniform sampler2D u_b;
uniform float u_divider;  // window x of the divider, pixels
uniform int u_difference;
uniform float u_gain;

layout(location = 0) out vec4 o_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 a = texelFetch(u_a, p, 0).rgb, b = texelFetch(u_b, p, 0).rgb;
    if (u_difference != 0) {
        o_color = vec4(min(abs(a - b) * u_gain, vec3(1.0)), 1.0);
        return;
    }
    float d = gl_FragCoord.x - u_divider;
    o_color = vec4(abs(d) < 1.0 ? vec3(1.0, 0.85, 0.2) : d < 0.0 ? a : b, 1.0);
}
