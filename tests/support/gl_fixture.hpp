#pragma once
// GL tests: one headless debug context per test binary, a GL debug-output callback that fails the test on any GL
// error, and helpers to render a scene to an image.
#include <gtest/gtest.h>

#include <memory>

#include "core/image.hpp"
#include "render/renderer.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene.hpp"

namespace lucerna::test {

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    static AssetCache& assets();
    static Renderer& renderer();
    // Renders `scene` from `camera` at width x height and reads the colour target back.
    static Image render(const Scene& scene, const Camera& camera, const RenderSettings& settings = {}, int width = 96,
                        int height = 96);
};

// A scene with one object made from `mesh` (uploaded under `name`), no lights and no ambient.
Scene single_mesh_scene(const std::string& name, const MeshData& mesh);
// A camera looking down -Z at the origin from distance `d` with a vertical field of view `fov_deg`.
Camera camera_looking_at_origin(float d, float fov_deg = 30.0f);

}  // namespace lucerna::test
