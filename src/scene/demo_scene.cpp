#include "scene/demo_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"

namespace lucerna {

void register_builtin_textures(ImageLibrary& textures) {
    if (textures.contains("builtin:bricks_diffuse")) return;  // generated once per cache
    const BrickPattern bricks{.size = 512, .rows = 8, .columns = 4, .mortar = 0.07f};
    textures.add("builtin:bricks_diffuse", make_brick_diffuse(bricks));
    textures.add("builtin:bricks_normal", make_brick_normal(bricks));
    textures.add("builtin:bricks_specular", make_brick_specular(bricks));
    textures.add("builtin:checker", make_checker(256, 2, {200, 200, 200, 255}, {40, 40, 40, 255}));
    textures.add("builtin:flat_normal", make_constant_normal_map(4, {0, 0, 1}));
}

namespace {
TextureMap builtin(const std::string& name) {
    TextureMap t;
    t.name = name;
    t.path = name;
    return t;
}
}  // namespace

Scene make_demo_scene(AssetCache& assets) {
    register_builtin_textures(assets.images);
    Scene scene;
    scene.name = "demo";

    Material wall;
    wall.name = "bricks";
    wall.diffuse = glm::vec3(1.0f);
    wall.specular = glm::vec3(0.6f);
    wall.shininess = 48.0f;
    wall.diffuse_map = builtin("builtin:bricks_diffuse");
    wall.normal_map = builtin("builtin:bricks_normal");
    wall.specular_map = builtin("builtin:bricks_specular");
    wall.uv_scale = glm::vec2(3.0f, 1.5f);

    Material floor;
    floor.name = "floor";
    floor.diffuse = glm::vec3(0.8f);
    floor.specular = glm::vec3(0.15f);
    floor.shininess = 16.0f;
    floor.diffuse_map = builtin("builtin:checker");
    floor.uv_scale = glm::vec2(6.0f);

    Material red{.name = "red_gloss", .diffuse = {0.7f, 0.08f, 0.06f}, .specular = glm::vec3(0.8f), .shininess = 96.0f};
    Material gold{.name = "gold", .diffuse = {0.55f, 0.4f, 0.1f}, .specular = {0.9f, 0.75f, 0.4f}, .shininess = 64.0f};
    Material blue{.name = "blue_matte", .diffuse = {0.1f, 0.2f, 0.6f}, .specular = glm::vec3(0.05f), .shininess = 8.0f};
    Material crate = floor;
    crate.name = "checker_cube";
    crate.uv_scale = glm::vec2(2.0f);
    crate.specular = glm::vec3(0.3f);

    // The room: floor and wall are one geometry (one vertex and one index buffer) with two material sets.
    MeshData room;
    append_mesh(room, make_plane(8.0f, 8.0f, floor),
                glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
    append_mesh(room, make_plane(8.0f, 4.0f, wall), glm::translate(glm::mat4(1.0f), glm::vec3(0, 2.0f, -4.0f)));
    SceneObject room_object{.name = "room"};
    room_object.mesh = assets.make_mesh(assets.model("builtin:demo_room", room), scene);
    scene.objects.push_back(std::move(room_object));

    SceneObject sphere{.name = "banded_sphere"};
    sphere.mesh =
        assets.make_mesh(assets.model("builtin:demo_sphere", make_sphere(0.9f, 64, 32, {blue, gold, red})), scene);
    sphere.transform.translation = glm::vec3(-1.3f, 0.9f, -0.6f);
    scene.objects.push_back(std::move(sphere));

    SceneObject cube{.name = "cube"};
    cube.mesh = assets.make_mesh(assets.model("builtin:demo_cube", make_cube(1.2f, crate)), scene);
    cube.transform.translation = glm::vec3(1.5f, 0.6f, 0.4f);
    cube.transform.rotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0));
    scene.objects.push_back(std::move(cube));

    const glm::vec3 colors[] = {{1.0f, 0.55f, 0.3f}, {0.35f, 0.6f, 1.0f}, {1.0f, 0.3f, 0.6f},
                                {0.5f, 1.0f, 0.5f},  {1.0f, 0.95f, 0.7f}, {0.7f, 0.5f, 1.0f}};
    const glm::vec3 positions[] = {{-2.8f, 1.2f, -3.0f}, {0.0f, 2.6f, -3.2f}, {2.8f, 1.0f, -3.0f},
                                   {-0.2f, 0.5f, 1.8f},  {2.5f, 2.5f, 2.0f},  {-2.8f, 2.2f, 1.5f}};
    for (int i = 0; i < 6; ++i) {
        Light light;
        light.position = positions[i];
        light.color = colors[i];
        light.intensity = 1.4f;
        light.radius = 4.5f;
        scene.lights.push_back(light);
    }
    Light moon;
    moon.type = Light::Type::Directional;
    moon.direction = glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f));
    moon.color = glm::vec3(0.6f, 0.65f, 0.8f);
    moon.intensity = 0.6f;  // strong enough that its shadows ground the sphere and the cube (docs/shadows.md)
    scene.lights.push_back(moon);
    scene.ambient = glm::vec3(0.04f);

    scene.camera.eye = glm::vec3(0.6f, 2.4f, 6.2f);
    scene.camera.target = glm::vec3(0.0f, 1.0f, -1.0f);
    scene.camera.near_plane = 0.05f;
    scene.camera.far_plane = 40.0f;
    scene.has_camera = true;
    return scene;
}

}  // namespace lucerna
