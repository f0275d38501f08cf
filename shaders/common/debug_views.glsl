// Diagnostic views shared by forward and deferred (linear values; the sRGB target encodes them on write, so
// debug_view_color undoes that to show the raw value, e.g. normal (0,0,1) reads as (128,128,255)).
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/environment.glsl"
#include "common/shadows.glsl"

vec3 srgb_to_linear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

// Heat colour for a light count: black at 0, blue -> green -> red up to 32 lights.
vec3 light_count_color(uint count) {
    float t = clamp(float(count) / 32.0, 0.0, 1.0);
    if (count == 0u) return vec3(0.0);
    return t < 0.5 ? mix(vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 0.0), t * 2.0)
                   : mix(vec3(0.0, 1.0, 0.0), vec3(1.0, 0.0, 0.0), t * 2.0 - 1.0);
}

// The final picture is shaded in views that show it tinted (VIEW_MSAA_EDGES).
bool final_shading(uint view) { return view == VIEW_FINAL || view == VIEW_MSAA_EDGES; }

// VIEW_MSAA_EDGES: the final colour as grey, or magenta over it where the pixel was shaded per sample.
vec3 msaa_edges_view(vec3 final_color, bool per_sample) {
    float grey = dot(final_color, vec3(0.2126, 0.7152, 0.0722)) * 0.6;
    return per_sample ? mix(vec3(grey), vec3(1.0, 0.0, 1.0), 0.8) : vec3(grey);
}

float linear_depth01(float depth) {
    // u_proj is a standard perspective matrix: recover view-space distance and map near..far to 0..1.
    float z_ndc = depth * 2.0 - 1.0;
    float a = u_proj[2][2], b = u_proj[3][2];
    float view_z = b / (z_ndc + a);
    float n = b / (a - 1.0), f = b / (a + 1.0);
    return clamp((view_z - n) / (f - n), 0.0, 1.0);
}

vec3 debug_view_color(uint view, Surface s, float depth, uint light_count) {
    vec3 c = vec3(0.0);
    if (view == VIEW_ALBEDO) return s.albedo;  // albedo is already linear: shows as the texture looks
    if (view == VIEW_NORMAL) c = s.normal * 0.5 + 0.5;
    else if (view == VIEW_SPECULAR) return s.specular;
    else if (view == VIEW_DEPTH) c = vec3(linear_depth01(depth));
    // A triangle wave of the world position (white on integer planes, black half-way), not fract(): it has no
    // jump, so deferred's reconstructed position (off by ~1e-6) shows the same colour as forward's on the integer
    // planes that scenes are built on.
    else if (view == VIEW_POSITION) c = abs(fract(s.position) * 2.0 - 1.0);
    else if (view == VIEW_LIGHT_COUNT) c = light_count_color(light_count);
    else if (view == VIEW_BASE_COLOR) return s.albedo;
    else if (view == VIEW_ROUGHNESS) c = vec3(s.roughness);  // raw value, as the normal view shows it
    else if (view == VIEW_METALLIC) c = vec3(s.metallic);
    else if (view == VIEW_OCCLUSION) c = vec3(s.occlusion);
    // Linear radiance as lighting uses it (black without an environment).
    else if (view == VIEW_IRRADIANCE) return environment_on() ? environment_irradiance(s.normal) : vec3(0.0);
    else if (view == VIEW_CASCADES) {
        // One colour per cascade (red, green, blue, yellow; grey past the last), at a third where shadowed.
        const vec3 colors[5] = vec3[5](vec3(1, 0.25, 0.25), vec3(0.25, 1, 0.25), vec3(0.3, 0.45, 1), vec3(1, 1, 0.25),
                                       vec3(0.5));
        if (!shadows_on() || u_counts.y <= u_shadow_info.y) return vec3(0.0);
        uint cascade = shadow_cascade(-(u_view * vec4(s.position, 1.0)).z);
        vec3 L = normalize(u_dir_direction[u_shadow_info.y].xyz);
        float lit = directional_shadow(u_shadow_info.y, s.position, s.normal, L);
        return colors[min(cascade, 4u)] * (0.33 + 0.67 * lit);
    } else if (view == VIEW_REFLECTION) {
        float roughness = environment_roughness(s);
        vec3 R = environment_reflection(s.normal, view_vector(s.position), roughness);
        return environment_on() ? environment_radiance(R, roughness) : vec3(0.0);
    }
    return srgb_to_linear(c);
}
