#pragma once
// MikkTSpace tangents (Morten Mikkelsen's algorithm, as used by Blender, Substance and the glTF sample models): our
// own implementation of the published method. Vertices are welded by exact position/normal/UV; per triangle the UV
// derivative directions are computed; around each welded vertex, triangles connected through shared edges with the
// same UV orientation form a group; a group's tangent is the angle-weighted average of its triangles' tangents
// projected into the vertex normal's plane, and its sign (w) is +1 where the UV mapping preserves orientation.
// Bitangent = w * cross(N, T), pointing along +v of the UVs given (our UVs are v-up).
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "assets/mesh_data.hpp"

namespace lucerna {

// One tangent (xyz unit, w = +-1) per index in indices[first, first + count) (per triangle corner).
std::vector<glm::vec4> mikktspace_corner_tangents(const std::vector<Vertex>& vertices,
                                                  const std::vector<std::uint32_t>& indices, std::size_t first,
                                                  std::size_t count);

// Writes MikkTSpace tangents into the vertices used by indices[first, first + count). A vertex whose corners get
// different tangents (a vertex shared by triangles of opposite UV orientation, say) is split: copies are appended
// and those indices rewritten. Returns the number of vertices added. `origin` (when given, one entry per vertex)
// grows with the copies: a copy's entry is its original's (what a loader's per-vertex data is looked up by).
std::size_t apply_mikktspace_tangents(std::vector<Vertex>& vertices, std::vector<std::uint32_t>& indices,
                                      std::size_t first, std::size_t count,
                                      std::vector<std::uint32_t>* origin = nullptr);

// The whole mesh (the OBJ path's `--tangents mikktspace`): sets has_tangents; returns vertices added.
std::size_t compute_mikktspace_tangents(MeshData& mesh);

}  // namespace lucerna
