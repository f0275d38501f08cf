#pragma once
// A validating pass over OBJ text before tinyobjloader parses it. tinyobjloader silently reads malformed numbers
// ("nan", "1.#IND", "abc") as 0 or stray digits, keeps out-of-range indices, and reports no line for most problems;
// this pass rejects such files with file:line errors and collects what the loader needs to warn about by line.
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace lucerna {

struct ObjStatement {
    std::string text;  // the statement's arguments (usemtl: the material name as tinyobjloader reads it)
    int line = 0;
};

struct ObjScan {
    std::size_t bytes = 0;
    long positions = 0;
    long texcoords = 0;
    long normals = 0;
    std::size_t faces = 0;               // faces with at least 3 vertices
    std::size_t expected_triangles = 0;  // sum of (vertices - 2) over those faces
    std::size_t dropped_faces = 0;       // faces with fewer than 3 vertices
    std::size_t lines_and_points = 0;    // `l` and `p` elements (not rendered)
    bool smoothing_statements = false;   // any `s` statement at all
    std::vector<ObjStatement> mtllibs;   // every mtllib statement, in file order
    std::vector<ObjStatement> usemtls;   // each distinct material name with its first usemtl line
};

// Faces with more vertices are refused: tinyobjloader's ear clipping is quadratic or worse in the vertex count.
constexpr std::size_t kMaxFaceVertices = 1024;

// Throws lucerna::Error(name, line, ...) for malformed or non-finite numbers, malformed or out-of-range indices and
// oversized faces; adds warnings (with lines) for statements that are ignored, dropped or triangulated faces.
ObjScan scan_obj(std::istream& in, const std::string& name, Diagnostics& diagnostics);

}  // namespace lucerna
