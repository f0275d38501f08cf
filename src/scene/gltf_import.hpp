#pragma once
// glTF files into the Scene: each mesh instance of the node hierarchy becomes a SceneObject (world transform), each
// glTF material a SceneMaterial whose maps are the file's decoded images registered in the ImageLibrary as
// "<file>#image<N>", the first camera the scene camera, KHR_lights_punctual lights scene lights. CPU only.
#include <filesystem>
#include <glm/glm.hpp>

#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

struct GltfImportOptions {
    glm::mat4 placement{1.0f};  // applied on top of every node's world matrix (scene files place models with it)
    bool camera = true;         // take the file's first camera as the scene camera
    bool lights = true;         // add the file's lights
    RenderMode render_mode = RenderMode::Forward;
};

// Adds the model at `path` (read once through `assets`) to `scene`; returns how many objects were added.
// Throws lucerna::Error for unusable files; warnings go to scene.diagnostics.
std::size_t import_gltf(const std::filesystem::path& path, AssetCache& assets, Scene& scene,
                        const GltfImportOptions& options = {});

// A scene of one glTF file: its objects, camera and lights (the default light rig when it has none).
Scene load_gltf_scene(const std::filesystem::path& path, AssetCache& assets);

// The ImageLibrary name of image `index` of the glTF file `key` (its absolute path).
std::string gltf_image_name(const std::string& key, int index);

// The scene material for a glTF material: maps resolved to the images registered for `key` (a placeholder and a
// warning for an image index the file does not have), vertex tangents (supplied or MikkTSpace).
SceneMaterial make_gltf_material(const Material& material, const std::string& key, ImageLibrary& images,
                                 Diagnostics& diagnostics);

}  // namespace lucerna
