#pragma once
// GPU resources shared by the scenes of one context: textures (by path) and models (by OBJ path), so reloading a
// scene or placing one OBJ several times reads and uploads each file once.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "assets/mesh_data.hpp"
#include "assets/obj_loader.hpp"
#include "render/geometry.hpp"
#include "render/texture_cache.hpp"
#include "scene/components.hpp"

namespace lucerna {

struct Model {
    std::shared_ptr<const Geometry> geometry;
    std::vector<Material> materials;  // by material index (MaterialSet::material points here)
    std::string source;
    Diagnostics diagnostics;  // the loader's warnings for this file
};

class AssetCache {
public:
    // Loads (once) and uploads an OBJ. Throws lucerna::Error for unusable files.
    std::shared_ptr<const Model> model(const std::filesystem::path& path);
    // Uploads a mesh built in code under a name ("builtin:cube").
    std::shared_ptr<const Model> model(const std::string& name, const MeshData& mesh);
    // A Mesh component for `model`: one GpuMaterial per material set, textures from the cache.
    Mesh make_mesh(const Model& model, Diagnostics& diagnostics);

    TextureCache textures;
    ObjLoadOptions obj_options;  // how model() loads OBJ files (--strict, --mtl-colors)

private:
    std::map<std::string, std::shared_ptr<const Model>> models_;
};

}  // namespace lucerna
