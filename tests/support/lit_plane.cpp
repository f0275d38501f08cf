#include "support/lit_plane.hpp"

#include <cmath>

#include "scene/procedural_meshes.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {

Scene lit_plane_scene(const std::string& name, const Material& material, float size, const PlaneLights& lights) {
    Scene scene = single_mesh_scene(name, make_plane(size, size, material));
    scene.ambient = lights.ambient;
    Light point;
    point.position = lights.point_position;
    point.radius = lights.point_radius;
    point.color = lights.point_color;
    point.intensity = lights.point_intensity;
    point.falloff = lights.point_falloff;
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = lights.sun_direction;
    sun.color = lights.sun_color;
    sun.intensity = lights.sun_intensity;
    scene.lights = {point, sun};
    return scene;
}

PlaneLights specular_lobe_lights(float point) {
    PlaneLights lights;
    lights.point_color = glm::vec3(point);
    lights.point_position = {0.3f, 0.2f, 1.2f};
    lights.ambient = glm::vec3(0.0f);
    lights.sun_direction = glm::normalize(glm::vec3(-0.2f, 0.1f, 1.0f));
    return lights;
}

Material matte(const std::string& name, glm::vec3 colour) {
    Material m;
    m.name = name;
    m.diffuse = colour;
    m.specular = glm::vec3(0.0f);
    return m;
}

Material black_dielectric(const std::string& name, float roughness) {
    Material m;
    m.name = name;
    m.shading = ShadingModel::MetallicRoughness;
    m.base_color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = roughness;
    m.double_sided = true;
    return m;
}

glm::dvec3 plane_point(int px, int py, int size, double distance, double fov_deg) {
    const double t = std::tan(glm::radians(fov_deg) * 0.5);
    const double nx = (px + 0.5) / size * 2.0 - 1.0, ny = (py + 0.5) / size * 2.0 - 1.0;
    return {nx * t * distance, ny * t * distance, 0.0};
}

TextureMap test_texture(AssetCache& assets, const std::string& name, Image image, bool gltf_uv) {
    assets.images.add(name, std::move(image));
    TextureMap t;
    t.name = t.path = name;
    t.gltf_uv = gltf_uv;
    return t;
}

}  // namespace lucerna::test
