#pragma once
// Bounds-checked reading of glTF accessors (every component type, normalized integers, byte strides, sparse
// substitution). Private to the glTF loader; tinygltf parses the JSON but checks no ranges, so everything is
// checked here and reported with the JSON path of the reference that led to the accessor.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace lucerna::gltf {

// Upper bound on any accessor's element count (a corrupt count must not allocate gigabytes).
constexpr std::size_t kMaxAccessorCount = std::size_t(1) << 26;
// Accessors without a bufferView (all zeros, or sparse) are not bounded by any buffer: a lower limit.
constexpr std::size_t kMaxUnbackedCount = std::size_t(1) << 22;

struct AccessorRequest {
    const char* what = "";                     // "POSITION", "indices", ... for messages
    std::vector<int> types;                    // allowed TINYGLTF_TYPE_* (VEC3 ...)
    std::vector<int> component_types;          // allowed TINYGLTF_COMPONENT_TYPE_*
    bool integers_must_be_normalized = false;  // TEXCOORD/COLOR: integer components must be normalized
};

// Reads accessor `index` as floats (normalized integers mapped to [0,1] / [-1,1], other integers as their value),
// `components` floats per element where `components` comes from the accessor's type. `where` is the JSON path of
// the reference (e.g. "/meshes/0/primitives/1/attributes/NORMAL"). Throws lucerna::Error("file: where: ...").
std::vector<float> read_floats(const tinygltf::Model& model, int index, const AccessorRequest& request,
                               const std::string& file, const std::string& where, int& components);

// Reads a SCALAR unsigned byte/short/int accessor (indices).
std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const std::string& file,
                                        const std::string& where);

// Element count of accessor `index` (checked to exist).
std::size_t accessor_count(const tinygltf::Model& model, int index, const std::string& file, const std::string& where);

}  // namespace lucerna::gltf
