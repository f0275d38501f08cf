#include "render/mesh_deformer.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "common/bindings.h"

namespace lucerna {

namespace {

bool same_owner(const std::weak_ptr<const MeshData>& a, const std::shared_ptr<const MeshData>& b) {
    return !a.owner_before(b) && !b.owner_before(a) && !a.expired();
}

}  // namespace

std::shared_ptr<MeshDeformer::Source> MeshDeformer::source(const std::shared_ptr<const MeshData>& mesh) {
    std::shared_ptr<Source>& entry = sources_[mesh.get()];
    if (entry && same_owner(entry->mesh, mesh)) {
        entry->used = true;
        return entry;
    }
    entry = std::make_shared<Source>();
    entry->mesh = mesh;
    entry->used = true;
    const MeshDeformation& d = mesh->deformation;
    const std::size_t n = mesh->vertices.size();
    entry->vertex_count = std::uint32_t(n);
    entry->rest = gl::Buffer::from(std::span(mesh->vertices), 0, "deform rest vertices");
    // Influences as (joint, weight bits) pairs; one dummy word keeps an empty buffer bindable.
    std::vector<std::uint32_t> influences(std::max<std::size_t>(1, d.joints.size() * 2), 0u);
    for (std::size_t i = 0; i < d.joints.size(); ++i) {
        influences[2 * i] = d.joints[i];
        influences[2 * i + 1] = std::bit_cast<std::uint32_t>(d.weights[i]);
    }
    entry->influences = gl::Buffer::from(std::span<const std::uint32_t>(influences), 0, "deform influences");
    entry->influences_per_vertex = d.influences;
    entry->targets = d.target_count;
    const bool normals = !d.normal_deltas.empty(), tangents = !d.tangent_deltas.empty();
    entry->delta_attributes = (normals ? DEFORM_NORMAL_DELTAS : 0u) | (tangents ? DEFORM_TANGENT_DELTAS : 0u);
    // [target][attribute][vertex]: the layout deform.comp's delta() reads.
    std::vector<glm::vec3> deltas;
    deltas.reserve(std::max<std::size_t>(1, d.position_deltas.size() * (1 + normals + tangents)));
    for (std::uint32_t t = 0; t < d.target_count; ++t) {
        auto block = [&](const std::vector<glm::vec3>& from) {
            deltas.insert(deltas.end(), from.begin() + std::ptrdiff_t(t * n),
                          from.begin() + std::ptrdiff_t((t + 1) * n));
        };
        block(d.position_deltas);
        if (normals) block(d.normal_deltas);
        if (tangents) block(d.tangent_deltas);
    }
    if (deltas.empty()) deltas.emplace_back(0.0f);
    entry->deltas = gl::Buffer::from(std::span<const glm::vec3>(deltas), 0, "deform morph deltas");
    return entry;
}

const Geometry* MeshDeformer::sync(std::size_t object, const std::shared_ptr<const MeshData>& mesh,
                                   const DeformationPose& pose) {
    if (instances_.size() <= object) instances_.resize(object + 1);
    Instance& in = instances_[object];
    if (!in.geometry || !same_owner(in.mesh, mesh)) {
        in = Instance{};
        in.mesh = mesh;
        in.geometry =
            std::make_unique<Geometry>(*mesh, mesh->source.empty() ? "deformed" : mesh->source + " (deformed)");
    }
    in.source = source(mesh);
    in.wanted = &pose;
    in.used = true;
    return in.geometry.get();
}

void MeshDeformer::end_sync() {
    for (Instance& in : instances_) {
        if (!in.used) in = Instance{};
        in.used = false;
    }
    while (!instances_.empty() && !instances_.back().geometry) instances_.pop_back();
    std::erase_if(sources_, [](auto& item) {
        const bool keep = item.second->used;
        item.second->used = false;
        return !keep;
    });
}

std::size_t MeshDeformer::pending() const {
    std::size_t n = 0;
    for (const Instance& in : instances_) n += in.geometry && in.wanted && !(in.valid && in.written == *in.wanted);
    return n;
}

std::size_t MeshDeformer::instance_count() const {
    std::size_t n = 0;
    for (const Instance& in : instances_) n += bool(in.geometry);
    return n;
}

std::size_t MeshDeformer::run(const gl::Program& program) {
    std::size_t vertices = 0;
    for (Instance& in : instances_) {
        if (!in.geometry || !in.wanted || (in.valid && in.written == *in.wanted)) continue;
        const DeformationPose& pose = *in.wanted;
        const Source& s = *in.source;
        scratch_.clear();
        for (const glm::mat4& m : pose.joint_matrices) {
            const glm::mat3 n = joint_normal_matrix(m);
            scratch_.insert(scratch_.end(), &m[0][0], &m[0][0] + 16);
            scratch_.insert(scratch_.end(), &n[0][0], &n[0][0] + 9);
        }
        static_assert(DEFORM_JOINT_FLOATS == 16 + 9);
        scratch_.insert(scratch_.end(), pose.weights.begin(), pose.weights.end());
        scratch_.resize(std::max<std::size_t>(scratch_.size(), 1), 0.0f);
        if (scratch_.size() > in.pose_capacity) {
            in.pose_capacity = scratch_.size();
            in.pose = gl::Buffer(in.pose_capacity * sizeof(float), nullptr, GL_DYNAMIC_STORAGE_BIT, "deform pose");
        }
        in.pose.update(0, scratch_.size() * sizeof(float), scratch_.data());
        // Weights past the pose's count read as 0: the shader sees only the targets the pose gives.
        program.set("u_vertex_count", unsigned(s.vertex_count));
        program.set("u_influences", unsigned(s.influences_per_vertex));
        program.set("u_joint_count", unsigned(pose.joint_matrices.size()));
        program.set("u_targets", unsigned(std::min<std::size_t>(s.targets, pose.weights.size())));
        program.set("u_delta_attributes", unsigned(s.delta_attributes));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_DEFORM_REST, s.rest.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_DEFORM_OUT, in.geometry->vertex_buffer());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_DEFORM_INFLUENCES, s.influences.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_DEFORM_DELTAS, s.deltas.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_DEFORM_POSE, in.pose.id());
        const std::uint32_t groups = (s.vertex_count + DEFORM_GROUP_SIZE - 1) / DEFORM_GROUP_SIZE;
        const std::uint32_t x = std::min<std::uint32_t>(groups, 65535u), y = (groups + x - 1) / std::max(x, 1u);
        if (groups > 0) glDispatchCompute(x, y, 1);
        in.written = pose;
        in.valid = true;
        vertices += s.vertex_count;
    }
    for (GLuint b = BINDING_DEFORM_REST; b <= BINDING_DEFORM_POSE; ++b)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
    // The next passes read the buffers as vertex attributes.
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
    return vertices;
}

}  // namespace lucerna
