#pragma once
#include <memory>
#include <string>
#include <vector>

#include "assets/hdr_image.hpp"
#include "core/diagnostics.hpp"
#include "scene/animation.hpp"
#include "scene/components.hpp"
#include "scene/scene_material.hpp"

namespace lucerna {

struct SceneObject {
    std::string name;
    Transform transform;
    Mesh mesh;
    // Joint matrices (into the space `transform` maps to world) and morph weights, when the mesh has a
    // deformation (MeshData::deformation); written by Scene::animate.
    DeformationPose pose;

    bool deformed() const { return mesh.data && mesh.data->deformation.any(); }
    // The mesh's box in object space, in its current pose.
    Bounds local_bounds() const;
};

// Image-based lighting (docs/environment.md): an equirectangular map of radiance around the scene, turned about +Y.
struct SceneEnvironment {
    std::string name;                       // a built-in's name or the .hdr file it came from ("" = none)
    std::shared_ptr<const FloatImage> map;  // null: none (the flat ambient term lights instead)
    float intensity = 1.0f;
    float rotation_degrees = 0.0f;  // the map turned about +Y, counter-clockwise seen from above
    bool on() const { return map && !map->empty(); }
};

// Plain CPU data: objects with transforms and meshes, materials by handle, lights, camera. The renderer uploads
// what it needs (src/render/scene_resources.hpp) and frees it when the scene drops it.
struct Scene {
    std::string name;
    std::vector<SceneObject> objects;
    std::vector<SceneMaterial> materials;  // Mesh::materials index this
    std::vector<Light> lights;
    Camera camera;
    bool has_camera = false;   // false: frame the bounds
    glm::vec3 ambient{0.03f};  // the flat ambient term, used when there is no environment
    SceneEnvironment environment;
    // Display defaults ("" = none; glTF files: "khronos-neutral"); command-line options override them.
    std::string tonemap;
    float exposure = 0.0f;
    std::string background;  // display default ("" = the command's): "environment", "transparent" or "R,G,B"
    float background_blur = 0.0f;
    int msaa = 0;  // display default (0 = the command's): samples per pixel, 1, 2, 4 or 8
    // Light culling for the scene's own per-mesh modes (`--mode scene`): "" (none), "tiled" or "clustered".
    std::string light_culling;
    std::vector<AnimationRig> rigs;  // imported files with skins, morph targets or animations
    Diagnostics diagnostics;

    // World-space bounds of all objects (transformed corners of each geometry's box).
    Bounds bounds() const;
    std::size_t point_light_count() const;
    // The clips that `animate` can play: clip i is animation i of every rig that has one (names and durations
    // from the first such rig).
    std::vector<AnimationClip> clips() const;
    // Poses every rig at `seconds` into `clip` (each sampler clamped to its keys; -1: no clip, the rest pose),
    // updating the transforms and deformation poses of the objects the rigs made.
    void animate(float seconds, int clip);
    // Appends a material and returns its handle.
    MaterialHandle add_material(SceneMaterial material);
    // Moves `other`'s objects (their materials re-numbered into this scene's) and lights into this scene.
    void append(Scene other);
    // The material of set `set` of `object`.
    SceneMaterial& material(const SceneObject& object, std::size_t set) {
        return materials[object.mesh.materials[set]];
    }
    const SceneMaterial& material(const SceneObject& object, std::size_t set) const {
        return materials[object.mesh.materials[set]];
    }
};

// A camera that frames `bounds` from the front, slightly above and to the right: the bounding sphere fits the
// vertical field of view and, for an image of `aspect` (width / height; 0: unknown), every corner of the box fits
// the horizontal one too (the camera moves back only where the horizontal field is the narrower constraint, so
// landscape pictures keep the vertical framing).
Camera frame_bounds(const Bounds& bounds, float fov_y_degrees = 45.0f, float aspect = 0.0f);

// Parses "auto" (frame_bounds for `aspect`) or "x,y,z:x,y,z" (eye:target). Throws lucerna::Error on a malformed
// value or an eye equal to the target.
Camera parse_camera(const std::string& text, const Bounds& bounds, float aspect = 0.0f);

// Adds `count` point lights placed from `seed` inside the (slightly enlarged) bounds, with random hues and radii
// derived from the bounds' size, so any scene gets a deterministic, reproducible light set.
void add_random_point_lights(Scene& scene, int count, unsigned seed);

}  // namespace lucerna
