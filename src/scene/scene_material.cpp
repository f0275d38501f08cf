#include "scene/scene_material.hpp"

namespace lucerna {

void add_map_paths(const Material& material, std::vector<std::string>& paths) {
    for (const auto* map : {&material.diffuse_map, &material.specular_map, &material.alpha_map,
                            &material.metallic_roughness_map, &material.occlusion_map, &material.emissive_map,
                            &material.normal_map, &material.specular_color_map, &material.specular_weight_map,
                            &material.clearcoat_map, &material.clearcoat_roughness_map, &material.clearcoat_normal_map})
        if (*map) paths.push_back((*map)->path);
}

SceneMaterial make_scene_material(const Material& material, ImageLibrary& images, Diagnostics& diagnostics) {
    SceneMaterial m;
    m.desc = material;
    if (material.diffuse_map) m.maps.diffuse = images.get(material.diffuse_map->path, diagnostics);
    if (material.specular_map) m.maps.specular = images.get(material.specular_map->path, diagnostics);
    if (material.alpha_map) m.maps.alpha = images.get(material.alpha_map->path, diagnostics);
    // Metallic-roughness slots of materials built in code or scene files (glTF files resolve theirs by image index,
    // scene/gltf_import.cpp). OBJ materials never fill them.
    if (material.metallic_roughness_map)
        m.maps.metallic_roughness = images.get(material.metallic_roughness_map->path, diagnostics);
    if (material.occlusion_map) m.maps.occlusion = images.get(material.occlusion_map->path, diagnostics);
    if (material.emissive_map) m.maps.emissive = images.get(material.emissive_map->path, diagnostics);
    if (material.specular_color_map) m.maps.specular_color = images.get(material.specular_color_map->path, diagnostics);
    if (material.specular_weight_map)
        m.maps.specular_weight = images.get(material.specular_weight_map->path, diagnostics);
    if (material.clearcoat_map) m.maps.clearcoat = images.get(material.clearcoat_map->path, diagnostics);
    if (material.clearcoat_roughness_map)
        m.maps.clearcoat_roughness = images.get(material.clearcoat_roughness_map->path, diagnostics);
    if (material.clearcoat_normal_map)
        m.maps.clearcoat_normal = images.get(material.clearcoat_normal_map->path, diagnostics);
    if (material.normal_map && material.shading == ShadingModel::MetallicRoughness) {
        m.maps.normal = images.get(material.normal_map->path, diagnostics);  // glTF normal textures are normal maps
        m.desc.bump_kind = BumpKind::NormalMap;
    } else if (material.normal_map) {
        auto image = images.get(material.normal_map->path, diagnostics);
        m.desc.bump_kind = image->loaded ? image->bump_kind : BumpKind::Unknown;
        if (image->loaded && image->bump_kind == BumpKind::HeightMap) {
            diagnostics.warn(material.file, material.normal_map->line,
                             "material '" + material.name + "': '" + material.normal_map->name +
                                 "' looks like a height map, not a tangent-space normal map; not used for shading");
        } else {
            m.maps.normal = std::move(image);
        }
    }
    return m;
}

}  // namespace lucerna
