#pragma once
// A material as read from an MTL file or a glTF file (or built in code / overridden by a scene file). Colours are
// linear. OBJ materials use the Blinn-Phong fields; glTF materials use the metallic-roughness fields and also fill
// diffuse/opacity from the base colour so a Blinn-Phong path shows something sensible. Every default leaves an OBJ
// material exactly as it was before glTF support.
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace lucerna {

// How a texture is sampled (glTF samplers; OBJ maps keep the defaults, -clamp aside). glTF leaves filters undefined
// when a sampler omits them; we then use trilinear filtering, as for OBJ textures.
enum class WrapMode { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear };
enum class MipmapFilter { None, Nearest, Linear };  // None: no mipmaps (glTF NEAREST/LINEAR min filters)
struct SamplerDesc {
    WrapMode wrap_s = WrapMode::Repeat;
    WrapMode wrap_t = WrapMode::Repeat;
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureFilter min_filter = TextureFilter::Linear;
    MipmapFilter mipmap_filter = MipmapFilter::Linear;
    bool mipmaps() const { return mipmap_filter != MipmapFilter::None; }
    bool operator==(const SamplerDesc&) const = default;
};

// One texture statement (map_Kd, map_Bump, ...) with its options, or one glTF textureInfo.
struct TextureMap {
    std::string name;        // as written in the MTL (after option parsing; spaces kept, backslashes turned into '/')
    std::string path;        // resolved against the MTL's folder
    glm::vec2 scale{1.0f};   // -s u v (tiling)
    glm::vec2 offset{0.0f};  // -o u v
    float bump_multiplier = 1.0f;  // -bm (normal factor for bump/normal maps)
    bool clamp = false;            // -clamp on
    std::string imfchan;           // -imfchan r|g|b|m|l|z (kept for reporting)
    int line = 0;                  // MTL line of the statement (0 = set in code)

    // glTF only (OBJ maps keep these defaults). For glTF maps `scale`/`offset` hold KHR_texture_transform's values in
    // glTF's own UV convention (origin top-left); `name` is the image's uri or name and `path` the resolved file
    // ("" when the image is embedded).
    int image = -1;         // index into GltfModel::images (the decoded picture); -1 = load `path` (OBJ)
    int texcoord = 0;       // TEXCOORD_n set (KHR_texture_transform's texCoord already applied)
    float rotation = 0.0f;  // KHR_texture_transform rotation, radians
    bool gltf_uv = false;   // scale/offset/rotation are in glTF UV space (vertex v was flipped to v-up at load)
    SamplerDesc sampler;

    // The 3x3 UV transform to apply to our vertex UVs (v up) before sampling our bottom-up images:
    // uv' = offset + scale * uv for OBJ (-s/-o); for glTF, KHR_texture_transform (T * R * S) conjugated by the v flip.
    glm::mat3 uv_matrix() const;
};

// What a bump slot really holds, decided from its pixels (normal maps are mostly blue, height maps grey).
enum class BumpKind { Unknown, NormalMap, HeightMap };

enum class ShadingModel { BlinnPhong, MetallicRoughness };
enum class AlphaMode { Opaque, Mask, Blend };  // glTF alphaMode; OBJ materials are Opaque (opacity decides blending)

struct Material {
    std::string name = "default";
    glm::vec3 ambient{0.0f};   // Ka (reported; scene ambient light multiplies the albedo instead, see docs)
    glm::vec3 diffuse{0.8f};   // Kd
    glm::vec3 specular{0.0f};  // Ks
    glm::vec3 emission{0.0f};  // Ke
    float shininess = 32.0f;   // Ns
    float ior = 1.0f;          // Ni; glTF: KHR_materials_ior (1.5 by default)
    float opacity = 1.0f;      // d (or 1 - Tr)
    int illum = 2;

    std::optional<TextureMap> diffuse_map;   // map_Kd (sRGB); glTF baseColorTexture (sRGB)
    std::optional<TextureMap> normal_map;    // map_Bump / map_bump / bump / norm (linear); glTF normalTexture
    std::optional<TextureMap> specular_map;  // map_Ks (linear)
    std::optional<TextureMap> alpha_map;     // map_d (linear)
    std::optional<TextureMap> ambient_map;   // map_Ka (reported only: Nanosuit keeps a reflection map here)

    // Shading controls. uv_scale/uv_offset start from the diffuse map's -s/-o (else the normal map's);
    // normal_factor from the bump map's -bm. Scene files may override all of them.
    glm::vec2 uv_scale{1.0f};
    glm::vec2 uv_offset{0.0f};
    float normal_factor = 1.0f;
    bool flip_green = false;                 // DirectX-style (-Y) normal maps
    BumpKind bump_kind = BumpKind::Unknown;  // set when the normal map's image is inspected

    // glTF metallic-roughness (ShadingModel::MetallicRoughness). Defaults are glTF's.
    ShadingModel shading = ShadingModel::BlinnPhong;
    glm::vec4 base_color{1.0f};  // baseColorFactor, linear RGBA
    float metallic = 1.0f;       // metallicFactor
    float roughness = 1.0f;      // roughnessFactor (perceptual roughness)
    // `emission` above holds emissiveFactor; KHR_materials_emissive_strength multiplies it (1 for OBJ).
    float emissive_strength = 1.0f;
    float occlusion_strength = 1.0f;  // occlusionTexture.strength
    // normalTexture.scale goes to normal_factor.
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;  // MASK: alpha < cutoff is discarded
    bool double_sided = false;  // glTF doubleSided (OBJ materials: the renderer's culling choice, unchanged)
    // Shown as its base colour, no lighting (glTF points and lines without normals, as the spec says).
    bool unlit = false;
    std::optional<TextureMap> metallic_roughness_map;  // B = metallic, G = roughness (linear)
    std::optional<TextureMap> occlusion_map;           // R = occlusion (linear)
    std::optional<TextureMap> emissive_map;            // sRGB
    // KHR_materials_ior and KHR_materials_specular (glTF metallic-roughness): the dielectric F0,
    // min(((ior - 1) / (ior + 1))^2 x specularColorFactor, 1) (0.04 without them); specularFactor weighs the
    // dielectric specular lobe and its f90. The Sample Viewer's formulation (docs/gltf.md).
    glm::vec3 dielectric_f0{0.04f};
    float specular_weight = 1.0f;                   // specularFactor
    glm::vec3 specular_color{1.0f};                 // specularColorFactor (as written; folded into `specular`)
    std::optional<TextureMap> specular_weight_map;  // specularTexture: A scales specularFactor (linear)
    std::optional<TextureMap> specular_color_map;   // specularColorTexture: RGB scales the F0 (sRGB)
    // Anything but the defaults of both extensions: such materials are drawn forward in the deferred modes (the
    // G-buffer keeps no F0 or weight for metallic-roughness surfaces).
    bool has_specular_extension() const {
        return dielectric_f0 != glm::vec3(0.04f) || specular_weight != 1.0f || specular_weight_map ||
               specular_color_map;
    }

    // KHR_materials_clearcoat (glTF metallic-roughness): a dielectric coat (IOR 1.5) with its own roughness and
    // normal over the material. clearcoat 0 = no coat. Coated materials are drawn forward in the deferred modes.
    float clearcoat = 0.0f;                             // clearcoatFactor
    float clearcoat_roughness = 0.0f;                   // clearcoatRoughnessFactor (perceptual)
    float clearcoat_normal_scale = 1.0f;                // clearcoatNormalTexture.scale
    std::optional<TextureMap> clearcoat_map;            // clearcoatTexture: R scales the factor (linear)
    std::optional<TextureMap> clearcoat_roughness_map;  // clearcoatRoughnessTexture: G scales the roughness (linear)
    std::optional<TextureMap> clearcoat_normal_map;     // clearcoatNormalTexture (linear, tangent space)
    bool has_clearcoat() const { return clearcoat > 0.0f; }
    // Lobes the G-buffer cannot carry (KHR_materials_specular/ior, clearcoat): drawn forward in the deferred modes.
    // A tangent frame is needed (glTF: supplied or MikkTSpace tangents).
    bool has_normal_maps() const { return normal_map || clearcoat_normal_map; }
    bool has_forward_lobes() const { return has_specular_extension() || has_clearcoat(); }

    std::string file;  // MTL file and line of `newmtl` (empty/0 for built-in materials)
    int line = 0;

    bool transparent() const { return opacity < 1.0f || alpha_mode == AlphaMode::Blend; }
};

}  // namespace lucerna
