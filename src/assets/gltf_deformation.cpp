// Skin weights and morph targets of glTF meshes, per vertex of the MeshData the mesh builder makes. The builder
// reorders nothing but appends: flat-shaded primitives get one vertex per triangle corner and MikkTSpace splits
// vertices, so each appended vertex names the primitive's source vertex it came from.
#include <algorithm>
#include <cmath>

#include "assets/gltf_accessor.hpp"
#include "assets/gltf_internal.hpp"
#include "assets/tinygltf_config.hpp"
#include "core/error.hpp"

namespace lucerna::gltf {

namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE, kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT, kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

const AccessorRequest kJoints{"JOINTS", {TINYGLTF_TYPE_VEC4}, {kUByte, kUShort}, false};
const AccessorRequest kWeights{"WEIGHTS", {TINYGLTF_TYPE_VEC4}, {kFloat, kUByte, kUShort}, true};
// Targets: floats, or KHR_mesh_quantization's integers (normalised for normals and tangents).
const AccessorRequest kTargetPosition{"target POSITION", {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kShort}, false};
const AccessorRequest kTargetDirection{"target NORMAL/TANGENT", {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kShort}, true};

// How many JOINTS_n sets a primitive has (JOINTS_0 .. JOINTS_{n-1}, each with its WEIGHTS_n).
std::uint32_t joint_sets(const tinygltf::Primitive& p) {
    std::uint32_t n = 0;
    while (p.attributes.count("JOINTS_" + std::to_string(n)) && p.attributes.count("WEIGHTS_" + std::to_string(n))) ++n;
    return n;
}

std::vector<float> read_checked(const Context& c, int accessor, const AccessorRequest& req, const std::string& where,
                                std::size_t count, int want_components) {
    int components = 0;
    std::vector<float> out = read_floats(c.model, accessor, req, c.file, where, components);
    if (components != want_components || out.size() != count * std::size_t(want_components))
        throw Error(c.file, 0,
                    where + ": count " + std::to_string(out.size() / std::size_t(std::max(components, 1))) +
                        " differs from POSITION's " + std::to_string(count));
    for (float& v : out)
        if (!std::isfinite(v)) v = 0.0f;
    return out;
}

}  // namespace

DeformationBuilder::DeformationBuilder(const Context& c, const tinygltf::Mesh& mesh, const std::string& where) : c_(c) {
    for (const tinygltf::Primitive& p : mesh.primitives) {
        influences_ = std::max(influences_, 4 * joint_sets(p));
        targets_ = std::max(targets_, std::uint32_t(p.targets.size()));
        for (const auto& target : p.targets) {
            target_normals_ |= target.count("NORMAL") > 0;
            target_tangents_ |= target.count("TANGENT") > 0;
        }
    }
    default_weights_.assign(targets_, 0.0f);
    if (!mesh.weights.empty() && mesh.weights.size() != targets_)
        c.warn(where + "/weights", std::to_string(mesh.weights.size()) + " weights for " + std::to_string(targets_) +
                                       " morph targets; the missing ones are 0");
    for (std::size_t t = 0; t < targets_ && t < mesh.weights.size(); ++t)
        default_weights_[t] = std::isfinite(mesh.weights[t]) ? float(mesh.weights[t]) : 0.0f;
}

void DeformationBuilder::add(const tinygltf::Primitive& p, const std::string& where, std::size_t count,
                             const std::vector<std::uint32_t>& origin) {
    const std::size_t first = vertices_;
    vertices_ += origin.size();
    if (influences_ == 0 && targets_ == 0) return;
    joints_.resize(vertices_ * influences_, 0u);
    weights_.resize(vertices_ * influences_, 0.0f);
    positions_.resize(vertices_ * targets_, glm::vec3(0.0f));
    if (target_normals_) normals_.resize(vertices_ * targets_, glm::vec3(0.0f));
    if (target_tangents_) tangents_.resize(vertices_ * targets_, glm::vec3(0.0f));

    const std::uint32_t sets = joint_sets(p);
    if (influences_ > 0 && sets == 0 && p.attributes.count("JOINTS_0") == 0)
        c_.warn(where + "/attributes", "no JOINTS_0/WEIGHTS_0 in a skinned mesh; the primitive does not move");
    if (p.attributes.count("JOINTS_" + std::to_string(sets)) != p.attributes.count("WEIGHTS_" + std::to_string(sets)))
        c_.warn(where + "/attributes",
                "JOINTS_" + std::to_string(sets) + " without its WEIGHTS (or the reverse); ignored");
    std::size_t unweighted = 0;
    for (std::uint32_t s = 0; s < sets; ++s) {
        const std::string n = std::to_string(s);
        const std::vector<float> joints =
            read_checked(c_, p.attributes.at("JOINTS_" + n), kJoints, where + "/attributes/JOINTS_" + n, count, 4);
        const std::vector<float> weights =
            read_checked(c_, p.attributes.at("WEIGHTS_" + n), kWeights, where + "/attributes/WEIGHTS_" + n, count, 4);
        for (std::size_t i = 0; i < origin.size(); ++i)
            for (std::uint32_t k = 0; k < 4; ++k) {
                const std::size_t dst = (first + i) * influences_ + s * 4 + k, src = origin[i] * 4u + k;
                joints_[dst] = std::uint32_t(joints[src]);
                weights_[dst] = std::max(weights[src], 0.0f);
            }
    }
    // The spec asks for weights that sum to 1; exporters round. Normalise, so a vertex never shrinks to the origin.
    for (std::size_t i = 0; i < origin.size() && sets > 0; ++i) {
        float* w = &weights_[(first + i) * influences_];
        float total = 0.0f;
        for (std::uint32_t k = 0; k < influences_; ++k) total += w[k];
        if (total > 0.0f)
            for (std::uint32_t k = 0; k < influences_; ++k) w[k] /= total;
        else
            ++unweighted;
    }
    if (unweighted)
        c_.warn(where + "/attributes/WEIGHTS_0",
                std::to_string(unweighted) + " vertices have no weight; they keep their rest position");

    if (!p.targets.empty() && p.targets.size() != targets_)
        c_.warn(where + "/targets", std::to_string(p.targets.size()) +
                                        " targets where the mesh's other primitives have " + std::to_string(targets_) +
                                        "; the missing ones do not move it");
    for (std::size_t t = 0; t < p.targets.size(); ++t) {
        const std::string at = where + "/targets/" + std::to_string(t) + "/";
        auto read = [&](const char* name, const AccessorRequest& req, std::vector<glm::vec3>& into) {
            auto it = p.targets[t].find(name);
            if (it == p.targets[t].end() || into.empty()) return;
            const std::vector<float> deltas = read_checked(c_, it->second, req, at + name, count, 3);
            for (std::size_t i = 0; i < origin.size(); ++i) {
                const std::size_t src = origin[i] * 3u;
                into[(first + i) * targets_ + t] = {deltas[src], deltas[src + 1], deltas[src + 2]};
            }
        };
        read("POSITION", kTargetPosition, positions_);
        read("NORMAL", kTargetDirection, normals_);
        read("TANGENT", kTargetDirection, tangents_);
    }
}

void DeformationBuilder::finish(MeshData& data) {
    MeshDeformation& d = data.deformation;
    const std::size_t n = data.vertices.size();
    if (vertices_ != n || (influences_ == 0 && targets_ == 0)) return;
    d.influences = influences_;
    d.joints = std::move(joints_);
    d.weights = std::move(weights_);
    d.joint_count = 0;
    for (std::size_t i = 0; i < d.joints.size(); ++i)
        if (d.weights[i] > 0.0f) d.joint_count = std::max(d.joint_count, d.joints[i] + 1);
    d.target_count = targets_;
    d.default_weights = default_weights_;
    // Vertex-major to target-major: each target's deltas contiguous, as the GPU reads them.
    auto transpose = [&](const std::vector<glm::vec3>& in, std::vector<glm::vec3>& out) {
        if (in.empty()) return;
        out.resize(in.size());
        for (std::size_t v = 0; v < n; ++v)
            for (std::uint32_t t = 0; t < targets_; ++t) out[t * n + v] = in[v * targets_ + t];
    };
    transpose(positions_, d.position_deltas);
    transpose(normals_, d.normal_deltas);
    transpose(tangents_, d.tangent_deltas);
    compute_deformation_bounds(d, data.vertices);
}

}  // namespace lucerna::gltf
