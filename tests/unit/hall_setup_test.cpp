// The hall as a Scene (scene/hall_setup.hpp): every HallScene mesh becomes an object, every material set a scene
// material with its maps resolved (no placeholder warnings: the procedural images are registered first), the lights,
// sun and camera carried over.
#include "scene/hall_setup.hpp"

#include <gtest/gtest.h>

#include "scene/hall_scene.hpp"

namespace lucerna {
namespace {

TEST(HallSetup, MeshesMaterialsLightsAndCameraCarryOver) {
    const HallScene hall = make_hall_scene({});
    AssetCache assets;
    const Scene scene = make_hall(assets, {});  // no assets folder: procedural textures
    ASSERT_EQ(scene.objects.size(), hall.meshes.size());
    std::size_t sets = 0;
    for (const auto& [name, mesh] : hall.meshes) sets += mesh.sets.size();
    EXPECT_EQ(scene.materials.size(), sets);
    EXPECT_GE(scene.materials.size(), 10u);
    for (const SceneMaterial& m : scene.materials) {
        if (m.desc.diffuse_map) {
            EXPECT_NE(m.maps.diffuse, nullptr) << m.desc.name;
        }
    }
    EXPECT_EQ(scene.point_light_count(), hall.lights.size());
    EXPECT_TRUE(scene.has_camera);
    EXPECT_EQ(scene.camera.eye, hall.eye);
    EXPECT_EQ(scene.camera.far_plane, hall.far_plane);
    EXPECT_EQ(scene.ambient, hall.ambient);
    for (const auto& [name, image] : hall.images) EXPECT_TRUE(assets.images.contains(name)) << name;
}

}  // namespace
}  // namespace lucerna
