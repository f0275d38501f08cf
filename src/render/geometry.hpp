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
    // Draws every triangle with one glDrawElements (ignores the sets).
    void render() const;
    // Draws material set `set` with one glDrawElements; the geometry must be bound.
    void render(std::size_t set) const;

    std::size_t set_count() const { return material_sets_.size(); }
    const std::vector<std::uint32_t>& material_sets() const { return material_sets_; }
    const std::vector<std::uint32_t>& material_set_ids() const { return material_set_ids_; }
    std::uint32_t set_first_triangle(std::size_t set) const { return set == 0 ? 0 : material_sets_[set - 1]; }
    std::uint32_t set_triangle_count(std::size_t set) const { return material_sets_[set] - set_first_triangle(set); }
    std::size_t triangle_count() const { return triangle_count_; }
    std::size_t vertex_count() const { return vertex_count_; }
    const Bounds& bounds() const { return bounds_; }

private:
    gl::Buffer vertices_;
    gl::Buffer indices_;
    gl::VertexArray vao_;
    std::vector<std::uint32_t> material_sets_;
    std::vector<std::uint32_t> material_set_ids_;
    std::size_t triangle_count_ = 0;
    std::size_t vertex_count_ = 0;
    Bounds bounds_;
};

}  // namespace lucerna
