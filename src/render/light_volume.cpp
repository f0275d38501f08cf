#include "render/light_volume.hpp"

#include <algorithm>
#include <array>
#include <glm/glm.hpp>
#include <map>
#include <span>
#include <vector>

namespace lucerna {

namespace {
struct Icosphere {
    std::vector<glm::vec3> vertices;
    std::vector<std::uint32_t> indices;
};

// An icosahedron subdivided `levels` times, vertices on the unit sphere, faces wound counter-clockwise outside.
Icosphere make_icosphere(int levels) {
    const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
    Icosphere s;
    for (glm::vec3 v : {glm::vec3(-1, t, 0), glm::vec3(1, t, 0), glm::vec3(-1, -t, 0), glm::vec3(1, -t, 0),
                        glm::vec3(0, -1, t), glm::vec3(0, 1, t), glm::vec3(0, -1, -t), glm::vec3(0, 1, -t),
                        glm::vec3(t, 0, -1), glm::vec3(t, 0, 1), glm::vec3(-t, 0, -1), glm::vec3(-t, 0, 1)})
        s.vertices.push_back(glm::normalize(v));
    s.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,  11, 10, 2,  10, 7, 6, 7, 1, 8,
                 3, 9,  4, 3, 4, 2, 3, 2, 6, 3, 6, 8,  3, 8,  9,  4, 9, 5, 2, 4,  11, 6,  2,  10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = midpoints.find(key);
            if (it != midpoints.end()) return it->second;
            s.vertices.push_back(glm::normalize(s.vertices[a] + s.vertices[b]));
            return midpoints[key] = std::uint32_t(s.vertices.size() - 1);
        };
        std::vector<std::uint32_t> next;
        for (std::size_t i = 0; i < s.indices.size(); i += 3) {
            const std::uint32_t a = s.indices[i], b = s.indices[i + 1], c = s.indices[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        s.indices = std::move(next);
    }
    // Wind every face counter-clockwise seen from outside, so culling front faces leaves the far side.
    for (std::size_t i = 0; i < s.indices.size(); i += 3) {
        const glm::vec3 a = s.vertices[s.indices[i]], b = s.vertices[s.indices[i + 1]],
                        c = s.vertices[s.indices[i + 2]];
        if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0f) std::swap(s.indices[i + 1], s.indices[i + 2]);
    }
    return s;
}
}  // namespace

LightVolumeMesh::LightVolumeMesh() {
    const Icosphere sphere = make_icosphere(1);
    // The faces' planes come closest to the centre: the smallest plane distance is the inradius.
    float inradius = 1.0f;
    for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
        const glm::vec3 a = sphere.vertices[sphere.indices[i]], b = sphere.vertices[sphere.indices[i + 1]],
                        c = sphere.vertices[sphere.indices[i + 2]];
        inradius = std::min(inradius, std::abs(glm::dot(glm::normalize(glm::cross(b - a, c - a)), a)));
    }
    enclosing_scale_ = 1.0f / inradius;
    index_count_ = int(sphere.indices.size());
    vertices_ = gl::Buffer::from(std::span(sphere.vertices), 0, "light volume vertices");
    indices_ = gl::Buffer::from(std::span(sphere.indices), 0, "light volume indices");
    vao_ = gl::VertexArray::create("light volume");
    glVertexArrayVertexBuffer(vao_.id(), 0, vertices_.id(), 0, sizeof(glm::vec3));
    glVertexArrayElementBuffer(vao_.id(), indices_.id());
    glEnableVertexArrayAttrib(vao_.id(), 0);
    glVertexArrayAttribFormat(vao_.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_.id(), 0, 0);
}

void LightVolumeMesh::draw_instances(int count) const {
    if (count <= 0) return;
    glBindVertexArray(vao_.id());
    glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, count);
}

}  // namespace lucerna
