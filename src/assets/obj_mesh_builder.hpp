#pragma once
// Turns tinyobjloader's output (separate position/uv/normal indices per face corner) into one indexed vertex array,
// with triangles grouped by material and normals computed where the file has none.
#include <tiny_obj_loader.h>

#include <string>
#include <vector>

#include "assets/mesh_data.hpp"
#include "assets/obj_loader.hpp"
#include "assets/obj_scan.hpp"

namespace lucerna {

// `materials` are the MTL materials in tinyobjloader's material id order. Fills everything in `mesh` but `source`;
// appends to mesh.diagnostics. Throws lucerna::Error for indices out of range (the scan should have caught them).
void build_mesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                std::vector<Material> materials, const ObjScan& scan, const ObjLoadOptions& options,
                const std::string& name, MeshData& mesh);

}  // namespace lucerna
