#pragma once
#include <filesystem>

namespace lucerna {

// Shader sources: $LUCERNA_SHADER_DIR, else the repository's shaders/ folder recorded at build time.
std::filesystem::path shader_dir();
// Shared test assets: $LUCERNA_ASSETS, else ../shared/assets beside the repository. May not exist.
std::filesystem::path assets_dir();

}  // namespace lucerna
