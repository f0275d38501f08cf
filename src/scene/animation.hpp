#pragma once
// Animation in the scene: each imported glTF file with skins, morph targets or animations keeps its node hierarchy
// (an AnimationRig) and which scene objects its mesh nodes became. Scene::animate(t, clip) samples the clip's
// channels at t seconds (glTF's LINEAR with shortest-path slerp, STEP, CUBICSPLINE), composes the nodes' world
// matrices and writes each object's transform and deformation pose (joint matrices, morph weights); the renderer
// deforms the vertices on the GPU (render/mesh_deformer.hpp). CPU only.
#include <cstddef>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "assets/gltf_model.hpp"

namespace lucerna {

struct AnimationRig {
    std::shared_ptr<const GltfModel> model;  // nodes, skins and animations (shared with the asset cache)
    glm::mat4 placement{1.0f};               // the import's placement, on top of every node
    std::vector<int> parents;                // each node's first parent (-1: a root), from model (rig_parents)
    struct Instance {
        std::size_t object = 0;  // index into Scene::objects
        int node = -1;           // the mesh node it came from
    };
    std::vector<Instance> instances;
};

struct SceneObject;

// Each node's first parent in `model` (-1 for roots): what posing walks up, computed once per rig.
std::vector<int> rig_parents(const GltfModel& model);

// Scene::animate for one rig.
void pose_rig(const AnimationRig& rig, float seconds, int clip, std::vector<SceneObject>& objects);

// A clip as the UI lists it.
struct AnimationClip {
    std::string name;
    float duration = 0.0f;  // seconds (the last key)
};

// The value of `sampler` at `time` (clamped to its keys): `out` receives the floats of one key element (3 for
// translation and scale, 4 for a rotation, normalised, as x, y, z, w; the target count for weights).
void sample_animation(const GltfAnimationSampler& sampler, float time, bool rotation, std::vector<float>& out);

}  // namespace lucerna
