#pragma once
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "scene/components.hpp"

namespace lucerna {

struct SceneObject {
    std::string name;
    Transform transform;
    Mesh mesh;
};

struct Scene {
    std::string name;
    std::vector<SceneObject> objects;
    std::vector<Light> lights;
    Camera camera;
    bool has_camera = false;  // false: frame the bounds
    glm::vec3 ambient{0.03f};
    Diagnostics diagnostics;

    // World-space bounds of all objects (transformed corners of each geometry's box).
    Bounds bounds() const;
    std::size_t point_light_count() const;
};

// A camera that frames `bounds` from the front, slightly above and to the right.
Camera frame_bounds(const Bounds& bounds, float fov_y_degrees = 45.0f);

// Parses "x,y,z:x,y,z" (eye:target). Throws lucerna::Error on a malformed value.
Camera parse_camera(const std::string& text, const Bounds& bounds);

// Adds `count` point lights placed from `seed` inside the (slightly enlarged) bounds, with random hues and radii
// derived from the bounds' size, so any scene gets a deterministic, reproducible light set.
void add_random_point_lights(Scene& scene, int count, unsigned seed);

}  // namespace lucerna
