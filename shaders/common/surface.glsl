// What lighting needs to know about a surface point; filled from a material (common/material.glsl) in the forward
// and G-buffer passes, or read back from the G-buffer (common/gbuffer.glsl) in the deferred passes.
#include "common/bindings.h"

struct Surface {
    vec3 position;  // world space
    vec3 normal;    // world space, unit, perturbed by the normal map
    vec3 albedo;    // linear
    vec3 specular;  // linear, Ks times the specular map
    vec3 emission;
    float shininess;
    float opacity;
    // glTF metallic-roughness (model == MODEL_METALLIC_ROUGHNESS): albedo is the base colour, specular the dielectric
    // F0 (0.04, or KHR_materials_ior x specular colour), specular_weight KHR_materials_specular's factor (1).
    float specular_weight;
    float metallic;
    float roughness;  // perceptual
    float occlusion;  // 1 = unoccluded; multiplies the ambient term
    uint model;       // MODEL_*
#ifdef CLEARCOAT
    // KHR_materials_clearcoat (forward programs of frames with a clearcoat material): the layer's weight (0 = none),
    // perceptual roughness and normal (the geometric normal unless the layer has its own normal map).
    float clearcoat;
    float clearcoat_roughness;
    vec3 clearcoat_normal;
#endif
};

// The model a surface is shaded with. When every material of the frame uses one model, the renderer builds the
// programs with ONLY_BLINN_PHONG or ONLY_METALLIC_ROUGHNESS and the model is a constant, so no light loop carries
// the other BRDF: llvmpipe runs both sides of a branch on a per-pixel value, which made Blinn-Phong frames 1.2x
// slower when the glTF BRDF arrived. Mixed scenes choose per surface.
uint surface_model(bool metallic_roughness) {
#if defined(ONLY_BLINN_PHONG)
    return MODEL_BLINN_PHONG;
#elif defined(ONLY_METALLIC_ROUGHNESS)
    return MODEL_METALLIC_ROUGHNESS;
#else
    return metallic_roughness ? MODEL_METALLIC_ROUGHNESS : MODEL_BLINN_PHONG;
#endif
}
