#pragma once
// The GL tests' lit plane: a square plane at the origin facing +z (towards camera_looking_at_origin), one point
// light, one directional light and ambient; and test textures registered in the asset cache by name.
#include <glm/glm.hpp>
#include <string>

#include "assets/material.hpp"
#include "core/image.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna::test {

struct PlaneLights {
    glm::vec3 point_position{0.5f, -0.3f, 1.5f};
    float point_radius = 5.0f;
    glm::vec3 point_color{1.0f};
    float point_intensity = 1.0f;
    Light::Falloff point_falloff = Light::Falloff::Window;
    glm::vec3 sun_direction = glm::normalize(glm::vec3(0.4f, 0.6f, 1.0f));  // towards the light
    glm::vec3 sun_color{1.0f};
    float sun_intensity = 1.0f;
    glm::vec3 ambient{0.05f};
};

Scene lit_plane_scene(const std::string& name, const Material& material, float size, const PlaneLights& lights);

// A point light of `point` (colour x intensity) close to the plane and a sun nearly behind a camera on +Z, no
// ambient: a black dielectric shows only its specular lobes (the material-extension tests).
PlaneLights specular_lobe_lights(float point);
// A Blinn-Phong material of diffuse `colour` and no specular (the shadow tests' plane and casters).
Material matte(const std::string& name, glm::vec3 colour);

// A double-sided black glTF dielectric (base colour 0, metallic 0): under those lights, its specular lobe alone.
Material black_dielectric(const std::string& name, float roughness);

// World position on the z = 0 plane seen through the centre of pixel (px, py) of a size x size picture taken by
// camera_looking_at_origin(distance, fov_deg) (on +Z, looking at the origin).
glm::dvec3 plane_point(int px, int py, int size, double distance, double fov_deg);

// Adds `image` to `assets` under `name` and returns a map of it (gltf_uv: glTF's texture-coordinate convention).
TextureMap test_texture(AssetCache& assets, const std::string& name, Image image, bool gltf_uv = false);

}  // namespace lucerna::test
