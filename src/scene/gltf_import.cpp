#include "scene/gltf_import.hpp"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <map>

#include "assets/image_io.hpp"
#include "core/error.hpp"
#include "scene/scene_environment.hpp"
#include "scene/scene_loader.hpp"

namespace lucerna {

namespace {

Camera to_camera(const GltfCamera& c, const glm::mat4& world, const Bounds& bounds) {
    Camera camera;
    camera.eye = glm::vec3(world * glm::vec4(0, 0, 0, 1));
    const glm::vec3 forward = glm::normalize(glm::vec3(world * glm::vec4(0, 0, -1, 0)));
    camera.up = glm::normalize(glm::vec3(world * glm::vec4(0, 1, 0, 0)));
    // A target at the depth of the bounds' centre, so orbiting starts around the model.
    const float depth = std::max(glm::dot(bounds.center() - camera.eye, forward), 1e-3f);
    camera.target = camera.eye + forward * depth;
    if (c.type == GltfCamera::Type::Perspective) camera.fov_y_degrees = glm::degrees(c.yfov);
    // Orthographic: ymag is the half height; the width follows the image (xmag / ymag is the file's intended aspect,
    // as a perspective camera's aspectRatio: the picture's size decides instead, as in the Sample Viewer).
    camera.orthographic = c.type == GltfCamera::Type::Orthographic;
    if (camera.orthographic) camera.ortho_half_height = c.ymag;
    camera.near_plane = std::max(c.znear, 1e-4f);
    const float reach = glm::length(camera.eye - bounds.center()) + bounds.radius();
    camera.far_plane = c.zfar > camera.near_plane ? c.zfar : std::max(reach * 2.0f, camera.near_plane * 10.0f);
    return camera;
}

Light to_light(const GltfLight& l, const glm::mat4& world) {
    Light light;
    light.color = l.color;
    light.intensity = l.intensity;
    if (l.type == GltfLight::Type::Directional) {
        light.type = Light::Type::Directional;
        light.direction = glm::normalize(glm::vec3(world * glm::vec4(0, 0, 1, 0)));  // glTF lights shine along -Z
    } else {
        light.type = l.type == GltfLight::Type::Spot ? Light::Type::Spot : Light::Type::Point;
        light.falloff = Light::Falloff::InverseSquare;  // the extension's candela and 1/d^2
        light.position = glm::vec3(world * glm::vec4(0, 0, 0, 1));
        light.radius = l.radius > 0.0f ? l.radius : 10.0f;
        const glm::vec3 axis = glm::vec3(world * glm::vec4(0, 0, -1, 0));  // spots shine along the node's -Z too
        if (glm::length(axis) > 0.0f) light.spot_axis = glm::normalize(axis);
        light.inner_cone = l.inner_cone;
        light.outer_cone = l.outer_cone;
    }
    return light;
}

}  // namespace

std::string gltf_image_name(const std::string& key, int index) {
    return key + "#image" + std::to_string(index);
}

SceneMaterial make_gltf_material(const Material& material, const std::string& key, ImageLibrary& images,
                                 Diagnostics& diagnostics) {
    SceneMaterial m;
    m.desc = material;
    m.tangents = TangentMode::Vertex;  // glTF meshes carry tangents (supplied or MikkTSpace) where normal-mapped
    auto resolve = [&](const std::optional<TextureMap>& map, const char* slot) -> std::shared_ptr<const ImageAsset> {
        if (!map) return nullptr;
        const std::string name = gltf_image_name(key, map->image);
        if (map->image < 0 || !images.contains(name)) {
            diagnostics.warn(key, 0,
                             "material '" + material.name + "': " + slot + " names image " +
                                 std::to_string(map->image) + ", which the file does not have; using the placeholder");
            const std::string missing = key + "#missing";
            if (!images.contains(missing)) images.add(missing, placeholder_image());
            return images.get(missing, diagnostics);
        }
        return images.get(name, diagnostics);
    };
    m.maps.diffuse = resolve(material.diffuse_map, "baseColorTexture");
    m.maps.normal = resolve(material.normal_map, "normalTexture");
    m.maps.metallic_roughness = resolve(material.metallic_roughness_map, "metallicRoughnessTexture");
    m.maps.occlusion = resolve(material.occlusion_map, "occlusionTexture");
    m.maps.emissive = resolve(material.emissive_map, "emissiveTexture");
    m.maps.specular_color = resolve(material.specular_color_map, "specularColorTexture");
    m.maps.specular_weight = resolve(material.specular_weight_map, "specularTexture");
    m.maps.clearcoat = resolve(material.clearcoat_map, "clearcoatTexture");
    m.maps.clearcoat_roughness = resolve(material.clearcoat_roughness_map, "clearcoatRoughnessTexture");
    m.maps.clearcoat_normal = resolve(material.clearcoat_normal_map, "clearcoatNormalTexture");
    if (m.maps.normal) m.desc.bump_kind = BumpKind::NormalMap;
    return m;
}

std::size_t import_gltf(const std::filesystem::path& path, AssetCache& assets, Scene& scene,
                        const GltfImportOptions& options) {
    std::shared_ptr<const GltfAsset> asset = assets.gltf(path);
    const GltfModel& model = asset->model;
    scene.diagnostics.append(model.diagnostics);
    const GltfFlattened flat = flatten_nodes(model, scene.diagnostics);

    // One scene material per glTF material, shared by every instance of the file in this import.
    // Keyed by (index, unlit): points and lines without normals use an unlit copy of their material.
    std::map<std::pair<int, bool>, MaterialHandle> handles;
    auto handle = [&](int index, bool unlit) {
        if (auto it = handles.find({index, unlit}); it != handles.end()) return it->second;
        Material material = index >= 0 && std::size_t(index) < model.materials.size()
                                ? model.materials[std::size_t(index)]
                                : Material{};
        material.unlit = material.unlit || unlit;
        const MaterialHandle h =
            scene.add_material(make_gltf_material(material, asset->key, assets.images, scene.diagnostics));
        handles.emplace(std::pair{index, unlit}, h);
        return h;
    };

    const std::string stem = path.stem().string();
    std::size_t added = 0;
    // Files that move keep their hierarchy, so Scene::animate can pose them.
    bool moves = !model.animations.empty() || !model.skins.empty();
    for (const auto& data : asset->meshes) moves |= data->deformation.any();
    AnimationRig rig;
    rig.model = std::shared_ptr<const GltfModel>(asset, &asset->model);
    rig.placement = options.placement;
    if (moves) rig.parents = rig_parents(model);
    for (const GltfInstance& instance : flat.meshes) {
        const GltfMesh& mesh = model.meshes[std::size_t(instance.index)];
        const auto& data = asset->meshes[std::size_t(instance.index)];
        SceneObject object;
        const std::string& node = model.nodes[std::size_t(instance.node)].name;
        object.name = !node.empty() ? node : !mesh.name.empty() ? mesh.name : stem;
        object.transform = Transform::from_matrix(options.placement * instance.world);
        object.mesh.data = data;
        object.mesh.render_mode = options.render_mode;
        for (const MaterialSet& set : data->sets) {
            const int gltf_material =
                set.material < mesh.material_indices.size() ? mesh.material_indices[set.material] : -1;
            const bool unlit = set.material < data->materials.size() && data->materials[set.material].unlit;
            object.mesh.materials.push_back(handle(gltf_material, unlit));
        }
        const GltfNode& gltf_node = model.nodes[std::size_t(instance.node)];
        if (gltf_node.skin >= 0 && data->deformation.skinned() &&
            data->deformation.joint_count > model.skins[std::size_t(gltf_node.skin)].joints.size())
            scene.diagnostics.warn(model.source, 0,
                                   "/nodes/" + std::to_string(instance.node) + ": mesh '" + mesh.name +
                                       "' names joint " + std::to_string(data->deformation.joint_count - 1) +
                                       " of a skin with " +
                                       std::to_string(model.skins[std::size_t(gltf_node.skin)].joints.size()) +
                                       "; those vertices stay at their bind pose");
        if (data->deformation.skinned() && gltf_node.skin < 0)
            scene.diagnostics.warn(model.source, 0,
                                   "/nodes/" + std::to_string(instance.node) + ": mesh '" + mesh.name +
                                       "' has JOINTS_0 but the node has no skin; drawn unskinned");
        if (moves) rig.instances.push_back({scene.objects.size(), instance.node});
        scene.objects.push_back(std::move(object));
        ++added;
    }
    if (!rig.instances.empty()) {
        pose_rig(rig, 0.0f, 0, scene.objects);  // the first clip's first frame (the rest pose when there is none)
        scene.rigs.push_back(std::move(rig));
    }
    if (options.camera && !flat.cameras.empty()) {
        const GltfInstance& c = flat.cameras.front();
        const GltfCamera& camera = model.cameras[std::size_t(c.index)];
        scene.camera = to_camera(camera, options.placement * c.world, scene.bounds());
        scene.has_camera = true;
    }
    if (options.lights)
        for (const GltfInstance& l : flat.lights)
            scene.lights.push_back(to_light(model.lights[std::size_t(l.index)], options.placement * l.world));
    return added;
}

Scene load_gltf_scene(const std::filesystem::path& path, AssetCache& assets) {
    Scene scene;
    scene.name = path.filename().string();
    import_gltf(path, assets, scene);
    scene.tonemap = "khronos-neutral";  // glTF materials are authored for a tone-mapped display
    // Lit by the studio as in the Khronos Sample Viewer (a file without lights of its own: by it alone).
    set_environment(scene, make_environment("studio", scene.diagnostics));
    if (scene.objects.empty()) throw Error(path.string(), 0, "the glTF scene has no meshes to draw");
    if (scene.lights.empty()) {
        // The glTF BRDF's diffuse term is base / pi: scaling the rig by pi lights a white glTF surface as brightly
        // as the same rig lights a white Blinn-Phong one.
        add_default_lights(scene);
        for (Light& light : scene.lights) light.intensity *= 3.14159265f;
    }
    return scene;
}

}  // namespace lucerna
