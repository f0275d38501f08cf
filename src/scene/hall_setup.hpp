#pragma once
// The colonnade hall (scene/hall_scene.hpp) as a Scene: its images registered in the cache, its meshes as objects,
// its lights, sun, ambient and camera. Selected by the scene name "hall" wherever a scene path is accepted.
#include <filesystem>

#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna {

Scene make_hall(AssetCache& assets, const std::filesystem::path& assets_dir);

}  // namespace lucerna
