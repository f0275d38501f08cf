#pragma once
// CPU-side geometry of one OBJ: one vertex array and one index array; triangles are grouped so that each material's
// triangles are contiguous. Material set i covers triangles [material_sets[i-1], material_sets[i]) (from 0 for i = 0)
// and uses materials[material_set_ids[i]].
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz tangent, w handedness (+1/-1): B = w * cross(N, T)
};
static_assert(sizeof(Vertex) == 48, "Vertex layout is shared with the vertex shader");

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
    float radius() const { return glm::length(size()) * 0.5f; }
};

struct MaterialSetInfo {
    std::uint32_t material = 0;  // index into materials
    std::uint32_t first_triangle = 0;
    std::uint32_t triangle_count = 0;
    std::uint32_t upper_limit = 0;  // first_triangle + triangle_count
};

struct MeshData {
    std::string source;  // file it came from ("" for generated meshes)
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;           // 3 per triangle
    std::vector<std::uint32_t> material_sets;     // upper limit per set, in triangles
    std::vector<std::uint32_t> material_set_ids;  // material index per set
    std::vector<Material> materials;
    bool has_uvs = false;
    bool has_normals = false;   // normals came from the file (else computed)
    bool has_tangents = false;  // per-vertex tangents computed
    Bounds bounds;
    Diagnostics diagnostics;

    std::size_t triangle_count() const { return indices.size() / 3; }
    std::vector<MaterialSetInfo> set_infos() const;
};

// Recomputes bounds from the vertices.
void compute_bounds(MeshData& mesh);
// Per-vertex tangents with handedness (Lengyel's method, accumulated per vertex and Gram-Schmidt orthogonalised).
// Vertices whose UVs are degenerate get an arbitrary tangent perpendicular to the normal.
void compute_tangents(MeshData& mesh);
// Area-weighted smooth normals for all vertices (used when a file has none).
void compute_normals(MeshData& mesh);
// Same, but only vertices whose flag in `which` is non-zero get a new normal (the others keep theirs, e.g. normals
// read from a file); all triangles still contribute.
void compute_normals(MeshData& mesh, const std::vector<std::uint8_t>& which);

}  // namespace lucerna
