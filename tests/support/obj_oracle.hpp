#pragma once
// tinyobjloader as the test oracle of our OBJ loader (it is not in the load path): the same text loaded by both, face
// by face and material by material. Used by the differential test (tests/assets) and the differential fuzz target.
//
// Compared: every face tinyobjloader keeps (read untriangulated, in file order) has its n - 2 triangles, in the same
// order, in our set of the same material; each triangle uses only that face's corners (position, uv, file normal)
// with the face's winding; a triangle is exactly the face; a convex quad is split along one of its diagonals. The
// material values of every material our sets use agree (Ka Kd Ks Ns Ni d illum, texture names).
//
// Deliberate differences (the input is not compared, `skipped` says why), where we are more forgiving or stricter:
//   - malformed or out-of-range numbers: we read 0 with a warning, tinyobjloader reads a prefix, nan or inf;
//   - faces with bad indices: we drop the face (bad v) or the uv / normal (bad vt / vn) with a warning,
//     tinyobjloader keeps indices that point outside the arrays;
//   - `\` line continuations, UTF-16 and NUL bytes: we join / decode / read them, tinyobjloader does not;
//   - usemtl before (the last) mtllib: we resolve it, tinyobjloader uses no material;
//   - a keyword glued to more text ("usemtlfoo name"): unknown to us, usemtl to tinyobjloader (a prefix match; looked
//   for in the text, as our warnings may not name it);
//   - mtllib names with escaped or plain spaces, newmtl without a name: we find / name them;
//   - absolute mtllib paths: we open them as given, tinyobjloader appends them to the OBJ's folder;
//   - exponents beyond double's range on exact values (0e500000): we read the value, tinyobjloader nan;
//   - MTL values we warn about (malformed, clamped d): we keep the previous value, tinyobjloader reads 0 or a prefix;
//   - triangulation of polygons (n > 4) and concave quads: ours is checked against the face, not against
//     tinyobjloader's ear clipping, which loses triangles on collinear corners (fixture issue-319-002).
#include <filesystem>
#include <string>
#include <vector>

#include "assets/mesh_data.hpp"

namespace lucerna::test {

struct OracleComparison {
    bool compared = false;
    std::string skipped;                  // why not (a deliberate difference), when !compared
    std::vector<std::string> mismatches;  // empty: both agree
    std::size_t faces = 0;                // faces compared
};

// `ours` is what load_obj_from_string(obj_text, ..., base_dir) gave; MTL files are read from base_dir by both.
OracleComparison compare_with_tinyobj(const std::string& obj_text, const std::filesystem::path& base_dir,
                                      const MeshData& ours);

}  // namespace lucerna::test
