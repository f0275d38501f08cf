#pragma once
#include <filesystem>
#include <string>

#include "assets/mesh_data.hpp"
#include "assets/mtl_parser.hpp"

namespace lucerna {

// How per-vertex tangents are made: Lengyel's accumulate-and-orthogonalise (compute_tangents, the default) or
// MikkTSpace (mikktspace.hpp: matches normal maps baked by Blender/Substance; may split vertices at orientation seams).
enum class VertexTangents { Lengyel, MikkTSpace };

struct ObjLoadOptions {
    bool compute_tangents = true;  // fill Vertex::tangent (needed for --tangents vertex)
    VertexTangents tangent_method = VertexTangents::Lengyel;
    bool strict = false;  // every warning (not info) becomes a lucerna::Error with the same message
    MtlColors mtl_colors = MtlColors::Linear;  // how Ka/Kd/Ks are read
    int threads = 0;                           // parser threads; 0 = one per core (small files use one)
    int chunks = 0;  // the text is cut into this many chunks (0: one per thread); extra chunks are parsed in turn
    std::size_t min_chunk_bytes = std::size_t(1) << 20;  // smallest chunk (tests and the fuzzer use tiny ones)
};

// Loads an OBJ and its MTL files into one MeshData with triangles grouped by material (one set per material, in order
// of first use; a material used by several `usemtl` runs, like Nanosuit's Glass, gives one set). One pass over the
// file (memory-mapped; parsed in parallel chunks when large), no intermediate copy of the text.
// Throws lucerna::Error("file:line: ...") only when nothing can be drawn (missing, unreadable or empty file, no faces)
// or, with `strict`, at the first warning. Everything else loads with a file:line warning in MeshData::diagnostics:
// malformed numbers (read as 0), faces with bad vertex indices (dropped), bad vt / vn indices (no uv / computed
// normal), unknown statements, missing MTL or texture files, unnamed materials. UTF-8 (with or without BOM) and
// UTF-16 with BOM, LF / CRLF / CR line endings and `\` line continuations are read.
MeshData load_obj(const std::filesystem::path& path, const ObjLoadOptions& options = {});

// Same, from memory (for tests and the fuzzer). `name` is used in messages; MTL files are looked up in `base_dir`.
MeshData load_obj_from_string(const std::string& obj_text, const std::string& name,
                              const std::filesystem::path& base_dir, const ObjLoadOptions& options = {});

}  // namespace lucerna
