#pragma once
// One geometry on the GPU: one vertex buffer, one index buffer, one vertex array, and the material sets that split
// the index buffer into per-material ranges.
#include <cstdint>
#include <string>
#include <vector>

#include "assets/mesh_data.hpp"
#include "gl/buffer.hpp"
#include "gl/vertex_array.hpp"

namespace lucerna {

class Geometry {
public:
    explicit Geometry(const MeshData& mesh, const std::string& debug_name = "geometry");

    void bind() const;
    // Draws material set `set` with one glDrawElements over its index range; the geometry must be bound.
    void draw_set(std::size_t set) const;

    std::size_t set_count() const { return sets_.size(); }
    const std::vector<MaterialSet>& sets() const { return sets_; }
    const MaterialSet& set(std::size_t i) const { return sets_[i]; }
    std::size_t triangle_count() const { return triangle_count_; }
    std::size_t vertex_count() const { return vertex_count_; }
    const Bounds& bounds() const { return bounds_; }
    // The vertex buffer (render/mesh_deformer.cpp writes a deformed object's).
    GLuint vertex_buffer() const { return vertices_.id(); }

private:
    gl::Buffer vertices_;
    gl::Buffer indices_;
    gl::Buffer extras_;  // COLOR_0 / TEXCOORD_1 (render/geometry.cpp)
    gl::VertexArray vao_;
    std::vector<MaterialSet> sets_;
    std::size_t triangle_count_ = 0;
    std::size_t vertex_count_ = 0;
    Bounds bounds_;
};

}  // namespace lucerna
