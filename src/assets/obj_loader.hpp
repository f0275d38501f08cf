#pragma once
#include <filesystem>

#include "assets/mesh_data.hpp"

namespace lucerna {

// How per-vertex tangents are made: Lengyel's accumulate-and-orthogonalise (compute_tangents, the default) or
// MikkTSpace (mikktspace.hpp: matches normal maps baked by Blender/Substance; may split vertices at orientation seams).
enum class VertexTangents { Lengyel, MikkTSpace };

struct ObjLoadOptions {
    bool compute_tangents = true;  // fill Vertex::tangent (needed for --tangents vertex)
    VertexTangents tangent_method = VertexTangents::Lengyel;
};

// Loads an OBJ and its MTL files into one MeshData with triangles grouped by material (one set per material, in order
// of first use; a material used by several `usemtl` runs, like Nanosuit's Glass, gives one set).
// Throws lucerna::Error("file:line: ...") for files that cannot be used (missing, empty, no faces, index out of range,
// malformed numbers). Recoverable problems (unknown statements, missing MTL or texture files, maps multiplied by a
// zero colour, faces with more than 3 vertices that were triangulated) go to MeshData::diagnostics.
MeshData load_obj(const std::filesystem::path& path, const ObjLoadOptions& options = {});

// Same, from memory (for tests and the fuzzer). `name` is used in messages; MTL files are looked up in `base_dir`.
MeshData load_obj_from_string(const std::string& obj_text, const std::string& name,
                              const std::filesystem::path& base_dir, const ObjLoadOptions& options = {});

}  // namespace lucerna
