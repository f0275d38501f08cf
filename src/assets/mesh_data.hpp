#pragma once
// CPU-side geometry of one mesh: one vertex array and one index array; triangles are grouped so that each material's
// triangles are contiguous. Material set i draws indices [sets[i].first_index, sets[i].first_index +
// sets[i].index_count) with materials[sets[i].material]. The lecture's view of the same thing (first triangle, count,
// upper limit in triangles) is derived from it: MaterialSet::first_triangle() and friends.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "assets/mesh_deformation.hpp"
#include "assets/vertex.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

// What a set's indices describe: triangles (3 per), or glTF's points (1 per) and lines (2 per; strips and loops
// are turned into pairs on load).
enum class Primitive : std::uint32_t {
    Triangles,
    Lines,
    Points
};  // 4 bytes: MaterialSet has no padding (fuzzers compare bytes)

// One index range of a geometry drawn with one material (one draw call).
struct MaterialSet {
    std::uint32_t first_index = 0;  // into MeshData::indices
    std::uint32_t index_count = 0;  // a multiple of 3 (of 2 for lines)
    std::uint32_t material = 0;     // into MeshData::materials
    Primitive primitive = Primitive::Triangles;

    std::uint32_t first_triangle() const { return first_index / 3; }
    std::uint32_t triangle_count() const { return primitive == Primitive::Triangles ? index_count / 3 : 0; }
    std::uint32_t upper_limit() const { return (first_index + index_count) / 3; }  // the lecture's material_sets[i]
    bool operator==(const MaterialSet&) const = default;
};
static_assert(sizeof(MaterialSet) == 16,
              "no padding: loads are compared byte for byte (fuzz/, load_bench --child hash)");

struct MeshData {
    std::string source;  // file it came from ("" for generated meshes)
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // 3 per triangle
    std::vector<MaterialSet> sets;       // contiguous, in index order, covering every index
    std::vector<Material> materials;
    bool has_uvs = false;
    bool has_normals = false;     // normals came from the file (else computed)
    bool has_tangents = false;    // per-vertex tangents computed
    Bounds bounds;                // of the rest vertices
    MeshDeformation deformation;  // skin and morph targets (glTF), empty for static meshes
    // COLOR_0 and TEXCOORD_1 per vertex (glTF), or empty: one per vertex when any primitive has either (white and
    // 0 for those that do not).
    std::vector<VertexExtra> extras;
    bool has_colors = false;  // some primitive has COLOR_0
    bool has_uv1 = false;     // some primitive has TEXCOORD_1
    Diagnostics diagnostics;

    // Triangles of the closed sets (points and lines are not counted), or indices / 3 before any set is closed.
    std::size_t triangle_count() const {
        if (sets.empty()) return indices.size() / 3;
        std::size_t n = 0;
        for (const MaterialSet& s : sets) n += s.triangle_count();
        return n;
    }
    // Appends a set for the indices added since the last set ended (nothing when none were added).
    void close_set(std::uint32_t material, Primitive primitive = Primitive::Triangles);
};

// Recomputes bounds from the vertices.
void compute_bounds(MeshData& mesh);
// Per-vertex tangents with handedness (Lengyel's method, accumulated per vertex and Gram-Schmidt orthogonalised).
// Vertices whose UVs are degenerate get an arbitrary tangent perpendicular to the normal. `threads` > 1 shares the
// vertices between threads (the result is the same for any thread count).
void compute_tangents(MeshData& mesh, int threads = 1);
// Area-weighted smooth normals for all vertices (used when a file has none).
void compute_normals(MeshData& mesh);
// Same, but only vertices whose flag in `which` is non-zero get a new normal (the others keep theirs, e.g. normals
// read from a file); all triangles still contribute.
void compute_normals(MeshData& mesh, const std::vector<std::uint8_t>& which);

}  // namespace lucerna
