#pragma once
// What the scenes of one session share: images (by path) and meshes (by OBJ path or built-in name), so reloading a
// scene or placing one OBJ several times reads each file once. CPU data only.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "assets/gltf_model.hpp"
#include "assets/image_library.hpp"
#include "assets/mesh_data.hpp"
#include "assets/obj_loader.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// A glTF file as the cache keeps it: the model (its meshes' MeshData moved into `meshes`, so instances share one
// geometry) with its images registered in the cache's ImageLibrary under gltf_image_name(key, i).
struct GltfAsset {
    std::string key;  // absolute path
    GltfModel model;
    std::vector<std::shared_ptr<const MeshData>> meshes;  // one per model.meshes
};

class AssetCache {
public:
    // Loads an OBJ (once per file and MTL colour space) with obj_options. Throws lucerna::Error for unusable files;
    // warnings stay in MeshData::diagnostics.
    std::shared_ptr<const MeshData> model(const std::filesystem::path& path);
    // Same with other options (a scene file's per-object "mtl_colors").
    std::shared_ptr<const MeshData> model(const std::filesystem::path& path, const ObjLoadOptions& options);
    // Registers a mesh built in code under a name ("builtin:cube"), replacing an earlier one of that name.
    std::shared_ptr<const MeshData> model(const std::string& name, MeshData mesh);
    // The mesh registered or loaded under `name`, or null.
    std::shared_ptr<const MeshData> find(const std::string& name) const;
    // A Mesh component for `mesh`: one new scene material per material set, its maps resolved through `images`.
    Mesh make_mesh(std::shared_ptr<const MeshData> mesh, Scene& scene);

    // Loads a glTF file (once). Throws lucerna::Error for unusable files; warnings stay in model.diagnostics.
    std::shared_ptr<const GltfAsset> gltf(const std::filesystem::path& path);

    ImageLibrary images;
    ObjLoadOptions obj_options;  // how model() loads OBJ files (--strict, --mtl-colors, tangent method)

private:
    std::map<std::string, std::shared_ptr<const MeshData>> models_;
    std::map<std::string, std::shared_ptr<const GltfAsset>> gltfs_;
};

// The material that set `set` of `mesh` starts from (the default material when the index is out of range).
const Material& set_material(const MeshData& mesh, std::size_t set);

}  // namespace lucerna
