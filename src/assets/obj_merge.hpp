#pragma once
// Joins parsed chunks in file order: global line numbers, relative indices made absolute, usemtl and smoothing state
// carried across chunk boundaries, positions / texcoords / normals in one array each, and the chunk notes and tallies
// as file:line diagnostics.
#include <string>
#include <vector>

#include "assets/obj_parse.hpp"

namespace lucerna::obj {

struct Geometry {
    HugeVector<float> positions, texcoords, normals;
    // Corners hold 0-based indices (possibly out of range: checked when building), faces hold global lines and
    // Face::material = index into `usemtls` (-1: none), Face::group = the smoothing group.
    std::vector<Chunk> chunks;
    std::vector<Statement> usemtls;  // every usemtl statement in file order
    std::vector<Statement> mtllibs;
    bool smoothing_statements = false;
    std::size_t faces = 0;
    std::size_t dropped_faces = 0;
    std::size_t lines_points = 0;
    std::size_t bad_relative = 0;  // corners whose relative index pointed before the first element
};

// Consumes `chunks`; notes go to `diagnostics` under `name`.
Geometry merge_chunks(std::vector<Chunk> chunks, const std::string& name, Diagnostics& diagnostics);

}  // namespace lucerna::obj
