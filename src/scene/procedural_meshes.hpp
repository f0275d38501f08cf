#pragma once
// Meshes generated in code, for the demo scene, scene files ("mesh": "cube") and tests. All have normals, UVs
// (v up, as OBJ) and tangents, and one material set per material they are given.
#include "assets/mesh_data.hpp"

namespace lucerna {

// A plane in XY facing +Z, centred at the origin, UVs 0..1 over it.
MeshData make_plane(float width, float height, const Material& material = {});
// A unit-UV cube (each face 0..1) of edge `size`.
MeshData make_cube(float size, const Material& material = {});
// A UV sphere; with several materials, latitude bands take them in turn (one material set each).
MeshData make_sphere(float radius, int segments, int rings, const std::vector<Material>& materials = {Material{}});
// A quad in XY facing +Z whose left half uses materials[0] and right half materials[1] (two material sets).
MeshData make_two_material_quad(float size, const Material& left, const Material& right);

// Appends `other` (transformed by `transform`) to `mesh`, keeping one vertex and one index array; sets of the same
// material are merged so the result is still grouped by material.
void append_mesh(MeshData& mesh, const MeshData& other, const glm::mat4& transform);

}  // namespace lucerna
