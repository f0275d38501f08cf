#pragma once
// The glTF JSON checked against the parts of the glTF 2.0 schema we read, before tinygltf parses it. tinygltf
// treats a value of the wrong type as absent (a `primitives` object, a `pbrMetallicRoughness` array, a texture
// `index` of -1), which loads silently wrong; here each such value becomes a message with its JSON path. Required
// extensions are checked here too, first, so that a file we cannot read says why before anything else complains.
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace lucerna::gltf {

// The JSON of a .gltf (the bytes) or a .glb (its JSON chunk; empty when there is none: tinygltf reports that).
std::string_view json_text(const std::string& bytes);

// Throws lucerna::Error(file, "/extensionsRequired/N: required extension X is not supported") for the first required
// extension not in `supported`. Returns the schema problems, each "/json/path: expected ..., got ...; ignored", in
// document order. JSON that does not parse returns nothing (tinygltf says what is wrong with it).
std::vector<std::string> check_schema(std::string_view json, const std::string& file,
                                      const std::set<std::string>& supported);

}  // namespace lucerna::gltf
