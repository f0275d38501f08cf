#include "render/geometry.hpp"

#include <cstddef>
#include <span>

namespace lucerna {

Geometry::Geometry(const MeshData& mesh, const std::string& debug_name)
    : sets_(mesh.sets),
      triangle_count_(mesh.triangle_count()),
      vertex_count_(mesh.vertices.size()),
      bounds_(mesh.bounds) {
    const std::string vb_name = debug_name + " vertices", ib_name = debug_name + " indices";
    vertices_ = gl::Buffer::from(std::span(mesh.vertices), 0, vb_name.c_str());
    indices_ = gl::Buffer::from(std::span(mesh.indices), 0, ib_name.c_str());
    vao_ = gl::VertexArray::create(debug_name.c_str());
    const GLuint vao = vao_.id();
    glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, indices_.id());
    auto attribute = [vao](GLuint index, GLint size, std::size_t offset, GLuint binding = 0) {
        glEnableVertexArrayAttrib(vao, index);
        glVertexArrayAttribFormat(vao, index, size, GL_FLOAT, GL_FALSE, GLuint(offset));
        glVertexArrayAttribBinding(vao, index, binding);
    };
    attribute(0, 3, offsetof(Vertex, position));
    attribute(1, 3, offsetof(Vertex, normal));
    attribute(2, 2, offsetof(Vertex, uv));
    attribute(3, 4, offsetof(Vertex, tangent));
    // Stream 1: COLOR_0 and TEXCOORD_1 per vertex where the mesh has them, else one white, zero-uv element read by
    // every vertex (stride 0), so the shaders need no variant.
    const bool extras = mesh.extras.size() == mesh.vertices.size() && !mesh.extras.empty();
    const std::string xb_name = debug_name + (extras ? " colours, uv1" : " default colour");
    const VertexExtra fallback{};
    extras_ = extras ? gl::Buffer::from(std::span(mesh.extras), 0, xb_name.c_str())
                     : gl::Buffer(sizeof fallback, &fallback, 0, xb_name.c_str());
    glVertexArrayVertexBuffer(vao, 1, extras_.id(), 0, extras ? GLsizei(sizeof(VertexExtra)) : 0);
    attribute(4, 4, offsetof(VertexExtra, color), 1);
    attribute(5, 2, offsetof(VertexExtra, uv1), 1);
    // A geometry without sets is drawn whole as one set with material 0.
    if (sets_.empty() && !mesh.indices.empty()) sets_.push_back({0, std::uint32_t(mesh.indices.size()), 0});
}

void Geometry::bind() const {
    glBindVertexArray(vao_.id());
}

void Geometry::draw_set(std::size_t set) const {
    const MaterialSet& s = sets_[set];
    const GLenum mode = s.primitive == Primitive::Points  ? GL_POINTS
                        : s.primitive == Primitive::Lines ? GL_LINES
                                                          : GL_TRIANGLES;
    glDrawElements(mode, GLsizei(s.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::size_t(s.first_index) * sizeof(GLuint)));
}

}  // namespace lucerna
