#pragma once
// `lucerna info FILE.gltf|.glb [--json]`: nodes, meshes, primitives -> material sets, materials with every texture and
// factor, images, cameras, lights, extensions and warnings.
#include <ostream>
#include <string>

namespace lucerna {

// Prints the report to `out`; throws lucerna::Error (file: /json/path: message) when the file cannot be read.
// run_info (info_command.hpp) turns that into the exit code.
void print_gltf_info(const std::string& path, bool json, std::ostream& out);

}  // namespace lucerna
