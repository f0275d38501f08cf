#include "scene/asset_cache.hpp"

#include "assets/obj_loader.hpp"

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

const Material& set_material(const MeshData& mesh, std::size_t set) {
    static const Material fallback{};
    const std::uint32_t id = mesh.sets[set].material;
    return id < mesh.materials.size() ? mesh.materials[id] : fallback;
}

Mesh AssetCache::make_mesh(std::shared_ptr<const MeshData> mesh, Scene& scene) {
    Mesh out;
    for (std::size_t set = 0; set < mesh->sets.size(); ++set)
        out.materials.push_back(
            scene.add_material(make_scene_material(set_material(*mesh, set), images, scene.diagnostics)));
    out.data = std::move(mesh);
    return out;
}

}  // namespace lucerna
