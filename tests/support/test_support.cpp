#include "support/test_support.hpp"

#include <fstream>

#include "core/paths.hpp"

namespace lucerna::test {

std::filesystem::path assets_or_empty() {
    auto dir = lucerna::assets_dir();
    std::error_code ec;
    if (std::filesystem::is_directory(dir / "nanosuit", ec)) return dir;
    return {};
}

std::filesystem::path temp_dir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("lucerna_test_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

}  // namespace lucerna::test
