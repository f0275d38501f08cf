// Derived per-vertex data: bounds, smooth normals and tangent frames.
#include "assets/mesh_data.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <thread>

#include "assets/big_arrays.hpp"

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

void MeshData::close_set(std::uint32_t material, Primitive primitive) {
    const std::uint32_t first = sets.empty() ? 0 : sets.back().first_index + sets.back().index_count;
    const auto end = std::uint32_t(indices.size());
    if (end > first) sets.push_back({first, end - first, material, primitive});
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
    const ZeroedArray<glm::vec3> sum(n);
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

// dP/du and dP/dv summed per vertex, side by side (one cache line per vertex touched, not two).
struct TangentSums {
    glm::vec3 u, v;
};

// Zero-filled, faulted in before the threads start (see big_arrays.hpp: faulting it page by page from two threads
// made the tangents 2-3 times slower).
using SumArray = ZeroedArray<TangentSums>;

// Lengyel: dP/du and dP/dv of every triangle, accumulated for the vertices in [first, last) only. Each vertex sums its
// triangles in index order whatever the range, so splitting the vertices between threads changes nothing in the
// result; a triangle whose corners fall in two ranges is computed by both threads.
template <bool kAllVertices>
void accumulate_tangents(const MeshData& mesh, std::size_t first, std::size_t last, TangentSums* sums) {
    const std::size_t n = mesh.vertices.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        if (idx[0] >= n || idx[1] >= n || idx[2] >= n) continue;
        if constexpr (!kAllVertices) {
            const bool mine = (idx[0] >= first && idx[0] < last) || (idx[1] >= first && idx[1] < last) ||
                              (idx[2] >= first && idx[2] < last);
            if (!mine) continue;
        }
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
            if (!kAllVertices && (i < first || i >= last)) continue;
            sums[i].u += sdir;
            sums[i].v += tdir;
        }
    }
}

void finish_tangents(MeshData& mesh, std::size_t first, std::size_t last, const TangentSums* sums) {
    for (std::size_t i = first; i < last; ++i) {
        Vertex& v = mesh.vertices[i];
        // Loaded and computed normals are unit length already: normalise only those that are not.
        const float len2 = glm::dot(v.normal, v.normal);
        const glm::vec3 nrm = std::fabs(len2 - 1.0f) < 1e-6f ? v.normal
                              : usable(v.normal)             ? glm::normalize(v.normal)
                                                             : glm::vec3(0, 0, 1);
        // Gram-Schmidt: the part of dP/du perpendicular to the normal.
        glm::vec3 t = sums[i].u - nrm * glm::dot(nrm, sums[i].u);
        float w = 1.0f;
        if (usable(t)) {
            t = glm::normalize(t);
            // Mirrored UVs make dP/dv point against cross(N, T): record that as handedness -1.
            w = glm::dot(glm::cross(nrm, t), sums[i].v) < 0.0f ? -1.0f : 1.0f;
        } else {
            t = any_perpendicular(nrm);
        }
        v.tangent = glm::vec4(t, w);
    }
}

}  // namespace

void compute_tangents(MeshData& mesh, int threads) {
    const std::size_t n = mesh.vertices.size();
    // Threads pay off for large meshes only; each takes a range of vertices (accumulation and Gram-Schmidt).
    const auto parts = std::size_t(std::clamp<long>(threads, 1, std::max<long>(1, long(mesh.indices.size() / 600000))));
    const SumArray sums(n);
    auto work = [&](std::size_t p) {
        const std::size_t first = n * p / parts, last = n * (p + 1) / parts;
        if (parts == 1)
            accumulate_tangents<true>(mesh, first, last, sums.get());
        else
            accumulate_tangents<false>(mesh, first, last, sums.get());
        finish_tangents(mesh, first, last, sums.get());
    };
    std::vector<std::thread> pool;
    for (std::size_t p = 1; p < parts; ++p) pool.emplace_back(work, p);
    work(0);
    for (auto& t : pool) t.join();
    mesh.has_tangents = true;
}

}  // namespace lucerna
