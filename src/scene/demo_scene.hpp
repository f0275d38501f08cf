#pragma once
// The built-in demo scene, generated entirely in code: a multi-material sphere (one geometry, three material sets),
// a cube with a tiled checker, a tiled brick wall with a normal map and a specular map, a floor, and coloured point
// lights.
#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// Registers the procedural textures ("builtin:bricks_diffuse", "builtin:bricks_normal", "builtin:bricks_specular",
// "builtin:checker", "builtin:flat_normal") in the cache; scene files may use them too.
void register_builtin_textures(ImageLibrary& textures);

Scene make_demo_scene(AssetCache& assets);

}  // namespace lucerna
