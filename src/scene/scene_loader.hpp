#pragma once
// Scenes from files: an .obj (one object, a default light rig) or a scene .json (objects with transforms, per-set
// material overrides, lights, camera, ambient). The format is documented in docs/scene-format.md.
#include <filesystem>

#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// Throws lucerna::Error naming the file (and JSON path) for anything it cannot use.
Scene load_scene(const std::filesystem::path& path, AssetCache& assets);

// A scene .json given as text (the fuzzer): `path` names it in messages and is where relative paths start from.
Scene load_scene_json(const std::string& json_text, const std::filesystem::path& path, AssetCache& assets);

// A key light, a fill light and ambient sized to `bounds`, for OBJ files that bring no lights.
void add_default_lights(Scene& scene);

}  // namespace lucerna
