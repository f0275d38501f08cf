// Blinn-Phong and the glTF metallic-roughness BRDF, in linear colour, chosen per surface (Surface::model). The one
// implementation both forward and deferred paths include. Mirrored on the CPU by tests/support/blinn_phong.hpp and
// tests/support/gltf_brdf.hpp (with tests/support/point_falloff.hpp) for probe-pixel tests.
#include "common/frame.glsl"
#include "common/surface.glsl"
#include "common/environment.glsl"
#include "common/shadows.glsl"

vec3 blinn_phong(Surface s, vec3 L, vec3 radiance, vec3 V) {
    float ndl = max(dot(s.normal, L), 0.0);
    vec3 H = normalize(L + V);
    float spec = ndl > 0.0 ? pow(max(dot(s.normal, H), 0.0), s.shininess) : 0.0;
    return (s.albedo * ndl + s.specular * spec) * radiance;
}

const float PI = 3.14159265358979;

// GGX distribution times the height-correlated Smith-GGX visibility term, for alpha = roughness^2.
float ggx_specular(float ndl, float ndv, float ndh, float alpha) {
    float a2 = max(alpha * alpha, 1e-8);
    float d = ndh * ndh * (a2 - 1.0) + 1.0;
    float D = a2 / (PI * d * d);
    float vis_denom = ndl * sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * sqrt(ndl * ndl * (1.0 - a2) + a2);
    return vis_denom > 0.0 ? D * 0.5 / vis_denom : 0.0;
}

// glTF 2.0 specification, appendix B: Cook-Torrance with the GGX distribution, the height-correlated Smith-GGX
// visibility term, Schlick's Fresnel with F0 = mix(0.04, base, metallic), and Lambert diffuse (1 - F)(1 - metal)
// base / pi. Roughness is perceptual (alpha = roughness^2).
vec3 gltf_base_brdf(Surface s, vec3 L, vec3 radiance, vec3 V) {
    vec3 N = s.normal;
    float ndl = dot(N, L);
    if (ndl <= 0.0) return vec3(0.0);
    float ndv = max(abs(dot(N, V)), 1e-4);
    vec3 H = normalize(L + V);
    float ndh = max(dot(N, H), 0.0);
    float vdh = max(dot(V, H), 0.0);
    // Fresnel: the dielectric lobe's Schlick from F0 to 1 weighted by KHR_materials_specular's factor (the Sample
    // Viewer's F_Schlick(F0 w, w)), the metal's from the base colour; mixed by metallic. Without the extension
    // (F0 0.04, w 1) this is Schlick from mix(0.04, base, metallic).
    float x = pow(1.0 - vdh, 5.0);
    vec3 F = mix(s.specular_weight * (s.specular + (1.0 - s.specular) * x), s.albedo + (1.0 - s.albedo) * x, s.metallic);
    vec3 diffuse = (1.0 - F) * (1.0 - s.metallic) * s.albedo / PI;
    return (diffuse + F * ggx_specular(ndl, ndv, ndh, s.roughness * s.roughness)) * radiance * ndl;
}

#ifdef CLEARCOAT
// KHR_materials_clearcoat: a dielectric layer (IOR 1.5, F0 0.04) over the material, its GGX lobe on its own normal
// and roughness. The spec's fresnel_coat: mix(base, layer, clearcoat x Fresnel(N_coat . V)), so the coat takes away
// from everything beneath it (light, environment and emission) what it reflects.
float clearcoat_weight(Surface s, vec3 V) {
    float ndv = clamp(dot(s.clearcoat_normal, V), 0.0, 1.0);
    return s.clearcoat * (0.04 + 0.96 * pow(1.0 - ndv, 5.0));
}

vec3 clearcoat_lobe(Surface s, vec3 L, vec3 radiance, vec3 V) {
    vec3 N = s.clearcoat_normal;
    float ndl = dot(N, L);
    if (ndl <= 0.0) return vec3(0.0);
    float ndv = max(abs(dot(N, V)), 1e-4);
    float ndh = max(dot(N, normalize(L + V)), 0.0);
    float alpha = s.clearcoat_roughness * s.clearcoat_roughness;
    return ggx_specular(ndl, ndv, ndh, alpha) * radiance * ndl;
}
#endif

vec3 gltf_brdf(Surface s, vec3 L, vec3 radiance, vec3 V) {
    vec3 c = gltf_base_brdf(s, L, radiance, V);
#ifdef CLEARCOAT
    if (s.clearcoat > 0.0) c = mix(c, clearcoat_lobe(s, L, radiance, V), clearcoat_weight(s, V));
#endif
    return c;
}

vec3 surface_brdf(Surface s, vec3 L, vec3 radiance, vec3 V) {
    if (s.model == MODEL_METALLIC_ROUGHNESS) return gltf_brdf(s, L, radiance, V);
    return blinn_phong(s, L, radiance, V);
}

// Both falloffs reach exactly zero at the radius, so a light affects only pixels inside its sphere (which the light
// volumes and the culled modes rely on). The formulas are in common/bindings.h.
float point_attenuation(float distance, float radius, float falloff) {
    float x = distance / radius;
    if (falloff == float(LIGHT_FALLOFF_INVERSE_SQUARE)) {
        float x2 = x * x;
        return clamp(1.0 - x2 * x2, 0.0, 1.0) / max(distance * distance, 1e-8);
    }
    float w = clamp(1.0 - x * x, 0.0, 1.0);
    return w * w;
}

// Point and spot lights: a spot's cone multiplies the falloff (1 for a point light, with no branch on the type).
// Returns the attenuation, 0 where the light does not reach, and the direction towards the light in L.
float point_light_falloff(Surface s, PointLight light, out vec3 L) {
    vec3 to_light = light.position_radius.xyz - s.position;
    float d = length(to_light);
    L = to_light / max(d, 1e-6);
    return point_attenuation(d, light.position_radius.w, float(ls_falloff(light.color.w))) *
           ls_spot_attenuation(light.spot, L);
}

// A point or spot light with its shadow (common/shadows.glsl) where it has one: one light per invocation (the
// deferred light volumes, the multipass light passes, and the shadowed lights' own loop below).
vec3 shade_point_light(Surface s, PointLight light, vec3 V) {
    vec3 L;
    float att = point_light_falloff(s, light, L);
    if (att <= 0.0) return vec3(0.0);
    att *= local_shadow(light, s.position, s.normal, L);  // 1 for a light without shadows
    return surface_brdf(s, L, light.color.rgb * att, V);
}

// The loops over many lights (every light, a cell's list) shade a light without its shadow and leave a shadowed one
// to shade_shadowed_lights: no shadow filter (whose taps are loops) inside them. llvmpipe ends a shader invocation
// after 65,535 loop iterations of all its loops together and counts each inner loop once per outer iteration even
// where it does not run, so the filter inside made 3 per light and stopped the loops after ~21,800 lights; on a GPU
// the loops also carry no shadow code (registers, divergence). docs/light-culling.md.
vec3 shade_unshadowed_point_light(Surface s, PointLight light, vec3 V) {
    if (ls_shadow_slot(light.color.w) >= 0) return vec3(0.0);
    vec3 L;
    float att = point_light_falloff(s, light, L);
    return att > 0.0 ? surface_brdf(s, L, light.color.rgb * att, V) : vec3(0.0);
}

// The lights with a shadow slot this frame (at most MAX_SHADOW_LIGHTS, listed by the shadow step), each once,
// wherever they reach: what the many-light loops left out.
vec3 shade_shadowed_lights(Surface s, vec3 V) {
    vec3 c = vec3(0.0);
    for (uint k = 0u; k < u_local_count.x; ++k)
        c += shade_point_light(s, u_point_lights[u_local_light[k >> 2][k & 3u]], V);
    return c;
}

// Every point light of the frame, two per iteration (so that 65,536 lights stay within llvmpipe's cap above).
vec3 shade_every_point_light(Surface s, vec3 V) {
    vec3 c = vec3(0.0);
    uint n = u_counts.x;
    for (uint i = 0u; i < n; i += 2u) {
        c += shade_unshadowed_point_light(s, u_point_lights[i], V);
        if (i + 1u < n) c += shade_unshadowed_point_light(s, u_point_lights[i + 1u], V);
    }
    return c + shade_shadowed_lights(s, V);
}

bool point_light_reaches(Surface s, PointLight light) {
    vec3 to_light = light.position_radius.xyz - s.position;
    float d = length(to_light);
    return d < light.position_radius.w && ls_spot_attenuation(light.spot, to_light / max(d, 1e-6)) > 0.0;
}

// The environment (or, without one, the flat ambient term), emission and every directional light. Flat ambient on
// glTF surfaces: ambient x base colour x occlusion.
vec3 shade_ambient_directional(Surface s, vec3 V) {
    if (s.model == MODEL_METALLIC_ROUGHNESS) {
        vec3 c = (environment_on() ? environment_gltf(s, V) : u_ambient.rgb * s.albedo * s.occlusion) + s.emission;
#ifdef CLEARCOAT
        // The coat reflects the environment (or the flat ambient light, as a uniform environment would) over it.
        if (s.clearcoat > 0.0)
            c = mix(c, (environment_on() ? environment_clearcoat(s, V) : u_ambient.rgb) * s.occlusion,
                    clearcoat_weight(s, V));
#endif
        for (uint i = 0u; i < u_counts.y; ++i) {
            vec3 L = normalize(u_dir_direction[i].xyz);
            c += gltf_brdf(s, L, u_dir_color[i].rgb * directional_shadow(i, s.position, s.normal, L), V);
        }
        return c;
    }
    vec3 c = (environment_on() ? environment_blinn_phong(s, V) : u_ambient.rgb * s.albedo) + s.emission;
    for (uint i = 0u; i < u_counts.y; ++i) {
        vec3 L = normalize(u_dir_direction[i].xyz);
        c += blinn_phong(s, L, u_dir_color[i].rgb * directional_shadow(i, s.position, s.normal, L), V);
    }
    return c;
}

