#pragma once
// What moves a mesh's vertices, beside its node transform: a skin (each vertex bound to joints with weights) and
// morph targets (per-vertex displacements blended by weights). glTF's order: the morph targets are applied to the
// rest vertex first, then the skin (docs/animation.md). The data is per vertex of MeshData::vertices; the pose that
// drives it (joint matrices, target weights) belongs to each object (scene/animation.hpp), so two instances of one
// mesh can move differently. The GPU does the same sum in shaders/deform.comp; this CPU version is the reference
// that tests compare it with, and what the bounds of a pose come from.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "assets/vertex.hpp"

namespace lucerna {

struct MeshDeformation {
    // Skin: `influences` (a multiple of 4: JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1, ...) joint slots per vertex;
    // joints[v * influences + k] indexes the skin's joint list, weights[...] sum to 1 (normalised on load).
    std::uint32_t influences = 0;
    std::vector<std::uint32_t> joints;
    std::vector<float> weights;
    std::uint32_t joint_count = 0;     // 1 + the highest joint index used
    std::vector<Bounds> joint_bounds;  // per joint: bind-space box of the vertices it moves (min > max: none)
    bool unweighted_vertices = false;  // some vertex has no weight at all (it keeps its rest position)

    // Morph targets: target_count blocks of vertex_count displacements each; normal and tangent deltas are empty
    // when no target has them.
    std::uint32_t target_count = 0;
    std::vector<glm::vec3> position_deltas, normal_deltas, tangent_deltas;
    std::vector<Bounds> target_bounds;   // per target: the box of its position deltas
    std::vector<float> default_weights;  // the mesh's `weights` (zeros when absent)

    bool skinned() const { return influences > 0; }
    bool morphed() const { return target_count > 0; }
    bool any() const { return skinned() || morphed(); }
};

// One object's pose: what a mesh's deformation is evaluated with.
struct DeformationPose {
    std::vector<glm::mat4> joint_matrices;  // world(joint) * inverse bind matrix, per joint of the skin
    std::vector<float> weights;             // per morph target
    bool operator==(const DeformationPose&) const = default;
};

// How joint matrix `m` carries normals: its inverse transpose (the cofactor, signed, where m is singular). A skinned
// normal is the weighted sum of its joints' normal matrices times the normal, as the Khronos Sample Viewer skins
// (for rigid joints the same as three.js's blended skin matrix).
glm::mat3 joint_normal_matrix(const glm::mat4& m);

// Fills joint_bounds and target_bounds from the vertices (call once, after loading).
void compute_deformation_bounds(MeshDeformation& deformation, std::span<const Vertex> rest);

// The deformed vertices (positions, normals and tangents; uvs kept). A skinned mesh's result is in the space its
// joint matrices map to; joints past `pose.joint_matrices` and weights past `pose.weights` count as identity and 0.
std::vector<Vertex> deform_vertices(std::span<const Vertex> rest, const MeshDeformation& deformation,
                                    const DeformationPose& pose);

// A box that holds every deformed vertex of the pose, from the per-joint and per-target boxes (no vertex is
// touched): what frames a camera and bounds an animated object.
Bounds deformed_bounds(const Bounds& rest_bounds, const MeshDeformation& deformation, const DeformationPose& pose);

}  // namespace lucerna
