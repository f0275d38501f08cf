#include "scene/asset_cache.hpp"

#include "assets/obj_loader.hpp"

namespace lucerna {

std::shared_ptr<const Model> AssetCache::model(const std::string& name, const MeshData& mesh) {
    auto m = std::make_shared<Model>();
    m->geometry = std::make_shared<Geometry>(mesh, name);
    m->materials = mesh.materials;
    m->source = name;
    m->diagnostics = mesh.diagnostics;
    models_[name] = m;
    return m;
}

std::shared_ptr<const Model> AssetCache::model(const std::filesystem::path& path) {
    const std::string key = std::filesystem::absolute(path).lexically_normal().string();
    if (auto it = models_.find(key); it != models_.end()) return it->second;
    MeshData mesh = load_obj(path, obj_options);
    return model(key, mesh);
}

Mesh AssetCache::make_mesh(const Model& model, Diagnostics& diagnostics) {
    Mesh mesh;
    mesh.geometry = model.geometry;
    static const Material fallback{};
    for (std::size_t set = 0; set < model.geometry->set_count(); ++set) {
        const std::uint32_t id = model.geometry->set(set).material;
        const Material& material = id < model.materials.size() ? model.materials[id] : fallback;
        mesh.materials.push_back(make_gpu_material(material, textures, diagnostics));
    }
    return mesh;
}

}  // namespace lucerna
