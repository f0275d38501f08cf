// What lighting needs to know about a surface point; filled from a material (common/material.glsl) in the forward
// and G-buffer passes, or read back from the G-buffer (common/gbuffer.glsl) in the deferred passes.
struct Surface {
    vec3 position;  // world space
    vec3 normal;    // world space, unit, perturbed by the normal map
    vec3 albedo;    // linear
    vec3 specular;  // linear, Ks times the specular map
    vec3 emission;
    float shininess;
    float opacity;
    // glTF metallic-roughness (model == MODEL_METALLIC_ROUGHNESS): albedo is the base colour, specular unused.
    float metallic;
    float roughness;  // perceptual
    float occlusion;  // 1 = unoccluded; multiplies the ambient term
    uint model;       // MODEL_*
};
