// Image-based lighting: the environment's irradiance (a small cube map of the exact cosine-weighted integral) for
// diffuse light and its GGX pre-filtered cube map with the DFG table for specular light (Karis 2013, the
// split sum), with Filament's multiple-scattering energy compensation (Fdez-Aguera 2019). Everything is made once per
// environment by the env_*.comp shaders (src/render/environment_maps.hpp); the conventions are in docs/environment.md.
// Included by common/lighting.glsl, so every render path shades the environment with these same functions.
#include "common/frame.glsl"
#include "common/surface.glsl"

layout(binding = UNIT_ENV_PREFILTERED) uniform samplerCube u_env_prefiltered;
layout(binding = UNIT_ENV_DFG) uniform sampler2D u_env_dfg;
layout(binding = UNIT_ENV_IRRADIANCE) uniform samplerCube u_env_irradiance;  // rgb: irradiance / pi

bool environment_on() { return (u_counts.w & ENV_ON) != 0u; }

// World direction -> the map's own: the environment turned by +rotation about +Y shows map direction m at world
// direction R(rotation) m, so a lookup turns the world direction back.
vec3 environment_direction(vec3 d) {
    float c = u_environment.y, s = u_environment.z;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// Irradiance / pi at unit normal n (radiance units: a uniform environment of radiance 1 gives 1), times intensity.
vec3 environment_irradiance(vec3 n) {
    return textureLod(u_env_irradiance, environment_direction(n), 0.0).rgb * u_environment.x;
}

// Pre-filtered radiance towards `d` for perceptual roughness r: mip r * (mips - 1), as the maps were made.
vec3 environment_radiance(vec3 d, float roughness) {
    return textureLod(u_env_prefiltered, environment_direction(d), roughness * u_environment.w).rgb * u_environment.x;
}

// Where to read the pre-filtered map for a surface: the mirror direction, bent towards the normal as roughness grows
// (Filament's dominant direction, mix(R, N, alpha^2)). The pre-filter assumed N = V = R; for a rough lobe seen at an
// angle the light that reaches the eye comes from nearer the normal. Against a Monte-Carlo integral of the BRDF under
// a sharp map (scripts/reference/mc_pixels.py), a roughness-1 metal's downward side reads 185 (sRGB red) for a truth
// of 195, where R alone gave 123. three.js bends by alpha (closer at roughness 0.75 facing down, 129 against 116 for a
// truth of 156, but 16 too bright facing up at 0.5; 82.5% against 84.8% of pixels within 8/255 of three.js).
vec3 environment_reflection(vec3 N, vec3 V, float roughness) {
    float alpha = roughness * roughness;
    return normalize(mix(reflect(-V, N), N, alpha * alpha));
}

// The roughness a Blinn-Phong exponent stands for: alpha = sqrt(2 / (n + 2)) (Walter et al. 2007, the GGX lobe of
// the same width), perceptual roughness = sqrt(alpha). Ns 1 -> 0.90, 10 -> 0.64, 100 -> 0.37, 1000 -> 0.21.
float blinn_phong_roughness(float shininess) { return pow(2.0 / (max(shininess, 0.0) + 2.0), 0.25); }

// The surface's perceptual roughness for the environment lookup (Blinn-Phong from its exponent).
float environment_roughness(Surface s) {
    return s.model == MODEL_METALLIC_ROUGHNESS ? s.roughness : blinn_phong_roughness(s.shininess);
}

// glTF metallic-roughness under the environment: specular = pre-filtered radiance x DFG, diffuse = irradiance x
// base x (1 - metal) x (1 - specular albedo), both times occlusion.
vec3 environment_gltf(Surface s, vec3 V) {
    vec3 N = s.normal;
    float ndv = clamp(dot(N, V), 1e-4, 1.0);
    vec2 dfg = textureLod(u_env_dfg, vec2(ndv, s.roughness), 0.0).xy;
    // The split sum's scale and bias with the dielectric lobe's F0 x w and f90 = w (KHR_materials_specular; 0.04, 1
    // without it): albedo = f0 (dfg.y - dfg.x) + f90 dfg.x.
    vec3 f0 = mix(s.specular * s.specular_weight, s.albedo, s.metallic);
    vec3 f90 = vec3(mix(s.specular_weight, 1.0, s.metallic));
    vec3 albedo = f0 * (dfg.y - dfg.x) + f90 * dfg.x;  // single-scattering specular albedo
    vec3 compensation = (u_counts.w & ENV_ENERGY_COMPENSATION) != 0u ? 1.0 + f0 * (1.0 / max(dfg.y, 1e-4) - 1.0)
                                                                      : vec3(1.0);
    vec3 specular = albedo * compensation * environment_radiance(environment_reflection(N, V, s.roughness), s.roughness);
    vec3 diffuse = s.albedo * (1.0 - s.metallic) * (1.0 - albedo) * environment_irradiance(N);
    return (diffuse + specular) * s.occlusion;
}

#ifdef CLEARCOAT
// KHR_materials_clearcoat's layer under the environment, before its Fresnel weight and occlusion: the pre-filtered
// radiance along its reflection at its roughness, times the lobe's directional albedo without Fresnel (dfg.y). The
// Sample Viewer takes that albedo as 1 (the same for a smooth coat).
vec3 environment_clearcoat(Surface s, vec3 V) {
    vec3 N = s.clearcoat_normal;
    float ndv = clamp(dot(N, V), 1e-4, 1.0);
    float dfg = textureLod(u_env_dfg, vec2(ndv, s.clearcoat_roughness), 0.0).y;
    return dfg * environment_radiance(environment_reflection(N, V, s.clearcoat_roughness), s.clearcoat_roughness);
}
#endif

// Blinn-Phong under the environment: the irradiance where the flat ambient term was, and Ks (with its map) times the
// pre-filtered reflection at the roughness of Ns. The model has no Fresnel term, so neither does this.
vec3 environment_blinn_phong(Surface s, vec3 V) {
    float roughness = blinn_phong_roughness(s.shininess);
    return s.albedo * environment_irradiance(s.normal) +
           s.specular * environment_radiance(environment_reflection(s.normal, V, roughness), roughness);
}

