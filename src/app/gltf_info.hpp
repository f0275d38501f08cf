#pragma once
// `lucerna info FILE.gltf|.glb [--json]`: nodes, meshes, primitives -> material sets, materials with every texture and
// factor, images, cameras, lights, extensions and warnings.
#include <ostream>
#include <string>

namespace lucerna {

// Returns the process exit code: 0, or 1 after printing the error (file: /json/path: message) to `err`.
int run_gltf_info(const std::string& path, bool json, std::ostream& out, std::ostream& err);

}  // namespace lucerna
