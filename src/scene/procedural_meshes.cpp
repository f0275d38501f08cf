#include "scene/procedural_meshes.hpp"

#include <algorithm>
#include <glm/gtc/constants.hpp>
#include <map>

namespace lucerna {

namespace {

// Builds a MeshData from per-set triangle lists: the sets are in material order, so they are contiguous.
struct Builder {
    MeshData mesh;
    std::vector<std::vector<std::uint32_t>> set_indices;

    explicit Builder(std::vector<Material> materials) {
        mesh.materials = std::move(materials);
        set_indices.resize(mesh.materials.size());
    }
    std::uint32_t vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
        mesh.vertices.push_back({p, n, uv, glm::vec4(1, 0, 0, 1)});
        return std::uint32_t(mesh.vertices.size() - 1);
    }
    void triangle(std::size_t set, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        set_indices[set].insert(set_indices[set].end(), {a, b, c});
    }
    void quad(std::size_t set, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        triangle(set, a, b, c);
        triangle(set, a, c, d);
    }
    MeshData finish() {
        for (std::size_t s = 0; s < set_indices.size(); ++s) {
            mesh.indices.insert(mesh.indices.end(), set_indices[s].begin(), set_indices[s].end());
            mesh.close_set(std::uint32_t(s));
        }
        mesh.has_uvs = mesh.has_normals = true;
        compute_bounds(mesh);
        compute_tangents(mesh);
        return std::move(mesh);
    }
};

}  // namespace

MeshData make_plane(float width, float height, const Material& material) {
    Builder b({material});
    const float hx = width * 0.5f, hy = height * 0.5f;
    const glm::vec3 n(0, 0, 1);
    auto v0 = b.vertex({-hx, -hy, 0}, n, {0, 0});
    auto v1 = b.vertex({hx, -hy, 0}, n, {1, 0});
    auto v2 = b.vertex({hx, hy, 0}, n, {1, 1});
    auto v3 = b.vertex({-hx, hy, 0}, n, {0, 1});
    b.quad(0, v0, v1, v2, v3);
    return b.finish();
}

MeshData make_cube(float size, const Material& material) {
    Builder b({material});
    const float h = size * 0.5f;
    // Each face: normal, and the in-plane axes u (right) and v (up) as seen from outside.
    const glm::vec3 faces[6][3] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                                   {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                   {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    for (const auto& f : faces) {
        const glm::vec3 n = f[0], u = f[1], v = f[2];
        auto a = b.vertex((n - u - v) * h, n, {0, 0});
        auto c = b.vertex((n + u - v) * h, n, {1, 0});
        auto d = b.vertex((n + u + v) * h, n, {1, 1});
        auto e = b.vertex((n - u + v) * h, n, {0, 1});
        b.quad(0, a, c, d, e);
    }
    return b.finish();
}

MeshData make_sphere(float radius, int segments, int rings, const std::vector<Material>& materials) {
    Builder b(materials.empty() ? std::vector<Material>{Material{}} : materials);
    const std::size_t bands = b.mesh.materials.size();
    for (int r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float theta = v * glm::pi<float>();
        for (int s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments);
            const float phi = u * glm::two_pi<float>();
            glm::vec3 n(std::sin(theta) * std::sin(phi), -std::cos(theta), std::sin(theta) * std::cos(phi));
            b.vertex(n * radius, n, {u, v});
        }
    }
    const int row = segments + 1;
    for (int r = 0; r < rings; ++r) {
        const std::size_t set = std::min<std::size_t>(bands - 1, std::size_t(r) * bands / std::size_t(rings));
        for (int s = 0; s < segments; ++s) {
            auto i0 = std::uint32_t(r * row + s), i1 = i0 + 1, i2 = i0 + std::uint32_t(row) + 1,
                 i3 = i0 + std::uint32_t(row);
            if (r != 0) b.triangle(set, i0, i1, i2);
            if (r != rings - 1) b.triangle(set, i0, i2, i3);
        }
    }
    return b.finish();
}

MeshData make_two_material_quad(float size, const Material& left, const Material& right) {
    Builder b({left, right});
    const float h = size * 0.5f;
    const glm::vec3 n(0, 0, 1);
    auto a = b.vertex({-h, -h, 0}, n, {0, 0});
    auto m0 = b.vertex({0, -h, 0}, n, {0.5f, 0});
    auto m1 = b.vertex({0, h, 0}, n, {0.5f, 1});
    auto d = b.vertex({-h, h, 0}, n, {0, 1});
    auto c = b.vertex({h, -h, 0}, n, {1, 0});
    auto e = b.vertex({h, h, 0}, n, {1, 1});
    b.quad(0, a, m0, m1, d);
    b.quad(1, m0, c, e, m1);
    return b.finish();
}

void append_mesh(MeshData& mesh, const MeshData& other, const glm::mat4& transform) {
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    const bool was_empty = mesh.vertices.empty();
    const auto base = std::uint32_t(mesh.vertices.size());
    for (Vertex v : other.vertices) {
        v.position = glm::vec3(transform * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normal_matrix * v.normal);
        v.tangent = glm::vec4(glm::normalize(glm::mat3(transform) * glm::vec3(v.tangent)), v.tangent.w);
        mesh.vertices.push_back(v);
    }
    // Regroup all triangles by material: existing sets first, then the new mesh's materials appended.
    std::map<std::uint32_t, std::vector<std::uint32_t>> by_material;
    auto collect = [&](const MeshData& m, std::uint32_t vertex_base, std::uint32_t material_base) {
        for (const MaterialSet& set : m.sets) {
            auto& out = by_material[material_base + set.material];
            for (std::size_t i = set.first_index; i < std::size_t(set.first_index) + set.index_count; ++i)
                out.push_back(m.indices[i] + vertex_base);
        }
    };
    MeshData old = mesh;  // indices/sets of the first part
    const auto material_base = std::uint32_t(mesh.materials.size());
    collect(old, 0, 0);
    collect(other, base, material_base);
    mesh.materials.insert(mesh.materials.end(), other.materials.begin(), other.materials.end());
    mesh.indices.clear();
    mesh.sets.clear();
    for (auto& [material, indices] : by_material) {
        mesh.indices.insert(mesh.indices.end(), indices.begin(), indices.end());
        mesh.close_set(material);
    }
    mesh.has_uvs = other.has_uvs && (was_empty || mesh.has_uvs);
    mesh.has_normals = other.has_normals && (was_empty || mesh.has_normals);
    mesh.has_tangents = other.has_tangents && (was_empty || mesh.has_tangents);
    compute_bounds(mesh);
}

}  // namespace lucerna
