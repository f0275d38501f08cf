#include "scene/asset_cache.hpp"

#include "assets/gltf_loader.hpp"
#include "assets/image_io.hpp"
#include "assets/obj_loader.hpp"
#include "scene/gltf_import.hpp"

namespace lucerna {

std::shared_ptr<const MeshData> AssetCache::model(const std::string& name, MeshData mesh) {
    if (mesh.source.empty()) mesh.source = name;
    if (mesh.sets.empty()) mesh.close_set(0);  // a mesh without sets is drawn whole with its first material
    auto shared = std::make_shared<const MeshData>(std::move(mesh));
    models_[name] = shared;
    return shared;
}

std::shared_ptr<const MeshData> AssetCache::model(const std::filesystem::path& path) {
    return model(path, obj_options);
}

std::shared_ptr<const MeshData> AssetCache::model(const std::filesystem::path& path, const ObjLoadOptions& options) {
    // The colour space changes the materials, so it is part of the key; the other options only change messages.
    std::string key = std::filesystem::absolute(path).lexically_normal().string();
    if (options.mtl_colors == MtlColors::Srgb) key += " (sRGB MTL colours)";
    if (options.tangent_method == VertexTangents::MikkTSpace) key += " (MikkTSpace)";
    if (auto it = models_.find(key); it != models_.end()) return it->second;
    MeshData mesh = load_obj(path, options);
    return model(key, std::move(mesh));
}

std::shared_ptr<const MeshData> AssetCache::find(const std::string& name) const {
    auto it = models_.find(name);
    return it == models_.end() ? nullptr : it->second;
}

std::shared_ptr<const GltfAsset> AssetCache::gltf(const std::filesystem::path& path) {
    const std::string key = std::filesystem::absolute(path).lexically_normal().string();
    if (auto it = gltfs_.find(key); it != gltfs_.end()) return it->second;
    auto asset = std::make_shared<GltfAsset>();
    asset->key = key;
    asset->model = load_gltf(path);
    for (GltfMesh& mesh : asset->model.meshes) {
        MeshData data = std::move(mesh.data);
        mesh.data = MeshData{};
        if (data.source.empty()) data.source = key + "#" + mesh.name;
        if (data.sets.empty()) data.close_set(0);
        asset->meshes.push_back(std::make_shared<const MeshData>(std::move(data)));
    }
    // Images that failed to decode were reported by the loader; the placeholder stands in for them.
    for (std::size_t i = 0; i < asset->model.images.size(); ++i) {
        GltfImage& image = asset->model.images[i];
        images.add(gltf_image_name(key, int(i)), image.image ? std::move(*image.image) : placeholder_image());
        image.image.reset();
    }
    return gltfs_.emplace(key, std::move(asset)).first->second;
}

const Material& set_material(const MeshData& mesh, std::size_t set) {
    static const Material fallback{};
    const std::uint32_t id = mesh.sets[set].material;
    return id < mesh.materials.size() ? mesh.materials[id] : fallback;
}

Mesh AssetCache::make_mesh(std::shared_ptr<const MeshData> mesh, Scene& scene) {
    Mesh out;
    std::vector<std::string> paths;  // decoded on a few threads first; make_scene_material then finds them ready
    for (std::size_t set = 0; set < mesh->sets.size(); ++set) add_map_paths(set_material(*mesh, set), paths);
    images.prefetch(paths);
    for (std::size_t set = 0; set < mesh->sets.size(); ++set)
        out.materials.push_back(
            scene.add_material(make_scene_material(set_material(*mesh, set), images, scene.diagnostics)));
    out.data = std::move(mesh);
    return out;
}

}  // namespace lucerna
