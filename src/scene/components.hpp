#pragma once
// The scene's components, as in the lecture: Transform, Mesh {geometry, materials, render mode}, Light, Camera. Plain
// CPU data: the renderer turns them into GPU objects it owns.
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <string>
#include <vector>

#include "assets/mesh_data.hpp"

namespace lucerna {

enum class RenderMode { Forward, Deferred };

// An index into Scene::materials.
using MaterialHandle = std::uint32_t;

struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 matrix() const;
    // A matrix as translation, rotation and scale (a shear is lost): the columns' lengths are the scale (one made
    // negative for a mirror), the normalised columns the rotation. A degenerate matrix gives the identity.
    static Transform from_matrix(const glm::mat4& m);
};

struct Mesh {
    std::shared_ptr<const MeshData> data;   // one geometry: vertices, indices, material sets
    std::vector<MaterialHandle> materials;  // one per material set of `data` (scene files may override each)
    RenderMode render_mode = RenderMode::Forward;
};

struct Light {
    // Point and spot lights are local (a position and a radius, in the point-light buffer); a spot also has a cone.
    enum class Type { Directional, Point, Spot };
    // Point lights: Window is the lecture's model (full strength near the light, fading to zero at the radius);
    // InverseSquare is physical (intensity / d^2, windowed to zero at the radius: glTF's lights). shaders/common/
    // bindings.h has the formulas.
    enum class Falloff { Window, InverseSquare };
    Type type = Type::Point;
    Falloff falloff = Falloff::Window;
    glm::vec3 position{0.0f};      // point lights
    glm::vec3 direction{0, 1, 0};  // directional: towards the light
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float radius = 10.0f;  // point and spot lights: no light beyond it
    // Spot lights: the way the cone points (unit) and its half angles in radians, full strength inside `inner_cone`
    // fading to zero at `outer_cone` (KHR_lights_punctual's smooth falloff; 0 <= inner < outer <= pi / 2).
    glm::vec3 spot_axis{0, -1, 0};
    float inner_cone = 0.0f, outer_cone = 0.785398163f;
    // Part of the default rig, added because the scene brought no lights (add_default_lights): it stands in for an
    // environment, so frames lit by one leave these lights out (as the Khronos Sample Viewer lights such files).
    bool default_rig = false;
    // Directional lights: the first one that casts shadows gets cascaded shadow maps; point and spot lights that cast
    // them compete for the atlas by importance (render/shadow_atlas.hpp, docs/shadows.md).
    bool casts_shadows = true;

    bool local() const { return type != Type::Directional; }
};

struct Camera {
    glm::vec3 eye{0, 0, 5};
    glm::vec3 target{0.0f};
    glm::vec3 up{0, 1, 0};
    float fov_y_degrees = 45.0f;
    // Orthographic projection (glTF's `orthographic` cameras): `ortho_half_height` world units above and below the
    // view axis, the width from the image's aspect; fov_y_degrees is then unused.
    bool orthographic = false;
    float ortho_half_height = 1.0f;
    float near_plane = 0.05f;
    float far_plane = 100.0f;

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::vec3 forward() const;  // unit view direction (towards the target; -Z when the eye is the target)
    // `up`, or, when it is parallel to the view direction (a camera looking straight down or up) or zero, a
    // perpendicular one: the top of the picture towards -Z looking down, +Z looking up (as if pitched from -Z).
    glm::vec3 view_up() const;
};

}  // namespace lucerna
