#pragma once
// Skinned and morphed meshes on the GPU (docs/animation.md). Each deformed object gets its own vertex buffer (a
// Geometry every pass draws like any other, so forward, deferred, the culled modes and later the shadow passes need
// nothing of their own); shaders/deform.comp writes it from the mesh's rest vertices, skin influences and morph
// deltas (uploaded once per mesh and shared by its instances) and the object's pose (joint matrices, weights). An
// object is re-written only in frames where its pose changed: a paused animation costs nothing.
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

#include "assets/mesh_data.hpp"
#include "gl/buffer.hpp"
#include "gl/program.hpp"
#include "render/geometry.hpp"

namespace lucerna {

class MeshDeformer {
public:
    // Makes (or keeps) the instance of object `object` for `mesh` (which has a deformation) and notes whether
    // `pose` differs from what its buffer holds. The pose must stay alive until run(). Returns its geometry.
    const Geometry* sync(std::size_t object, const std::shared_ptr<const MeshData>& mesh, const DeformationPose& pose);
    // After the objects of a frame: drops the instances and shared inputs no object used.
    void end_sync();
    // Instances whose vertices are out of date (the deform step runs when there are any).
    std::size_t pending() const;
    std::size_t instance_count() const;
    // Re-writes the pending instances with `program` (deform.comp); returns the vertices written.
    std::size_t run(const gl::Program& program);

private:
    // A mesh's static inputs.
    struct Source {
        std::weak_ptr<const MeshData> mesh;
        gl::Buffer rest, influences, deltas;
        std::uint32_t vertex_count = 0, influences_per_vertex = 0, targets = 0, delta_attributes = 0;
        bool used = false;
    };
    struct Instance {
        std::weak_ptr<const MeshData> mesh;
        std::shared_ptr<Source> source;
        std::unique_ptr<Geometry> geometry;
        gl::Buffer pose;  // joint and normal matrices, then weights
        std::size_t pose_capacity = 0;
        DeformationPose written;                  // what the vertex buffer holds
        const DeformationPose* wanted = nullptr;  // this frame's
        bool valid = false, used = false;
    };
    std::shared_ptr<Source> source(const std::shared_ptr<const MeshData>& mesh);

    std::map<const MeshData*, std::shared_ptr<Source>> sources_;
    std::vector<Instance> instances_;  // by object index
    std::vector<float> scratch_;
};

}  // namespace lucerna
