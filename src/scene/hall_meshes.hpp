#pragma once
// Mesh pieces for the colonnade hall (scene/hall_scene.hpp) and a builder that places many pieces into one
// MeshData with one material set per material. Normals, UVs (v up) and, after finish(), tangents.
#include <string>
#include <vector>

#include "assets/mesh_data.hpp"

namespace lucerna {

// The side of a cylinder of `radius` from y = 0 to y = height (no caps); u around, v up, both 0..1.
MeshData make_cylinder(float radius, float height, int segments);
// A semicircular arch in the XY plane (centre at the origin, springing at y = 0, from x = -outer to outer), between
// radii inner and outer, `depth` thick along z (centred): front and back faces, intrados and extrados.
MeshData make_arch(float inner, float outer, float depth, int segments);

class PieceBuilder {
public:
    explicit PieceBuilder(std::vector<Material> materials);
    // Adds `piece`'s triangles (its own sets ignored) with material `material`, transformed, UVs multiplied by
    // `uv_scale` (so one material keeps one texel density over pieces of different sizes).
    void add(const MeshData& piece, const glm::mat4& transform, std::uint32_t material, glm::vec2 uv_scale = {1, 1});
    // The mesh: sets in material order, unused materials dropped, bounds and tangents computed.
    MeshData finish();

private:
    std::vector<Material> materials_;
    std::vector<Vertex> vertices_;
    std::vector<std::vector<std::uint32_t>> indices_;  // per material
};

}  // namespace lucerna
