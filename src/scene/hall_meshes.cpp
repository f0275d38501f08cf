#include "scene/hall_meshes.hpp"

#include <glm/gtc/constants.hpp>

namespace lucerna {

namespace {

struct Triangles {
    MeshData mesh;
    std::uint32_t vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
        mesh.vertices.push_back({p, n, uv, glm::vec4(1, 0, 0, 1)});
        return std::uint32_t(mesh.vertices.size() - 1);
    }
    // a b c d counter-clockwise seen from the side the normals face.
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
    MeshData finish() {
        mesh.close_set(0);
        mesh.materials = {Material{}};
        mesh.has_uvs = mesh.has_normals = true;
        compute_bounds(mesh);
        return std::move(mesh);
    }
};

}  // namespace

MeshData make_cylinder(float radius, float height, int segments) {
    Triangles t;
    for (int s = 0; s <= segments; ++s) {
        const float u = float(s) / float(segments), phi = u * glm::two_pi<float>();
        const glm::vec3 n(std::sin(phi), 0.0f, std::cos(phi));
        t.vertex(n * radius, n, {u, 0.0f});
        t.vertex(n * radius + glm::vec3(0, height, 0), n, {u, 1.0f});
    }
    for (int s = 0; s < segments; ++s) {
        const auto i = std::uint32_t(2 * s);
        t.quad(i, i + 2, i + 3, i + 1);
    }
    return t.finish();
}

MeshData make_arch(float inner, float outer, float depth, int segments) {
    Triangles t;
    const float h = depth * 0.5f, span = 2.0f * outer;
    auto ring_point = [](float r, float angle) { return glm::vec3(std::cos(angle) * r, std::sin(angle) * r, 0.0f); };
    auto face_uv = [&](glm::vec3 p) { return glm::vec2((p.x + outer) / span, p.y / span); };
    for (int s = 0; s < segments; ++s) {
        const float a0 = glm::pi<float>() * float(s) / float(segments);
        const float a1 = glm::pi<float>() * float(s + 1) / float(segments);
        const glm::vec3 i0 = ring_point(inner, a0), i1 = ring_point(inner, a1);
        const glm::vec3 o0 = ring_point(outer, a0), o1 = ring_point(outer, a1);
        const glm::vec3 front(0, 0, h), back(0, 0, -h);
        // Front (+z) and back (-z) faces.
        t.quad(t.vertex(i0 + front, {0, 0, 1}, face_uv(i0)), t.vertex(o0 + front, {0, 0, 1}, face_uv(o0)),
               t.vertex(o1 + front, {0, 0, 1}, face_uv(o1)), t.vertex(i1 + front, {0, 0, 1}, face_uv(i1)));
        t.quad(t.vertex(i1 + back, {0, 0, -1}, face_uv(i1)), t.vertex(o1 + back, {0, 0, -1}, face_uv(o1)),
               t.vertex(o0 + back, {0, 0, -1}, face_uv(o0)), t.vertex(i0 + back, {0, 0, -1}, face_uv(i0)));
        // Intrados (normals towards the centre) and extrados (outwards); u along the arc, v across the depth.
        const float u0 = float(s) / float(segments), u1 = float(s + 1) / float(segments);
        const glm::vec3 n0 = glm::normalize(o0), n1 = glm::normalize(o1);
        t.quad(t.vertex(i0 + front, -n0, {u0, 1}), t.vertex(i1 + front, -n1, {u1, 1}),
               t.vertex(i1 + back, -n1, {u1, 0}), t.vertex(i0 + back, -n0, {u0, 0}));
        t.quad(t.vertex(o0 + back, n0, {u0, 0}), t.vertex(o1 + back, n1, {u1, 0}), t.vertex(o1 + front, n1, {u1, 1}),
               t.vertex(o0 + front, n0, {u0, 1}));
    }
    return t.finish();
}

PieceBuilder::PieceBuilder(std::vector<Material> materials)
    : materials_(std::move(materials)), indices_(materials_.size()) {}

void PieceBuilder::add(const MeshData& piece, const glm::mat4& transform, std::uint32_t material, glm::vec2 uv_scale) {
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    const auto base = std::uint32_t(vertices_.size());
    for (Vertex v : piece.vertices) {
        v.position = glm::vec3(transform * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normal_matrix * v.normal);
        v.uv *= uv_scale;
        vertices_.push_back(v);
    }
    std::vector<std::uint32_t>& out = indices_.at(material);
    for (std::uint32_t i : piece.indices) out.push_back(base + i);
}

MeshData PieceBuilder::finish() {
    MeshData mesh;
    mesh.vertices = std::move(vertices_);
    for (std::size_t m = 0; m < materials_.size(); ++m) {
        if (indices_[m].empty()) continue;
        mesh.indices.insert(mesh.indices.end(), indices_[m].begin(), indices_[m].end());
        mesh.materials.push_back(materials_[m]);
        mesh.close_set(std::uint32_t(mesh.materials.size() - 1));
    }
    mesh.has_uvs = mesh.has_normals = true;
    compute_bounds(mesh);
    compute_tangents(mesh);
    return mesh;
}

}  // namespace lucerna
