#pragma once
// A material as the scene uses it: the description (from MTL, code or a scene file), the images its maps resolved
// to, the tangent method, and the per-material switches the viewer's material panel edits.
#include <memory>
#include <string>
#include <vector>

#include "assets/image_library.hpp"
#include "assets/material.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

enum class TangentMode { Derivative, Vertex };

struct MaterialMaps {
    std::shared_ptr<const ImageAsset> diffuse;
    std::shared_ptr<const ImageAsset> normal;  // null when absent or when the bump slot holds a height map
    std::shared_ptr<const ImageAsset> specular;
    std::shared_ptr<const ImageAsset> alpha;
    // glTF metallic-roughness materials.
    std::shared_ptr<const ImageAsset> metallic_roughness;   // B metal, G roughness (linear)
    std::shared_ptr<const ImageAsset> occlusion;            // R (linear)
    std::shared_ptr<const ImageAsset> emissive;             // sRGB
    std::shared_ptr<const ImageAsset> specular_color;       // KHR_materials_specular specularColorTexture (sRGB)
    std::shared_ptr<const ImageAsset> specular_weight;      // its specularTexture (A, linear)
    std::shared_ptr<const ImageAsset> clearcoat;            // KHR_materials_clearcoat clearcoatTexture (R, linear)
    std::shared_ptr<const ImageAsset> clearcoat_roughness;  // clearcoatRoughnessTexture (G, linear)
    std::shared_ptr<const ImageAsset> clearcoat_normal;     // clearcoatNormalTexture (linear)
};

struct SceneMaterial {
    Material desc;
    MaterialMaps maps;
    TangentMode tangents = TangentMode::Derivative;  // per material; a render option may override it
    bool use_diffuse_map = true;
    bool use_normal_map = true;
    bool use_specular_map = true;

    bool transparent() const {
        return desc.opacity < 1.0f || maps.alpha != nullptr || desc.alpha_mode == AlphaMode::Blend;
    }
    // The G-buffer has no room for emission: emissive materials are drawn forward.
    bool emissive() const { return glm::any(glm::greaterThan(desc.emission, glm::vec3(0.0f))); }
    // Nor for a surface without lighting: unlit materials are drawn forward too, and so are glTF materials with
    // KHR_materials_ior / KHR_materials_specular (no room for their F0 and weight) or KHR_materials_clearcoat.
    bool forward_only() const {
        return emissive() || desc.unlit ||
               (desc.shading == ShadingModel::MetallicRoughness && desc.has_forward_lobes());
    }
};

// Resolves the material's maps through `images`. A bump map that turns out to be a height map is reported (file and
// line of its statement) and not used as a normal map; `desc.bump_kind` records what it was.
SceneMaterial make_scene_material(const Material& material, ImageLibrary& images, Diagnostics& diagnostics);

// The image paths make_scene_material() will ask `images` for, in the order it asks: what to prefetch() first.
void add_map_paths(const Material& material, std::vector<std::string>& paths);

}  // namespace lucerna
