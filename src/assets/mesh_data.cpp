// Derived per-vertex data: bounds, smooth normals and tangent frames.
#include "assets/mesh_data.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

namespace lucerna {

namespace {

bool usable(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    return std::isfinite(len2) && len2 > 1e-30f;
}

// Some unit vector perpendicular to n (n need not be unit).
glm::vec3 any_perpendicular(const glm::vec3& n) {
    const glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::cross(a, n);
    return usable(t) ? glm::normalize(t) : glm::vec3(1, 0, 0);
}

}  // namespace

void MeshData::close_set(std::uint32_t material) {
    const std::uint32_t first = sets.empty() ? 0 : sets.back().first_index + sets.back().index_count;
    const auto end = std::uint32_t(indices.size());
    if (end > first) sets.push_back({first, end - first, material});
}

void compute_bounds(MeshData& mesh) {
    if (mesh.vertices.empty()) {
        mesh.bounds = Bounds{};
        return;
    }
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    mesh.bounds = {lo, hi};
}

void compute_normals(MeshData& mesh) {
    compute_normals(mesh, std::vector<std::uint8_t>(mesh.vertices.size(), 1));
}

void compute_normals(MeshData& mesh, const std::vector<std::uint8_t>& which) {
    const std::size_t n = mesh.vertices.size();
    std::vector<glm::vec3> sum(n, glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) continue;
        const glm::vec3& p0 = mesh.vertices[i0].position;
        // The cross product's length is twice the area: summing it weights each face by its area.
        const glm::vec3 face = glm::cross(mesh.vertices[i1].position - p0, mesh.vertices[i2].position - p0);
        if (!std::isfinite(face.x + face.y + face.z)) continue;
        sum[i0] += face;
        sum[i1] += face;
        sum[i2] += face;
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (i >= which.size() || !which[i]) continue;
        mesh.vertices[i].normal = usable(sum[i]) ? glm::normalize(sum[i]) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

namespace {

// Lengyel: dP/du and dP/dv of triangles [first, last), accumulated per vertex.
void accumulate_tangents(const MeshData& mesh, std::size_t first, std::size_t last, glm::vec3* tan_u,
                         glm::vec3* tan_v) {
    const std::size_t n = mesh.vertices.size();
    for (std::size_t t = first * 3; t < last * 3; t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        if (idx[0] >= n || idx[1] >= n || idx[2] >= n) continue;
        const Vertex& a = mesh.vertices[idx[0]];
        const Vertex& b = mesh.vertices[idx[1]];
        const Vertex& c = mesh.vertices[idx[2]];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!std::isfinite(det) || std::fabs(det) < 1e-20f) continue;  // degenerate UVs: no information
        // Solve [e1 e2] = [dP/du dP/dv] * [d1 d2] for the two partial derivatives.
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
        if (!std::isfinite(sdir.x + sdir.y + sdir.z + tdir.x + tdir.y + tdir.z)) continue;
        for (std::uint32_t i : idx) {
            tan_u[i] += sdir;
            tan_v[i] += tdir;
        }
    }
}

void finish_tangents(MeshData& mesh, std::size_t first, std::size_t last, const glm::vec3* tan_u,
                     const glm::vec3* tan_v) {
    for (std::size_t i = first; i < last; ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::vec3 nrm = usable(v.normal) ? glm::normalize(v.normal) : glm::vec3(0, 0, 1);
        // Gram-Schmidt: the part of dP/du perpendicular to the normal.
        glm::vec3 t = tan_u[i] - nrm * glm::dot(nrm, tan_u[i]);
        float w = 1.0f;
        if (usable(t)) {
            t = glm::normalize(t);
            // Mirrored UVs make dP/dv point against cross(N, T): record that as handedness -1.
            w = glm::dot(glm::cross(nrm, t), tan_v[i]) < 0.0f ? -1.0f : 1.0f;
        } else {
            t = any_perpendicular(nrm);
        }
        v.tangent = glm::vec4(t, w);
    }
}

}  // namespace

void compute_tangents(MeshData& mesh, int threads) {
    const std::size_t n = mesh.vertices.size();
    const std::size_t triangles = mesh.indices.size() / 3;
    // Large meshes are split in two halves whatever `threads` is, so the sums (and the result) do not depend on it;
    // threads only decide whether the halves run at the same time.
    const std::size_t parts = triangles >= 200000 ? 2 : 1;
    const bool parallel = threads > 1 && parts > 1;
    std::vector<std::vector<glm::vec3>> tan_u(parts, std::vector<glm::vec3>(n, glm::vec3(0.0f)));
    std::vector<std::vector<glm::vec3>> tan_v(parts, std::vector<glm::vec3>(n, glm::vec3(0.0f)));
    std::vector<std::thread> pool;
    for (std::size_t p = 1; p < parts; ++p) {
        if (parallel)
            pool.emplace_back(accumulate_tangents, std::cref(mesh), triangles * p / parts, triangles * (p + 1) / parts,
                              tan_u[p].data(), tan_v[p].data());
        else
            accumulate_tangents(mesh, triangles * p / parts, triangles * (p + 1) / parts, tan_u[p].data(),
                                tan_v[p].data());
    }
    accumulate_tangents(mesh, 0, triangles / parts, tan_u[0].data(), tan_v[0].data());
    for (auto& t : pool) t.join();
    pool.clear();
    for (std::size_t p = 1; p < parts; ++p)
        for (std::size_t i = 0; i < n; ++i) {
            tan_u[0][i] += tan_u[p][i];
            tan_v[0][i] += tan_v[p][i];
        }
    for (std::size_t p = 1; p < parts; ++p) {
        if (parallel)
            pool.emplace_back(finish_tangents, std::ref(mesh), n * p / parts, n * (p + 1) / parts, tan_u[0].data(),
                              tan_v[0].data());
        else
            finish_tangents(mesh, n * p / parts, n * (p + 1) / parts, tan_u[0].data(), tan_v[0].data());
    }
    finish_tangents(mesh, 0, n / parts, tan_u[0].data(), tan_v[0].data());
    for (auto& t : pool) t.join();
    mesh.has_tangents = true;
}

}  // namespace lucerna
