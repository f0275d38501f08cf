#include "core/paths.hpp"

#include <cstdlib>

namespace lucerna {

std::filesystem::path shader_dir() {
    if (const char* env = std::getenv("LUCERNA_SHADER_DIR"); env && *env) return env;
    return LUCERNA_DEFAULT_SHADER_DIR;
}

std::filesystem::path assets_dir() {
    if (const char* env = std::getenv("LUCERNA_ASSETS"); env && *env) return env;
    return std::filesystem::weakly_canonical(LUCERNA_DEFAULT_ASSETS_DIR);
}

}  // namespace lucerna
