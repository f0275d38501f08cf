#include "assets/mesh_deformation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "assets/mesh_data.hpp"

namespace lucerna {

namespace {

glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

void grow(Bounds& b, const glm::vec3& p, bool& empty) {
    if (empty) {
        b.min = b.max = p;
        empty = false;
        return;
    }
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
}

// The skin matrix of vertex `v` and its normal matrix: the weighted sums of its joints' (identity where it has no
// weight). `normals` holds each joint's normal matrix.
void skin_matrices(const MeshDeformation& d, const DeformationPose& pose, const std::vector<glm::mat3>& normals,
                   std::size_t v, glm::mat4& m, glm::mat3& n) {
    m = glm::mat4(0.0f);
    n = glm::mat3(0.0f);
    float total = 0.0f;
    for (std::uint32_t k = 0; k < d.influences; ++k) {
        const float w = d.weights[v * d.influences + k];
        if (w == 0.0f) continue;
        const std::uint32_t j = d.joints[v * d.influences + k];
        const bool known = j < pose.joint_matrices.size();
        m += w * (known ? pose.joint_matrices[j] : glm::mat4(1.0f));
        n += w * (known ? normals[j] : glm::mat3(1.0f));
        total += w;
    }
    if (total <= 0.0f) m = glm::mat4(1.0f), n = glm::mat3(1.0f);
}

}  // namespace

glm::mat3 joint_normal_matrix(const glm::mat4& matrix) {
    const glm::mat3 m(matrix);
    const float det = glm::determinant(m);
    if (std::abs(det) > 1e-12f && std::isfinite(det)) return glm::transpose(glm::inverse(m));
    glm::mat3 c(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
    return det < 0.0f ? -c : c;
}

void compute_deformation_bounds(MeshDeformation& d, std::span<const Vertex> rest) {
    const std::size_t n = rest.size();
    const float inf = std::numeric_limits<float>::infinity();
    d.joint_bounds.assign(d.joint_count, Bounds{glm::vec3(inf), glm::vec3(-inf)});  // empty until a vertex lands
    d.unweighted_vertices = false;
    for (std::size_t v = 0; v < n && d.skinned(); ++v) {
        float total = 0.0f;
        for (std::uint32_t k = 0; k < d.influences; ++k) {
            const std::uint32_t j = d.joints[v * d.influences + k];
            const float w = d.weights[v * d.influences + k];
            total += w;
            if (w != 0.0f && j < d.joint_count) {
                d.joint_bounds[j].min = glm::min(d.joint_bounds[j].min, rest[v].position);
                d.joint_bounds[j].max = glm::max(d.joint_bounds[j].max, rest[v].position);
            }
        }
        if (total <= 0.0f) d.unweighted_vertices = true;
    }
    d.target_bounds.assign(d.target_count, Bounds{});
    for (std::uint32_t t = 0; t < d.target_count; ++t) {
        bool empty = true;
        for (std::size_t v = 0; v < n; ++v) grow(d.target_bounds[t], d.position_deltas[t * n + v], empty);
    }
}

std::vector<Vertex> deform_vertices(std::span<const Vertex> rest, const MeshDeformation& d,
                                    const DeformationPose& pose) {
    std::vector<Vertex> out(rest.begin(), rest.end());
    const std::size_t n = rest.size();
    for (std::uint32_t t = 0; t < d.target_count; ++t) {
        const float w = t < pose.weights.size() ? pose.weights[t] : 0.0f;
        if (w == 0.0f) continue;
        for (std::size_t v = 0; v < n; ++v) {
            out[v].position += w * d.position_deltas[t * n + v];
            if (!d.normal_deltas.empty()) out[v].normal += w * d.normal_deltas[t * n + v];
            if (!d.tangent_deltas.empty()) out[v].tangent += glm::vec4(w * d.tangent_deltas[t * n + v], 0.0f);
        }
    }
    std::vector<glm::mat3> normals;
    for (const glm::mat4& j : pose.joint_matrices) normals.push_back(joint_normal_matrix(j));
    for (std::size_t v = 0; v < n; ++v) {
        Vertex& o = out[v];
        glm::vec3 normal = o.normal, tangent = glm::vec3(o.tangent);
        if (d.skinned()) {
            glm::mat4 m;
            glm::mat3 nm;
            skin_matrices(d, pose, normals, v, m, nm);
            o.position = glm::vec3(m * glm::vec4(o.position, 1.0f));
            normal = nm * normal;
            tangent = glm::mat3(m) * tangent;
        }
        o.normal = safe_normalize(normal, rest[v].normal);
        o.tangent = glm::vec4(safe_normalize(tangent, glm::vec3(rest[v].tangent)), rest[v].tangent.w);
    }
    return out;
}

Bounds deformed_bounds(const Bounds& rest_bounds, const MeshDeformation& d, const DeformationPose& pose) {
    // How far the morph targets can move any vertex, per axis (each target's box scaled by its weight).
    glm::vec3 lo(0.0f), hi(0.0f);
    for (std::uint32_t t = 0; t < d.target_count && t < d.target_bounds.size(); ++t) {
        const float w = t < pose.weights.size() ? pose.weights[t] : 0.0f;
        lo += glm::min(w * d.target_bounds[t].min, w * d.target_bounds[t].max);
        hi += glm::max(w * d.target_bounds[t].min, w * d.target_bounds[t].max);
    }
    if (!d.skinned()) return Bounds{rest_bounds.min + lo, rest_bounds.max + hi};
    // A vertex's skin matrix is a convex blend of its joints' matrices, so its position lies in the convex hull of
    // its position under each of them: the union of every joint's box, transformed, holds it.
    Bounds out;
    bool empty = true;
    if (d.unweighted_vertices) {  // vertices without weights stay where they are (morphed)
        grow(out, rest_bounds.min + lo, empty);
        grow(out, rest_bounds.max + hi, empty);
    }
    for (std::uint32_t j = 0; j < d.joint_count && j < d.joint_bounds.size(); ++j) {
        const Bounds& b = d.joint_bounds[j];
        if (b.min.x > b.max.x) continue;
        const glm::mat4 m = j < pose.joint_matrices.size() ? pose.joint_matrices[j] : glm::mat4(1.0f);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? b.max.x + hi.x : b.min.x + lo.x, (c & 2) ? b.max.y + hi.y : b.min.y + lo.y,
                                   (c & 4) ? b.max.z + hi.z : b.min.z + lo.z);
            grow(out, glm::vec3(m * glm::vec4(corner, 1.0f)), empty);
        }
    }
    return empty ? rest_bounds : out;
}

}  // namespace lucerna
