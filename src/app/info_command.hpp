#pragma once
// `lucerna info FILE.obj [--json]`: what the loader made of a model (materials with their maps and options, material
// sets, totals, bounds, warnings), as a table or as JSON. .gltf/.glb files go to print_gltf_info (gltf_info.hpp).
#include <ostream>
#include <string>

#include "assets/obj_loader.hpp"

namespace lucerna {

// Returns the process exit code: 0, or 1 after printing the error (file:line: message) to `err`.
// Textures are loaded to report whether they load and what a bump map holds; their warnings are listed too.
// `options` are the OBJ load options (--strict, --mtl-colors); the report says which MTL colour space was used.
int run_info(const std::string& path, bool json, std::ostream& out, std::ostream& err,
             const ObjLoadOptions& options = {});

}  // namespace lucerna
