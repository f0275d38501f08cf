#pragma once
// The OBJ statement parser: one pass over a range of text (a whole file, or one chunk of it when several threads
// parse a file), into flat arrays. Indices and per-face state that depend on what came before the chunk (relative
// indices, the current usemtl and smoothing group) are kept chunk-local and resolved when chunks are merged in file
// order, so a parallel parse gives exactly the result and line numbers of a single-threaded one.
#include <climits>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "assets/big_arrays.hpp"
#include "core/diagnostics.hpp"

namespace lucerna::obj {

constexpr std::int32_t kNoIndex = INT32_MIN;       // corner without vt / vn
constexpr std::uint32_t kInherit = 0xffffffffu;    // smoothing group / material of the previous chunk
constexpr std::int32_t kInheritMaterial = -1;      // Face::material before merging
constexpr std::int32_t kBadIndex = INT32_MIN + 1;  // Corner::v that was already reported: drop the face

// One face corner: 0-based indices into positions / texcoords / normals, or kNoIndex.
struct Corner {
    std::int32_t v = kNoIndex, vt = kNoIndex, vn = kNoIndex;
};

struct Face {
    std::uint32_t corner_end = 0;              // corners [previous face's corner_end, corner_end) of the chunk
    std::int32_t line = 0;                     // chunk-local line (global after merging)
    std::int32_t material = kInheritMaterial;  // chunk: index into Chunk::usemtls; merged: material slot (0 = none)
    std::uint32_t group = kInherit;            // smoothing group, 0 = off
};

// A relative (negative) index: which corner component, and how many elements of that kind the chunk had so far.
struct Relative {
    std::uint32_t slot = 0;  // corner * 3 + kind (0 v, 1 vt, 2 vn)
    std::uint32_t defined_before = 0;
};

struct Note {
    int line = 0;  // chunk-local
    std::string message;
    Severity severity = Severity::Warning;
};

// Statements counted rather than reported one by one (the first line and how many).
struct Tally {
    int line = 0;
    std::size_t count = 0;
    void add(int at) {
        if (count++ == 0) line = at;
    }
    void merge(const Tally& later, int line_offset) {
        if (later.count && !count) line = later.line + line_offset;
        count += later.count;
    }
};

struct Statement {
    std::string text;
    int line = 0;
};

struct Chunk {
    HugeVector<float> positions;  // x y z
    HugeVector<float> texcoords;  // u v
    HugeVector<float> normals;    // x y z
    HugeVector<Corner> corners;
    HugeVector<Face> faces;
    std::vector<Relative> relative;
    std::vector<Statement> usemtls;        // every usemtl statement of the chunk (name = first token)
    std::vector<Statement> mtllibs;        // arguments as written
    std::vector<Note> notes;               // in line order
    std::map<std::string, Tally> unknown;  // keyword -> statements (unsupported or unknown)
    Tally dropped_faces, polygons, lines_points;
    std::int32_t max_index[3] = {-1, -1, -1};  // largest positive (0-based) v, vt, vn index of the chunk's faces
    std::size_t bad_relative = 0;              // set when merging: relative indices that pointed before the first
    bool smoothing_statements = false;
    std::uint32_t last_group = kInherit;  // smoothing group after the chunk's last `s` (kInherit: none)
    int lines = 0;                        // physical lines in the chunk
};

// Parses [text, text + size). `release` (may be null) is called now and then with the end of what was consumed, so
// a memory-mapped caller can drop pages it no longer needs.
void parse_chunk(const char* text, std::size_t size, Chunk& out, void (*release)(const char*, void*) = nullptr,
                 void* release_arg = nullptr);

// Offsets at which `text` may be cut into `parts` chunks: after a line ending that ends no continued (`\`) line.
// Returns parts + 1 offsets from 0 to size (fewer parts when the text has few lines).
std::vector<std::size_t> chunk_bounds(const char* text, std::size_t size, std::size_t parts);

}  // namespace lucerna::obj
