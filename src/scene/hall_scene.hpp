#pragma once
// The built-in many-light scene with depth complexity: a colonnade hall (floor, walls, ceiling, two rows of columns
// carrying arches and beams, crates, toy boxes, pedestals with spheres) generated in code, as plain CPU data. It uses
// the shared Sponza and brick textures when they are present and procedural textures otherwise. The lead wires it
// into `lucerna render hall` / `bench hall`.
#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "assets/mesh_data.hpp"
#include "core/image.hpp"

namespace lucerna {

struct HallOptions {
    // Folder holding sponza_tga/ and textures/ (core/paths' shared assets); empty or missing files: procedural.
    std::filesystem::path assets_dir;
    int columns_per_row = 10;  // bays of 4 m; the hall is (columns_per_row - 1) * 4 + 12 m long
};

struct HallPointLight {
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float radius = 6.0f;
};

struct HallScene {
    // One geometry each ("builtin:hall_structure", "builtin:hall_props"), material sets contiguous and one per
    // material.
    std::vector<std::pair<std::string, MeshData>> meshes;
    // Procedural textures the materials name ("builtin:hall_..."), to register before the meshes are uploaded.
    std::vector<std::pair<std::string, Image>> images;
    std::vector<HallPointLight> lights;         // the default set: four per bay (nave, aisles, under the arches)
    glm::vec3 sun_direction{0.0f, 1.0f, 0.0f};  // towards the light
    glm::vec3 sun_color{0.0f};                  // colour * intensity
    glm::vec3 ambient{0.03f};
    // Camera looking down the nave from the entrance.
    glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f};
    float fov_y_degrees = 55.0f, near_plane = 0.1f, far_plane = 80.0f;
    Bounds bounds;  // of all meshes
    int columns = 0, arches = 0;
};

HallScene make_hall_scene(const HallOptions& options = {});

}  // namespace lucerna
