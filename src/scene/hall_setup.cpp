#include "scene/hall_setup.hpp"

#include "scene/hall_scene.hpp"

namespace lucerna {

Scene make_hall(AssetCache& assets, const std::filesystem::path& assets_dir) {
    HallScene hall = make_hall_scene({.assets_dir = assets_dir});
    Scene scene;
    scene.name = "hall";
    // Images first: make_mesh resolves the materials' maps through the cache.
    for (auto& [name, image] : hall.images) assets.images.add(name, std::move(image));
    for (auto& [name, mesh] : hall.meshes) {
        SceneObject object{.name = name};
        object.mesh = assets.make_mesh(assets.model(name, std::move(mesh)), scene);
        scene.objects.push_back(std::move(object));
    }
    for (const HallPointLight& l : hall.lights) {
        Light light;
        light.position = l.position;
        light.color = l.color;
        light.intensity = l.intensity;
        light.radius = l.radius;
        scene.lights.push_back(light);
    }
    if (hall.sun_color != glm::vec3(0.0f)) {
        Light sun;
        sun.type = Light::Type::Directional;
        sun.direction = glm::normalize(hall.sun_direction);
        sun.color = hall.sun_color;
        sun.intensity = 1.0f;
        scene.lights.push_back(sun);
    }
    scene.ambient = hall.ambient;
    scene.camera.eye = hall.eye;
    scene.camera.target = hall.target;
    scene.camera.fov_y_degrees = hall.fov_y_degrees;
    scene.camera.near_plane = hall.near_plane;
    scene.camera.far_plane = hall.far_plane;
    scene.has_camera = true;
    return scene;
}

}  // namespace lucerna
