#pragma once
// Turns merged OBJ geometry into one indexed vertex array: faces checked against the element counts (bad vertex
// index: face dropped; bad vt / vn index: no uv / computed normal), triangulated, their corners de-duplicated on
// (v, vt, vn) and the smoothing state, triangles grouped by material in order of first use, normals computed where
// the file has none (flat outside smoothing groups, smooth within a group across shared positions), then tangents and
// bounds.
#include <map>
#include <string>
#include <vector>

#include "assets/mesh_data.hpp"
#include "assets/obj_merge.hpp"

namespace lucerna::obj {

struct MaterialLibrary {
    std::vector<Material> materials;
    std::map<std::string, int> ids;  // first token of the name (what usemtl reads) -> index
};

// Fills everything in `mesh` but `source`; appends to mesh.diagnostics. Throws lucerna::Error when no triangle is
// left or the mesh does not fit 32-bit indices. `threads` (>= 1) may share the tangent computation. `geometry` is
// emptied once the mesh is built (its memory is freed before the tangents are computed).
void build_mesh(Geometry& geometry, MaterialLibrary library, bool compute_tangents, int threads,
                const std::string& name, MeshData& mesh);

}  // namespace lucerna::obj
